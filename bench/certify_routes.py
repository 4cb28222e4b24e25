#!/usr/bin/python3
"""Runs per second of live certification by two routes, on the same sweeps and
the same Python robots (examples/python/mrdfs_robots.py):

  in process   mrdfs.certify(Robot, ...), the Python module (python/)
  JSON Lines   mrdfs certify --exec "python3 mrdfs_robots.py" ..., a subprocess

Prints one Markdown table row per sweep and route: runs, wall-clock seconds,
CPU seconds (the in-process route: this process; the JSON Lines route: the
suite and the robots' process together) and runs per second of each, the
best of --repeat repetitions. Results are in docs/performance.md. Run with
Debian's interpreter and the built module:

    PYTHONPATH=build/release/python /usr/bin/python3 bench/certify_routes.py \
        --mrdfs build/release/cli/mrdfs
"""
import argparse
import functools
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

import mrdfs

SOURCE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLES = os.path.join(SOURCE, "examples", "python")
sys.path.insert(0, EXAMPLES)
import mrdfs_robots  # noqa: E402

# (specs, robots, orders, max_runs): the sampled sweep of docs/certify.md, and
# every order on a sweep small enough to finish in seconds.
SWEEPS = [
    (["trees:e=1..8", "graphs:n=1..5"], "1..3", "sample", 4),
    (["trees:e=1..6", "graphs:n=1..4"], "1..2", "all", 100000),
]


def children_cpu():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def own_cpu():
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def in_process(specs, robots, orders, max_runs):
    low, high = (int(k) for k in robots.split(".."))
    wall, cpu = time.perf_counter(), own_cpu()
    c = mrdfs.certify(mrdfs_robots.Robot, specs, robots=range(low, high + 1), orders=orders, max_runs=max_runs)
    wall, cpu = time.perf_counter() - wall, own_cpu() - cpu
    assert c.conforms, c
    return c.runs, wall, cpu


def json_lines(cli, specs, robots, orders, max_runs):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "cert.json")
        command = [cli, "certify", "--exec", f"{sys.executable} {os.path.join(EXAMPLES, 'mrdfs_robots.py')}",
                   *specs, "--robots", robots, "--orders", orders, "--max-runs", str(max_runs), "--json", out]
        wall, cpu = time.perf_counter(), children_cpu()
        subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
        wall, cpu = time.perf_counter() - wall, children_cpu() - cpu
        with open(out) as f:
            runs = json.load(f)["runs"]
    return runs, wall, cpu


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--mrdfs", required=True, help="the mrdfs command")
    parser.add_argument("--repeat", type=int, default=3)
    a = parser.parse_args()
    print("| sweep | route | runs | wall s | CPU s | runs/s (wall) | runs/s (CPU) |")
    print("|---|---|---|---|---|---|---|")
    for specs, robots, orders, max_runs in SWEEPS:
        sweep = f"`{' '.join(specs)}`, k = {robots}, orders {orders}" + (f" ({max_runs})" if orders == "sample" else "")
        for route, measure in (("in process", in_process), ("JSON Lines", functools.partial(json_lines, a.mrdfs))):
            best = min((measure(specs, robots, orders, max_runs) for _ in range(a.repeat)), key=lambda r: r[1])
            runs, wall, cpu = best
            print(f"| {sweep} | {route} | {runs} | {wall:.2f} | {cpu:.2f} | {runs / wall:,.0f} | {runs / cpu:,.0f} |",
                  flush=True)


if __name__ == "__main__":
    main()
