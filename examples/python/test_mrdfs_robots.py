"""Certifies the example robots in process with the Python module mrdfs, as a
pytest of your own would (docs/python.md): no subprocess, no JSON Lines; the
suite plays the world and calls Robot.decide with the same observation the live
protocol sends (docs/certify-protocol.md).

    PYTHONPATH=build/release/python python3 -m pytest examples/python

(or with the module installed: cmake --install build/release --component python).
"""
import mrdfs

import mrdfs_robots
import mrdfs_robots_faulty


def test_every_announcement_order_on_small_trees_and_graphs():
    # Two robots: every combination of announcement orders the world can choose.
    c = mrdfs.certify(mrdfs_robots.Robot, ["trees:e=1..6", "graphs:n=1..4"], robots=[1, 2], max_runs=100_000)
    assert c.verdict == "conforms", c
    assert c.all_announcement_orders
    # 84 rooted trees with 1 to 6 edges, 16 rooted connected graphs with 1 to 4 vertices.
    assert c.checks == (1 + 2 + 4 + 9 + 20 + 48 + 1 + 1 + 3 + 11) * 2


def test_three_robots_under_every_order_on_the_smallest_trees():
    c = mrdfs.certify(mrdfs_robots.Robot, "trees:e=1..2", robots=3, max_runs=100_000)
    assert c.verdict == "conforms", c
    assert c.all_announcement_orders and c.checks == 3


def test_sampled_orders_on_the_default_sweep():
    # The default sweep of `mrdfs verify`: every rooted tree up to 8 edges and
    # rooted connected graph up to 5 vertices, k = 1..3, four orders each.
    c = mrdfs.certify(mrdfs_robots.Robot, ["trees:e=1..8", "graphs:n=1..5"], robots=range(1, 4), orders="sample",
                      max_runs=4)
    assert c.verdict == "sampled", c  # true, but not "conforms": not every order was tried
    assert c and not c.exhaustive
    assert c.checks == (485 + 74) * 3 and c.runs == 4 * c.checks


def test_the_faulty_copy_is_rejected_where_it_breaks_the_least_used_rule():
    c = mrdfs.certify(mrdfs_robots_faulty.HighestPortRobot, ["trees:e=1..8"], robots=[1, 2, 3])
    assert c.verdict == "departs"
    d = c.departure
    # Two robots at the root of the tree with two leaves: robot 0 has taken
    # port 1, so port 0 has fewer departures, but robot 1 takes port 1 again.
    assert (d.instance, d.robots, d.time, d.robot, d.vertex) == ("trees:e=2,index=1", 2, 0, 1, 0)
    assert d.allowed == "port 0 (0 departures)"
    assert d.rule == "least-used rule, Algorithm 1 line 13"
    assert d.message == ("robot 1 at vertex 0 at t = 0 took port 1 with 1 departure while port 0 (0 departures) "
                         "was eligible: least-used rule, Algorithm 1 line 13")


def test_every_class_of_event_orders_under_async_and_under_crashes():
    # Asynchronous robots: one run per equivalence class of event orders
    # (optimal DPOR); under async+crash:1 every crash point of every class too.
    for variant in ("async", "async+crash:1"):
        c = mrdfs.certify(mrdfs_robots.Robot, ["trees:e=1..2", "graphs:n=3"], robots=[1, 2], variant=variant,
                          max_runs=1_000_000)
        assert c.verdict == "conforms" and c.exhaustive, c
        assert (c.crashes > 0) == (variant != "async")


def test_every_faulty_copy_is_rejected():
    import mrdfs_robots_faulty as faulty
    for name, robot in faulty.FAULTS.items():
        variant = "async+crash:1" if name == "quits-on-crash" else "async"
        c = mrdfs.certify(robot, ["trees:e=1..2", "graphs:n=3"], robots=[1, 2], variant=variant, max_runs=1_000_000)
        assert c.verdict == "departs", (name, c)
