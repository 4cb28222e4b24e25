#!/usr/bin/env python3
"""A deliberately faulty copy of mrdfs_robots.py: it ignores the least-used
preference of Algorithm 1 line 13 and always takes the highest eligible port.
`mrdfs certify` must reject it, naming the least-used rule."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mrdfs_robots  # noqa: E402


class HighestPortRobot(mrdfs_robots.Robot):
    def pick(self, eligible, m):
        return max(eligible)


if __name__ == "__main__":
    mrdfs_robots.main(HighestPortRobot, "mrdfs_robots_faulty.py (ignores least-used)")
