"""The certificate of mrdfs.certify (issue 22 item 5, issue 23 item 4): the
verdict words of the CLI and the C++ API, a truth value that is False for a
certificate that checked nothing or was cut short, the CLI's refusals with
its words, TypeError for what is not a robot class, live crashes, and the
nondeterminism finding."""
import random
import os
import subprocess
import sys

import pytest

import mrdfs

EXAMPLES = os.path.join(os.environ.get("MRDFS_SOURCE", os.path.join(os.path.dirname(__file__), "..", "..")),
                        "examples", "python")
sys.path.insert(0, EXAMPLES)
import mrdfs_robots  # noqa: E402
import mrdfs_robots_faulty  # noqa: E402


def cli(*args):
    return subprocess.run([os.environ["MRDFS"], "certify", *args], capture_output=True, text=True)


class TestVerdicts:
    def test_conforms_only_when_something_was_checked_to_the_end(self):
        c = mrdfs.certify(mrdfs_robots.Robot, "trees:e=1..2", robots=[1, 2])
        assert (c.verdict, c.conforms, c.checked, c.exhaustive, bool(c)) == ("conforms", True, True, True, True)
        assert "checked=True, exhaustive=True" in repr(c)

    @pytest.mark.parametrize("instances, options", [([], {}), ("cycle:n=3", {"algorithm": 2}),
                                                    ("trees:e=1", {"robots": 1, "variant": "crash:1"})])
    def test_nothing_checked_is_false(self, instances, options):
        c = mrdfs.certify(mrdfs_robots.Robot, instances, **options)
        assert (c.verdict, c.conforms, c.checked, c.exhaustive, c.checks) == ("nothing checked", False, False,
                                                                               False, 0)
        assert not c
        with pytest.raises(AssertionError):
            assert c
        assert "nothing checked (checked=False, exhaustive=False): NOTHING CHECKED" in repr(c)

    def test_algorithm_2_names_the_graphs_it_drops(self):
        c = mrdfs.certify(mrdfs_robots.Robot, ["trees:e=1..2", "cycle:n=3"], robots=1, algorithm=2)
        assert (c.verdict, c.checks, c.dropped) == ("conforms", 3, 1)
        assert "1 instance dropped: not trees" in c.summary

    def test_capped_runs_are_partial_and_false(self):
        c = mrdfs.certify(mrdfs_robots.Robot, "star:n=3", robots=3, max_runs=2)
        assert (c.verdict, c.conforms, c.checked, c.exhaustive, c.capped_checks) == ("partial", False, True, False, 1)
        assert not c
        assert "partial (checked=True, exhaustive=False)" in repr(c)

    def test_sampled_says_so_and_is_true(self):
        for orders in ("sample", "pct:3"):
            c = mrdfs.certify(mrdfs_robots.Robot, "trees:e=1..3", robots=[2], orders=orders, max_runs=3)
            assert (c.verdict, c.conforms, c.exhaustive, c.orders, bool(c)) == ("sampled", False, False, orders, True)

    def test_the_summary_is_the_clis(self):
        c = mrdfs.certify(mrdfs_robots.Robot, "trees:e=1..2", robots=[1, 2], variant="async", max_runs=100_000)
        r = cli("--exec", f"{sys.executable} {os.path.join(EXAMPLES, 'mrdfs_robots.py')}", "trees:e=1..2",
                "--robots", "1..2", "--variant", "async", "--max-runs", "100000")
        assert r.returncode == 0, r.stdout + r.stderr
        assert r.stdout.strip().splitlines()[-1].endswith(": " + c.summary)
        assert c.runs == 1 + 76 + 1 + 2812 + 1 + 304  # one run per class
        assert c.coverage["bounce"] == 0 and c.coverage["least-used"] > 0
        assert c.never_reached == ["bounce: straight back through the edge it came by (Algorithm 1 lines 2-3)"]


