#!/usr/bin/env python3
"""A small MR-DFS implementation that speaks mrdfs certify's protocol.

Each robot keeps its own memory (the vertices it has been at, its original
entrance edge and the edge it last left each one by, on a DFS move); it reads
the bookkeeping device at its vertex (finished marks, departures, the robots
that have been there and their entrance edges) and decides where to go, as
Algorithm 1 of Brass et al. says. Standard library only.

Run it by hand against the suite:
    mrdfs certify --exec "python3 examples/python/mrdfs_robots.py" trees:e=1..5 --robots 1..3
The protocol is in docs/certify-protocol.md.
test_mrdfs_robots.py certifies the same Robot class in process, with the
Python module mrdfs (docs/python.md): no subprocess, the same observations.
"""
import json
import sys


class Robot:
    def __init__(self):
        self.entrance = {}   # vertex -> original entrance port (None at the root)
        self.last_left = {}  # vertex -> port it last left by on a DFS move

    def decide(self, m):
        v, arrived = m["vertex"], m["arrival_port"]
        if v not in self.entrance:
            # First visit (Algorithm 1 lines 6-7): remember the entrance edge.
            self.entrance[v] = arrived
        elif arrived != self.last_left.get(v):
            # Back at v by another edge than the one it left by: a bounce
            # (lines 2-3): go straight back.
            return self.bounce(m)
        eligible = self.eligible(m)
        if eligible:
            choice = self.pick(eligible, m)
        elif m["root"]:
            return None  # nothing left at the root: terminate
        else:
            choice = self.retreat(m)
        self.last_left[v] = choice
        return choice

    def bounce(self, m):
        return m["arrival_port"]

    def eligible(self, m):
        # Eligible: neither finished nor anybody's original entrance (line 12).
        entrances = {r["entrance"] for r in m["visitors"]}
        return [p for p, port in enumerate(m["ports"]) if not port["finished"] and p not in entrances]

    def pick(self, eligible, m):
        # Prefer the fewest departures (line 13), then the lowest port.
        fewest = min(m["ports"][p]["departures"] for p in eligible)
        return min(p for p in eligible if m["ports"][p]["departures"] == fewest)

    def retreat(self, m):
        return self.entrance[m["vertex"]]  # line 15: return by the original entrance


def main(robot_class=Robot, name="mrdfs_robots.py (Python reference example)"):
    robots = []
    for line in sys.stdin:
        m = json.loads(line)
        kind = m["type"]
        if kind == "hello":
            answer = {"type": "hello", "name": name}
        elif kind == "run":
            robots = [robot_class() for _ in range(m["robots"])]
            answer = {"type": "ready"}
        elif kind == "decide":
            answer = {"port": robots[m["robot"]].decide(m)}
        elif kind == "crash":
            # Robot m["robot"] is gone; the others go on as before (no robot can observe it).
            gone = robots[m["robot"]]
            if hasattr(gone, "crashed"):
                gone.crashed(m)
            continue
        elif kind == "end":
            continue
        elif kind == "bye":
            break
        else:
            answer = {"error": "unknown message type " + kind}
        sys.stdout.write(json.dumps(answer) + "\n")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
