#!/usr/bin/env python3
"""Misbehaving implementations of the live certification protocol, for tests.

Each is the Python example's robots (examples/python/mrdfs_robots.py, which
conforms) with one way of breaking the rules of the exchange around them, so
that a test can check that `mrdfs certify --exec` reports exactly that:

  ignores-bye  answers everything, but on "bye" keeps running (SIGTERM ignored)
  hangs        answers hello and run, then never answers a decision
  extra-line   writes its first decision twice: one answer nobody asked for
  late-twice   answers its first decision again when the second request comes, before answering that
               one (the second answer of the first request arrives after the next request)
  late-twice-echo  the same, its answers repeating the request's "robot", "t" and "run"
  slow         answers everything, a decision after 20 ms, and starts the helpers (SIGTERM ignored)

ignores-bye, hangs and slow first start a helper that forks a grandchild and
leaves it orphaned, as a real implementation's worker processes might be, and
write "PID HELPER GRANDCHILD" to the file PIDFILE, so that the test can check
that no process is left behind.

Usage: misbehaving.py KIND [PIDFILE]
"""
import json
import os
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "..", "examples", "python"))
import mrdfs_robots  # noqa: E402

# The helper: forks a grandchild that sleeps, prints its pid, then sleeps too.
HELPER = """
import os, signal, sys, time
signal.signal(signal.SIGTERM, signal.SIG_IGN)
pid = os.fork()
if pid == 0:
    time.sleep(600)
    os._exit(0)
print(pid, flush=True)
time.sleep(600)
"""


def start_helpers(pidfile):
    helper = subprocess.Popen([sys.executable, "-c", HELPER], stdout=subprocess.PIPE, text=True)
    grandchild = int(helper.stdout.readline())
    with open(pidfile, "w") as f:
        f.write(f"{os.getpid()} {helper.pid} {grandchild}\n")


def answer(line):
    sys.stdout.write(json.dumps(line) + "\n")
    sys.stdout.flush()


def main():
    kind = sys.argv[1]
    if kind in ("ignores-bye", "hangs", "slow"):
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        start_helpers(sys.argv[2])
    robots = []
    decisions = 0
    first = None
    for line in sys.stdin:
        m = json.loads(line)
        if m["type"] == "hello":
            answer({"type": "hello", "name": "misbehaving: " + kind})
        elif m["type"] == "run":
            robots = [mrdfs_robots.Robot() for _ in range(m["robots"])]
            answer({"type": "ready"})
        elif m["type"] == "decide":
            if kind == "hangs":
                time.sleep(600)
            if kind == "slow":
                time.sleep(0.02)
            decisions += 1
            decision = {"port": robots[m["robot"]].decide(m)}
            if kind == "late-twice-echo":
                decision.update(robot=m["robot"], t=m["t"], run=m["run"])
            if kind.startswith("late-twice") and decisions == 2:
                answer(first)
            if decisions == 1:
                first = decision
            answer(decision)
            if kind == "extra-line" and decisions == 1:
                answer(decision)
        elif m["type"] == "bye":
            break
    if kind == "ignores-bye":
        time.sleep(600)


if __name__ == "__main__":
    main()
