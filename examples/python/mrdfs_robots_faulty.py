#!/usr/bin/env python3
"""Deliberately faulty copies of mrdfs_robots.py: each breaks one rule of
Algorithm 1, or of certification, and `mrdfs certify` must reject it, naming
the rule. Run one with

    python3 mrdfs_robots_faulty.py [FAULT]

FAULT is one of the names in FAULTS (default: ignores-least-used). The
faults that need a graph (bounces, two robots meeting) or an interleaving
(async) are found only there: docs/certify.md lists where each one shows.
"""
import os
import random
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mrdfs_robots  # noqa: E402


class HighestPortRobot(mrdfs_robots.Robot):
    """Ignores the least-used preference (line 13): always the highest eligible port."""

    def pick(self, eligible, m):
        return max(eligible)


class MostUsedRobot(mrdfs_robots.Robot):
    """Prefers the most-used eligible port (line 13 inverted)."""

    def pick(self, eligible, m):
        most = max(m["ports"][p]["departures"] for p in eligible)
        return min(p for p in eligible if m["ports"][p]["departures"] == most)


class TerminatesAnywhereRobot(mrdfs_robots.Robot):
    """With no eligible edge it terminates, even away from the root (line 15)."""

    def retreat(self, m):
        return None


class NoBounceRobot(mrdfs_robots.Robot):
    """Never goes straight back on a bounce (lines 2-3): it chooses as after a return."""

    def decide(self, m):
        if m["vertex"] in self.entrance and m["arrival_port"] != self.last_left.get(m["vertex"]):
            self.last_left[m["vertex"]] = m["arrival_port"]  # then treated as a return
        return super().decide(m)


class OwnEntranceOnlyRobot(mrdfs_robots.Robot):
    """Counts only its own original entrance as ineligible, not the others' (line 12)."""

    def eligible(self, m):
        own = self.entrance.get(m["vertex"])
        return [p for p, port in enumerate(m["ports"]) if not port["finished"] and p != own]


class IgnoresFinishedRobot(mrdfs_robots.Robot):
    """Counts finished edges as eligible (line 12)."""

    def eligible(self, m):
        entrances = {r["entrance"] for r in m["visitors"]}
        return [p for p in range(len(m["ports"])) if p not in entrances]


class RandomTiesRobot(mrdfs_robots.Robot):
    """Breaks least-used ties at random: every move is allowed, but it answers
    differently to the same history, so it cannot be certified over every
    order (certification reports the nondeterminism with both runs)."""

    def pick(self, eligible, m):
        fewest = min(m["ports"][p]["departures"] for p in eligible)
        return random.choice([p for p in eligible if m["ports"][p]["departures"] == fewest])


class QuitsOnCrashRobot(mrdfs_robots.Robot):
    """Once it learns that a peer is lost (crash:f), terminates where it stands.
    The robots share that knowledge, which MR-DFS robots cannot observe."""

    peer_lost = False  # shared by every robot of the run

    def __init__(self):
        super().__init__()
        QuitsOnCrashRobot.peer_lost = False

    def crashed(self, m):
        QuitsOnCrashRobot.peer_lost = True

    def decide(self, m):
        return None if QuitsOnCrashRobot.peer_lost else super().decide(m)


FAULTS = {
    "ignores-least-used": HighestPortRobot,
    "most-used": MostUsedRobot,
    "terminates-anywhere": TerminatesAnywhereRobot,
    "no-bounce": NoBounceRobot,
    "own-entrance-only": OwnEntranceOnlyRobot,
    "ignores-finished": IgnoresFinishedRobot,
    "random-ties": RandomTiesRobot,
    "quits-on-crash": QuitsOnCrashRobot,
}


if __name__ == "__main__":
    fault = sys.argv[1] if len(sys.argv) > 1 else "ignores-least-used"
    name = "mrdfs_robots_faulty.py (ignores least-used)" if fault == "ignores-least-used" else \
        f"mrdfs_robots_faulty.py ({fault})"
    mrdfs_robots.main(FAULTS[fault], name)
