#!/usr/bin/env python3
"""How fast each order search of live certification finds each seeded fault
of the example's faulty copies (examples/python/mrdfs_robots_faulty.py), in
process with the Python module (docs/performance.md, "Finding faults:
DPOR, PCT and uniform sampling").

For every fault, on the smallest instance and k where it shows under async
(or async+crash:1), it reports the runs until the first departure:
  - depth first over every interleaving (--orders interleavings), and optimal
    DPOR (--orders all): one number each, deterministic;
  - uniform random sampling (--orders sample) and PCT of depth 1, 2 and 3
    (--orders pct:D): the median and the worst over SEEDS seeds, "> CAP" where
    a seed found nothing within CAP runs.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/certify_orders.py [SEEDS] [CAP]

With --before-after instead, it prints the runs of the conforming example
robots under every interleaving and under DPOR, every run to the end, on a
few small instances (the table "Runs before and after the reduction").
"""
import os
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "examples", "python"))
import mrdfs  # noqa: E402
import mrdfs_robots_faulty as faulty  # noqa: E402

# fault -> (instance, k, variant): where it shows with an interleaving to find.
CASES = {
    "ignores-least-used": ("trees:e=2,index=1", 2, "async"),
    "most-used": ("trees:e=2,index=1", 2, "async"),
    "terminates-anywhere": ("trees:e=1", 1, "async"),
    "no-bounce": ("graphs:n=3,index=2", 1, "async"),
    "own-entrance-only": ("graphs:n=3,index=2", 2, "async"),
    "ignores-finished": ("trees:e=1", 1, "async"),
    "random-ties": ("trees:e=2,index=1", 2, "async"),
    "quits-on-crash": ("path:n=2", 2, "async+crash:1"),
}


def runs_until_found(robot, instance, k, variant, orders, cap, seed=1):
    c = mrdfs.certify(robot, instance, robots=k, variant=variant, orders=orders, max_runs=cap, seed=seed)
    return c.departure.run if c.departure else None


def shown(values, cap):
    found = [v for v in values if v is not None]
    missed = len(values) - len(found)
    if not found:
        return f"> {cap} (all {len(values)})"
    median = statistics.median([v if v is not None else cap + 1 for v in values])
    worst = f"> {cap}" if missed else str(max(found))
    median_text = f"> {cap}" if median > cap else f"{median:g}"
    return f"{median_text} / {worst}" + (f" ({missed} missed)" if missed else "")


BEFORE_AFTER = [("trees:e=1", 2), ("trees:e=1", 3), ("trees:e=2,index=1", 2), ("trees:e=2,index=0", 2),
                ("star:n=3", 2), ("graphs:n=3,index=2", 2)]


def before_after():
    import mrdfs_robots
    print("| instance | k | every interleaving | DPOR (= classes) | ratio | seconds (interleavings, DPOR) |")
    print("|---|---|---|---|---|---|")
    for instance, k in BEFORE_AFTER:
        runs, times = [], []
        for orders in ("interleavings", "all"):
            start = time.time()
            c = mrdfs.certify(mrdfs_robots.Robot, instance, robots=k, variant="async", orders=orders,
                              max_runs=100_000_000)
            assert c.verdict == "conforms", c
            runs.append(c.runs)
            times.append(time.time() - start)
        print(f"| `{instance}` | {k} | {runs[0]:,} | {runs[1]:,} | {runs[0] / runs[1]:.1f} | "
              f"{times[0]:.1f}, {times[1]:.1f} |", flush=True)


def main():
    if sys.argv[1:2] == ["--before-after"]:
        before_after()
        return
    seeds = int(sys.argv[1]) if len(sys.argv) > 1 else 100
    cap = int(sys.argv[2]) if len(sys.argv) > 2 else 10000
    print(f"| fault | instance, k, reading | every interleaving | DPOR | sample (median / worst of {seeds}) "
          "| pct:1 | pct:2 | pct:3 |")
    print("|---|---|---|---|---|---|---|---|")
    for name, (instance, k, variant) in CASES.items():
        robot = faulty.FAULTS[name]
        start = time.time()
        row = [name, f"`{instance}`, k = {k}, {variant}"]
        for orders in ("interleavings", "all"):
            found = runs_until_found(robot, instance, k, variant, orders, 1_000_000)
            row.append(str(found) if found else "> 1000000")
        for orders in ("sample", "pct:1", "pct:2", "pct:3"):
            row.append(shown([runs_until_found(robot, instance, k, variant, orders, cap, seed)
                              for seed in range(1, seeds + 1)], cap))
        print("| " + " | ".join(row) + " |", flush=True)
        print(f"  ({time.time() - start:.1f} s)", file=sys.stderr)


if __name__ == "__main__":
    main()