class TestRefusals:
    def test_what_the_cli_refuses_is_refused_with_its_words(self):
        example = f"{sys.executable} {os.path.join(EXAMPLES, 'mrdfs_robots.py')}"
        for option, value, argument in [("--variant", "erase-finished:inf", {"variant": "erase-finished:inf"}),
                                        ("--variant", "async+erase-finished:1", {"variant": "async+erase-finished:1"}),
                                        ("--orders", "pct:0", {"orders": "pct:0"}),
                                        ("--max-runs", "0", {"max_runs": 0})]:
            r = cli("--exec", example, "path:n=1", option, value)
            assert r.returncode == 2, r.stderr
            words = r.stderr.split(f"{option} {value}: ", 1)[1].strip()
            name = option[2:].replace("-", "_")
            with pytest.raises(mrdfs.InputError) as error:
                mrdfs.certify(mrdfs_robots.Robot, "path:n=1", **argument)
            shown = f"{name}='{value}'" if isinstance(argument[name], str) else f"{name}={value}"
            assert str(error.value) == f"{shown}: {words}"

    @pytest.mark.parametrize("robot_class, missing", [
        (3, "robot_class: expected a class whose instances have decide(observation), got 3"),
        (mrdfs_robots.Robot(), "robot_class: expected a class whose instances have decide(observation), got <"),
        (object, "it has no method decide(observation)"),
        (type("NoDecide", (), {"decide": 5}), "it has no method decide(observation)"),
    ])
    def test_a_robot_class_without_decide_is_a_type_error(self, robot_class, missing):
        with pytest.raises(TypeError, match=missing.replace("(", r"\(").replace(")", r"\)")):
            mrdfs.certify(robot_class, "path:n=1")


class TestFaults:
    def test_crashed_robots_are_told_and_the_others_go_on(self):
        class Told(mrdfs_robots.Robot):
            crashes = []

            def crashed(self, m):
                Told.crashes.append(m)

        c = mrdfs.certify(Told, "path:n=2", robots=2, variant="async+crash:1", max_runs=100_000)
        assert c.verdict == "conforms" and c.crashes == len(Told.crashes) > 0
        assert set(Told.crashes[0]) == {"type", "run", "robot", "t"}
        c = mrdfs.certify(Told, "path:n=2", robots=2, variant="crash:1", max_runs=100_000)
        assert c.verdict == "conforms" and c.crashes > 0

    def test_robots_that_react_to_a_crash_depart(self):
        for variant in ("crash:1", "async+crash:1"):
            c = mrdfs.certify(mrdfs_robots_faulty.QuitsOnCrashRobot, "path:n=2", robots=2, variant=variant,
                              max_runs=100_000)
            assert c.verdict == "departs", (variant, c)

    def test_random_ties_are_nondeterminism_with_both_runs(self):
        # Seeded: unseeded, the random ties agree over all 4 runs about one time in
        # three, and such robots then conform on what was played (they did).
        random.seed(1)
        c = mrdfs.certify(mrdfs_robots_faulty.RandomTiesRobot, "trees:e=2,index=1", robots=2, max_runs=100_000)
        assert c.verdict == "departs" and not c
        assert "having observed the same things (the same history)" in c.departure.message
        assert c.departure.rule.startswith("an implementation answers the same to the same history")


def test_a_trace_certificate_of_events_counts_events(tmp_path):
    # Issue 23: certify_trace of an async trace said "0 steps checked" in its repr.
    trace = tmp_path / "t.jsonl"
    r = subprocess.run([os.environ["MRDFS"], "simulate", "--family", "trees:e=3,index=0", "--robots", "2",
                        "--variant", "async", "--policy", "random", "--seed", "5", "--trace", str(trace),
                        "--no-table"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    c = mrdfs.certify_trace(trace)
    assert c.verdict == "conforms" and c.steps_checked == 0 and c.events_checked > 0
    assert f"{c.events_checked} events checked" in repr(c)
