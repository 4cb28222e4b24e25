"""End-to-end tests of the mrdfs command: what a user sees.

Each test runs the built binary ($MRDFS) and checks the exit code (README's
contract: 0 done, 1 counterexample, 2 bad input, 3 incomplete), the message on
bad input, and that no half-written file is left behind.
"""
import json
import os
import shlex
import signal
import stat
import subprocess
import sys
import tempfile
import time
import unittest

MRDFS = os.environ.get("MRDFS", "mrdfs")
SOURCE = os.environ.get("MRDFS_SOURCE", os.path.join(os.path.dirname(__file__), "..", ".."))


def run(*args, cwd=None):
    return subprocess.run([MRDFS, *args], capture_output=True, text=True, cwd=cwd, timeout=120)


class Simulate(unittest.TestCase):
    def test_path_with_three_robots_takes_2r(self):
        r = run("simulate", "--family", "path:n=5", "--robots", "3", "--json", "-")
        self.assertEqual(r.returncode, 0, r.stderr)
        s = json.loads(r.stdout)
        self.assertEqual(s["exploration_time"], 10)
        self.assertEqual(s["finish_times"], [10, 10, 10])
        self.assertEqual(s["edges"], 5)
        self.assertEqual(s["radius"], 5)
        self.assertEqual(s["multiplicity"], [3, 3, 3, 3, 3])
        self.assertEqual(s["bounds"]["lower"], 10)

    def test_step_table_and_summary(self):
        r = run("simulate", "--family", "star:n=2", "--robots", "2")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("exploration time t_c = 2", r.stdout)
        self.assertIn("Theorem 3 e + r = 3", r.stdout)
        self.assertIn("0 done", r.stdout)

    def test_trace_replays_and_dot_files_are_written(self):
        with tempfile.TemporaryDirectory() as d:
            trace = os.path.join(d, "run.jsonl")
            r = run("simulate", "--family", "nary:N=2,r=2", "--robots", "2", "--policy", "random",
                    "--seed", "7", "--trace", trace, "--dot-dir", os.path.join(d, "dots"))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue(os.path.exists(trace))
            self.assertEqual(sorted(os.listdir(d)), ["dots", "run.jsonl"])
            self.assertTrue(os.listdir(os.path.join(d, "dots")))
            with open(trace) as f:
                header = json.loads(f.readline())
            self.assertEqual(header["format"], "mrdfs-trace")
            self.assertEqual(header["robots"], 2)
            replay = run("replay", trace, "--json", "-")
            self.assertEqual(replay.returncode, 0, replay.stderr)
            sim = json.loads(run("simulate", "--family", "nary:N=2,r=2", "--robots", "2",
                                 "--policy", "random", "--seed", "7", "--json", "-").stdout)
            rep = json.loads(replay.stdout)
            self.assertEqual(rep["exploration_time"], sim["exploration_time"])
            self.assertEqual(rep["multiplicity"], sim["multiplicity"])

    def test_graph_file(self):
        with tempfile.TemporaryDirectory() as d:
            g = os.path.join(d, "triangle.txt")
            with open(g, "w") as f:
                f.write("# a triangle\nroot 0\n0 1\n1 2\n2 0\n")
            r = run("simulate", "--graph", g, "--robots", "1", "--json", "-")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(json.loads(r.stdout)["exploration_time"], 6)
            lit = run("simulate", "--graph", g, "--robots", "1", "--variant", "literal-bounce", "--json", "-")
            self.assertEqual(json.loads(lit.stdout)["exploration_time"], 8)


class BadInput(unittest.TestCase):
    def assertBad(self, r, *fragments):
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        for fragment in fragments:
            self.assertIn(fragment, r.stderr)

    def test_zero_robots(self):
        self.assertBad(run("simulate", "--family", "path:n=3", "--robots", "0"), "at least 1")

    def test_unknown_variant(self):
        self.assertBad(run("simulate", "--family", "path:n=3", "--robots", "1", "--variant", "bogus"),
                       "--variant bogus", "literal-bounce")

    def test_crashes_that_leave_no_survivor(self):
        # crash:f needs f + 1 robots: with no robot count left to search, bad usage.
        self.assertBad(run("verify", "trees:e=2", "--robots", "2", "--variant", "crash:2"),
                       "--variant crash:2 with --robots 2", "needs at least 3 robots")
        self.assertBad(run("simulate", "--family", "path:n=3", "--robots", "2", "--variant", "crash:2"), "crash")

    def test_unknown_reading(self):
        # Issue 12: an unknown reading is named, with the known ones listed.
        self.assertBad(run("verify", "trees:e=2", "--variant", "asynch"), "--variant asynch", "'asynch'", "async")
        self.assertBad(run("verify", "trees:e=2", "--variant", "async+lost:1"), "'lost:1'", "crash:1")
        self.assertBad(run("mutants", "trees:e=1", "--variants", "canonical,bogus"), "--variants canonical,bogus",
                       "'bogus'")

    def test_negative_counts(self):
        # m < 0 and f < 0: the count is named, with what it takes.
        for command in (("verify", "trees:e=2"), ("simulate", "--family", "path:n=3", "--robots", "2")):
            self.assertBad(run(*command, "--variant", "erase-finished:-1"), "'erase-finished:-1'",
                           "erase-finished takes a count", "0 to 254, or inf")
            self.assertBad(run(*command, "--variant", "async+crash:-1"), "'crash:-1'", "crash takes a count")
        self.assertBad(run("verify", "trees:e=2", "--variant", "erase-finished:"), "'erase-finished:'")
        self.assertBad(run("verify", "trees:e=2", "--variant", "crash:255"), "'crash:255'", "0 to 254")

    def test_crashes_that_leave_no_survivor_in_mutants(self):
        # f >= k for every k of the sweep: bad usage, naming the reading and the robots.
        self.assertBad(run("mutants", "trees:e=1", "--robots", "1..2", "--variants", "canonical,async+crash:2"),
                       "--variants canonical,async+crash:2 with --robots 1..2", "async+crash:2 needs at least 3 robots")

    def test_async_with_interleaved(self):
        self.assertBad(run("verify", "trees:e=2", "--variant", "async+interleaved"), "async", "interleaved")

    def test_unknown_family(self):
        self.assertBad(run("simulate", "--family", "spiral:n=3", "--robots", "1"), "spiral")

    def test_disconnected_graph(self):
        with tempfile.TemporaryDirectory() as d:
            g = os.path.join(d, "two.txt")
            with open(g, "w") as f:
                f.write("0 1\n2 3\n")
            self.assertBad(run("simulate", "--graph", g, "--robots", "1"), "disconnected")

    def test_malformed_dot(self):
        with tempfile.TemporaryDirectory() as d:
            g = os.path.join(d, "bad.dot")
            with open(g, "w") as f:
                f.write("graph { 0 -- ; }\n")
            self.assertBad(run("simulate", "--graph", g, "--robots", "1"), "bad.dot")

    def test_missing_graph(self):
        self.assertBad(run("simulate", "--robots", "1"), "exactly one of --graph")

    def test_algorithm_two_on_a_graph(self):
        self.assertBad(run("simulate", "--family", "cycle:n=4", "--robots", "1", "--algorithm", "2"),
                       "trees only")

    def test_trace_that_does_not_replay(self):
        with tempfile.TemporaryDirectory() as d:
            trace = os.path.join(d, "t.jsonl")
            self.assertEqual(run("simulate", "--family", "star:n=3", "--robots", "2", "--trace", trace,
                                 "--no-table").returncode, 0)
            with open(trace) as f:
                lines = f.readlines()
            step0 = json.loads(lines[1])
            # Both robots take port 0: the second breaks the least-used rule.
            step0["moves"] = [0, 0]
            step0["choices"] = [{"vertex": 0, "order": [0, 1], "ports": [0, 0]}]
            lines[1] = json.dumps(step0) + "\n"
            with open(trace, "w") as f:
                f.writelines(lines)
            self.assertBad(run("replay", trace), "t.jsonl:2: robot 1 at vertex 0 at t = 0 took port 0",
                           "least-used rule, Algorithm 1 line 13")

    def test_unreadable_trace(self):
        self.assertBad(run("replay", "/nonexistent/trace.jsonl"), "/nonexistent/trace.jsonl")

    def test_malformed_trace_line(self):
        with tempfile.TemporaryDirectory() as d:
            trace = os.path.join(d, "t.jsonl")
            with open(trace, "w") as f:
                f.write('{"format": "mrdfs-trace", "version": 1, "graph": {"vertices": 2, "edges": [[0, 1]]}, "robots": 1}\n')
                f.write('{"t": 0, "moves": [0]\n')
            self.assertBad(run("replay", trace), "t.jsonl:2", "not valid JSON")

    def test_incomplete_trace_exits_3(self):
        with tempfile.TemporaryDirectory() as d:
            trace = os.path.join(d, "t.jsonl")
            run("simulate", "--family", "path:n=2", "--robots", "1", "--trace", trace, "--no-table")
            with open(trace) as f:
                lines = f.readlines()
            with open(trace, "w") as f:
                f.writelines(lines[:3])
            r = run("replay", trace)
            self.assertEqual(r.returncode, 3, r.stderr)
            self.assertIn("incomplete", r.stderr)

    def test_unwritable_trace_leaves_nothing(self):
        r = run("simulate", "--family", "path:n=2", "--robots", "1", "--trace", "/nonexistent/dir/t.jsonl")
        self.assertBad(r, "/nonexistent/dir/t.jsonl")


def write_minimal_trace(source, target, edit=None):
    """Copies a trace keeping only the required subset (no choices); edit(lines) may change it."""
    with open(source) as f:
        lines = [json.loads(l) for l in f]
    for line in lines:
        line.pop("choices", None)
    if edit:
        edit(lines)
    with open(target, "w") as f:
        for line in lines:
            f.write(json.dumps(line) + "\n")


class Certify(unittest.TestCase):
    def test_the_models_own_trace_conforms(self):
        with tempfile.TemporaryDirectory() as d:
            trace, minimal = os.path.join(d, "t.jsonl"), os.path.join(d, "min.jsonl")
            run("simulate", "--family", "nary:N=3,r=2", "--robots", "3", "--policy", "random",
                "--trace", trace, "--no-table")
            write_minimal_trace(trace, minimal)
            cert = os.path.join(d, "cert.json")
            r = run("certify", trace, minimal, "--json", cert, "--implementation", "reference")
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            with open(cert) as f:
                c = json.load(f)
            self.assertEqual(c["verdict"], "conforms")
            self.assertEqual(c["runs"], 2)
            self.assertEqual(c["implementation"], "reference")
            self.assertGreater(c["steps_checked"], 0)

    def test_least_used_departure_is_explained(self):
        with tempfile.TemporaryDirectory() as d:
            trace, bad = os.path.join(d, "t.jsonl"), os.path.join(d, "bad.jsonl")
            run("simulate", "--family", "star:n=3", "--robots", "2", "--trace", trace, "--no-table")

            def both_take_port_0(lines):
                lines[1]["moves"] = [0, 0]
            write_minimal_trace(trace, bad, both_take_port_0)
            junit = os.path.join(d, "cert.xml")
            r = run("certify", bad, "--junit", junit)
            self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
            self.assertIn("robot 1 at vertex 0 at t = 0 took port 0 with 1 departure while port 1 (0 departures), "
                          "port 2 (0 departures) were eligible: least-used rule, Algorithm 1 line 13", r.stdout)
            self.assertIn("device at vertex 0", r.stdout)
            with open(junit) as f:
                self.assertIn("<failure", f.read())

    def test_retreat_rule_departure_is_explained(self):
        with tempfile.TemporaryDirectory() as d:
            trace, bad = os.path.join(d, "t.jsonl"), os.path.join(d, "bad.jsonl")
            run("simulate", "--family", "path:n=2", "--robots", "1", "--trace", trace, "--no-table")

            def terminate_at_leaf(lines):
                lines[3]["moves"] = [None]  # t = 2: at the leaf, the robot must go back
            write_minimal_trace(trace, bad, terminate_at_leaf)
            r = run("certify", bad)
            self.assertEqual(r.returncode, 1, r.stdout)
            self.assertIn("robot 0 at vertex 2 at t = 2 terminated away from the root; it must return by its "
                          "original entrance edge (Algorithm 1 line 15)", r.stdout)
            self.assertNotIn("took terminate", r.stdout)

    def test_incomplete_trace(self):
        with tempfile.TemporaryDirectory() as d:
            trace, short = os.path.join(d, "t.jsonl"), os.path.join(d, "short.jsonl")
            run("simulate", "--family", "path:n=2", "--robots", "1", "--trace", trace, "--no-table")

            def cut(lines):
                del lines[3:]
            write_minimal_trace(trace, short, cut)
            r = run("certify", short)
            self.assertEqual(r.returncode, 3, r.stdout)
            self.assertIn("incomplete", r.stdout)

    def test_claims_are_checked_on_a_conforming_trace(self):
        with tempfile.TemporaryDirectory() as d:
            run("verify", "graphs:n=5,index=46", "--robots", "2", "--claims", "lemma2", "--counterexamples", d)
            cert = os.path.join(d, "cert.json")
            r = run("certify", os.path.join(d, "lemma2.trace.jsonl"), "--json", cert)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)  # it conforms; the finding is the paper's
            self.assertIn("claim lemma2 fails on this execution: the robots finish at different times: "
                          "robot 0 at 10, robot 1 at 12", r.stdout)
            with open(cert) as f:
                claims = json.load(f)["traces"][0]["claims"]
            self.assertEqual(claims["lemma2"], "fails")
            self.assertEqual(claims["theorem1"], "holds")
            self.assertEqual(claims["theorem3"], "not applicable")

    def test_unreadable_trace_is_bad_input(self):
        r = run("certify", "/nonexistent.jsonl")
        self.assertEqual(r.returncode, 2)
        self.assertIn("/nonexistent.jsonl", r.stderr)


EXAMPLES = os.path.join(SOURCE, "examples", "python")
PYTHON = shlex.quote(sys.executable)  # not a pyenv shim on PATH, which can take seconds to start


class CertifyLive(unittest.TestCase):
    def test_python_example_conforms_on_every_small_tree_and_graph(self):
        # The bar: every tree up to 8 edges and every rooted graph up to
        # 5 vertices, k up to 3 (announcement orders sampled: 4 runs each).
        with tempfile.TemporaryDirectory() as d:
            cert = os.path.join(d, "cert.json")
            r = run("certify", "--exec", PYTHON + " " + os.path.join(EXAMPLES, "mrdfs_robots.py"),
                    "trees:e=1..8", "graphs:n=1..5", "--robots", "1..3", "--orders", "sample",
                    "--max-runs", "4", "--json", cert)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            with open(cert) as f:
                c = json.load(f)
            self.assertEqual(c["verdict"], "sampled")  # orders sampled: not "conforms" (docs/certify.md, "Verdicts")
            # 485 trees and 74 rooted graphs, k = 1..3.
            self.assertEqual(c["checks"], (485 + 74) * 3)
            self.assertEqual(c["runs"], 4 * c["checks"])

    def test_every_order_on_small_trees(self):
        r = run("certify", "--exec", PYTHON + " " + os.path.join(EXAMPLES, "mrdfs_robots.py"),
                "trees:e=1..4", "--robots", "2", "--max-runs", "100000")
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("every announcement order tried", r.stdout)
        self.assertIn("conforms on 16 instance x k checks (948 runs", r.stdout)

    def test_faulty_example_is_rejected_with_the_rule_named(self):
        r = run("certify", "--exec", PYTHON + " " + os.path.join(EXAMPLES, "mrdfs_robots_faulty.py"),
                "trees:e=1..4", "--robots", "1..2")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("robot 1 at vertex 0 at t = 0 took port 1 with 1 departure while port 0 "
                      "(0 departures) was eligible: least-used rule, Algorithm 1 line 13", r.stdout)

    def test_crash_timeout_and_garbage_are_reported(self):
        cases = [
            ("sleep 30", "no answer within 1 s"),
            # Stays alive after its bad answer, so that the answer is read before
            # any request could find its input closed.
            ("sh -c 'echo 1; sleep 30'", "the first answer must be"),
            # Says hello and exits: the next request finds its input closed, or its
            # answer finds its output closed, whichever comes first.
            (PYTHON + " -c 'print(\"{\\\"type\\\": \\\"hello\\\"}\", flush=True)'",
             ("closed its output", "stopped reading its input")),
        ]
        for command, message in cases:
            r = run("certify", "--exec", command, "trees:e=1", "--robots", "1", "--timeout", "1")
            self.assertEqual(r.returncode, 1, command + ": " + r.stdout + r.stderr)
            if isinstance(message, tuple):
                self.assertTrue(any(m in r.stdout for m in message), r.stdout)
                self.assertIn("(it exited with status 0)", r.stdout)
            else:
                self.assertIn(message, r.stdout, command)


class Mutants(unittest.TestCase):
    def test_every_mutant_is_killed(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "mutants.json")
            r = run("mutants", "trees:e=1..3", "graphs:n=2..3", "--robots", "1..2", "--variants",
                    "canonical,async,crash:1,async+erase-finished:inf,durations:2", "--json", out)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertIn("mutants: 13 of 13 killed", r.stdout)
            with open(out) as f:
                report = json.load(f)
            self.assertEqual(report["version"], 2)
            self.assertEqual(report["variants"],
                             ["canonical", "async", "crash:1", "async+erase-finished:inf", "durations:2"])
            by_name = {row["mutant"]: row for row in report["mutants"]}
            self.assertEqual(len(by_name), 13)
            for row in report["mutants"]:
                self.assertFalse(row["survives"], row["mutant"])
            # Each is caught where the issue expects it, with the rule named.
            self.assertGreater(by_name["no-least-used"]["killed_by"]["certify"], 0)
            self.assertIn("least-used rule, Algorithm 1 line 13", by_name["most-used"]["readings"]["canonical"]["example"])
            self.assertGreater(by_name["return-not-finished"]["killed_by"]["no-termination"], 0)
            self.assertGreater(by_name["terminate-anywhere"]["killed_by"]["theorem1"], 0)
            self.assertGreater(by_name["literal-bounce"]["killed_by"]["lemma1"], 0)

            # The faults of the new readings, each under its reading and by its claim.
            def kills(mutant, reading, claim):
                return by_name[mutant]["readings"][reading]["killed_by"][claim]
            self.assertGreater(kills("never-terminate", "async", "termination"), 0)
            # Issue 25: a traversal of D + 1 time units breaks the time bounds scaled by D.
            self.assertGreater(kills("durations-overrun", "durations:2", "theorem1-scaled"), 0)
            self.assertGreater(kills("durations-overrun", "durations:2", "lemma4-scaled"), 0)
            self.assertFalse(by_name["durations-overrun"]["readings"]["canonical"]["killed"])
            self.assertGreater(kills("bounce-chooses", "canonical", "sync-in-async"), 0)
            self.assertGreater(kills("crash-marks-finished", "crash:1", "crash-tolerance"), 0)
            self.assertGreater(kills("erasure-ignored", "async+erase-finished:inf", "erasure-nontermination"), 0)
            self.assertGreater(kills("retreat-forgets", "async", "lemma3-subtree"), 0)
            self.assertGreater(kills("most-used", "async", "theorem3-work"), 0)
            self.assertGreater(kills("bounce-not-finished", "async", "remark1-work"), 0)
            # A fault that needs crashes (or erasures) is no fault without them.
            self.assertEqual(by_name["crash-marks-finished"]["killed_under"], ["crash:1"])
            self.assertEqual(by_name["erasure-ignored"]["killed_under"], ["async+erase-finished:inf"])


class Verify(unittest.TestCase):
    def test_default_sweep_reports_the_findings(self):
        r = run("verify")
        self.assertEqual(r.returncode, 1, r.stderr)  # counterexamples exist: lemma2, lemma3-statement
        self.assertRegex(r.stdout, r"lemma2 +\| graphs \| +1674 \| +388971 \| fails")
        self.assertRegex(r.stdout, r"theorem1 +\| graphs \| +1674 \| +388971 \| holds")
        self.assertIn("robot 0 at 10, robot 1 at 12", r.stdout)

    def test_the_baseline_of_known_findings_passes(self):
        baseline = os.path.join(SOURCE, "docs", "baselines", "default.json")
        r = run("verify", "--baseline", baseline)
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("every row agrees", r.stdout)

    def test_each_shard_agrees_with_its_pinned_baseline(self):
        # docs/ci.md's job matrix: shard i of 2 of the default sweep against docs/baselines/default-shard-i-of-2.json.
        for i in range(2):
            baseline = os.path.join(SOURCE, "docs", "baselines", "default-shard-%d-of-2.json" % i)
            r = run("verify", "--shard", "%d/2" % i, "--baseline", baseline)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertIn("every row agrees", r.stdout)
        # A shard is not the whole sweep: against the unsharded baseline its rows differ.
        r = run("verify", "--shard", "0/2", "--baseline", os.path.join(SOURCE, "docs", "baselines", "default.json"))
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)

    def test_counterexample_replays(self):
        with tempfile.TemporaryDirectory() as d:
            r = run("verify", "graphs:n=5,index=46", "--robots", "2", "--claims", "lemma2",
                    "--counterexamples", d)
            self.assertEqual(r.returncode, 1, r.stderr)
            traces = [f for f in os.listdir(d) if f.endswith(".jsonl")]
            self.assertEqual(len(traces), 1)
            replay = run("replay", os.path.join(d, traces[0]), "--json", "-")
            self.assertEqual(replay.returncode, 0, replay.stderr)
            self.assertEqual(json.loads(replay.stdout)["finish_times"], [10, 12])

    def test_bad_spec_and_robots(self):
        r = run("verify", "trees:e=1..x")
        self.assertEqual(r.returncode, 2)
        self.assertIn("'x' is not a number", r.stderr)
        self.assertEqual(run("verify", "trees:e=2", "--robots", "0").returncode, 2)
        # One parser of --robots for every command: lists where k is a set, ranges where a loop.
        with tempfile.TemporaryDirectory() as d:
            report = os.path.join(d, "r.json")
            r = run("sample", "trees:e=3", "--robots", "1,3", "--runs", "1", "--seed", "1", "--claims", "theorem1",
                    "--json", report)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(report) as f:
                self.assertEqual(sorted({row["robots"] for row in json.load(f)["rows"]}), [1, 3])
        r = run("certify", "--exec", "true", "trees:e=1", "--robots", "1,2")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--robots 1,2: expected K or A..B here", r.stderr)

    def test_state_limit_is_incomplete(self):
        with tempfile.TemporaryDirectory() as d:
            report = os.path.join(d, "r.json")
            # Claims that hold: a counterexample found before the limit would exit 1.
            r = run("verify", "trees:e=6", "--robots", "3", "--max-states", "10", "--claims", "lemma1,theorem1",
                    "--json", report)
            self.assertEqual(r.returncode, 3, r.stdout + r.stderr)
            self.assertIn("incomplete", r.stdout + r.stderr)
            self.assertTrue(os.path.exists(report))


class Tightness(unittest.TestCase):
    def test_table_and_report(self):
        with tempfile.TemporaryDirectory() as d:
            report = os.path.join(d, "r.json")
            r = run("verify", "trees:e=4", "--robots", "2", "--claims", "theorem3-competitive", "--tightness",
                    "--json", report)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            # On 4 edges two robots reach 3/2 of the offline optimum: t_c = 6, OPT_2 = 4.
            self.assertIn("remark3: k = 2: worst t_c/OPT_k = 3/2", r.stdout)
            with open(report) as f:
                t = json.load(f)["tightness"]
            self.assertEqual(t["measures"], ["opt", "lower-bound", "theorem2", "e+r"])
            worst = t["rows"][0]["worst"]["opt"]
            self.assertEqual((worst["ratio"], worst["time"], worst["reference"]), ("3/2", 6, "4"))
            # The execution replays to t_c = 6 (its length is the number of steps).
            self.assertEqual(len(worst["joint_moves"]), 7)

    def test_counterexample_is_drawn(self):
        with tempfile.TemporaryDirectory() as d:
            r = run("verify", "trees:e=2", "--robots", "1", "--claims", "lemma3-statement", "--counterexamples", d)
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertEqual(sorted(os.listdir(d)), ["lemma3-statement.dot", "lemma3-statement.trace.jsonl"])
            with open(os.path.join(d, "lemma3-statement.dot")) as f:
                self.assertTrue(f.read().startswith("graph mrdfs {"))


class Findings(unittest.TestCase):
    DOCS = os.path.join(SOURCE, "docs")
    REPORTS = os.path.join(DOCS, "findings")

    def test_the_page_is_what_the_reports_give(self):
        with tempfile.TemporaryDirectory() as d:
            page = os.path.join(d, "findings.md")
            r = run("findings", os.path.join(self.REPORTS, "verify.json"),
                    "--variants", os.path.join(self.REPORTS, "variants.json"),
                    "--proofs", os.path.join(self.REPORTS, "prove.json"),
                    "--durations", os.path.join(self.REPORTS, "durations.json"),
                    "--linear-bound", *[os.path.join(self.REPORTS, f"linear-bound-k{k}.json") for k in (2, 3, 4)],
                    "--figures", os.path.join(d, "findings"), "--html", os.path.join(d, "findings.html"),
                    "--out", page)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(page) as f, open(os.path.join(self.DOCS, "findings.md")) as g:
                self.assertEqual(f.read(), g.read(), "docs/findings.md is stale: run scripts/findings")
            for html in ("findings.html", "findings-durations.html"):
                with open(os.path.join(d, html)) as f, open(os.path.join(self.DOCS, html)) as g:
                    self.assertEqual(f.read(), g.read(), f"docs/{html} is stale: run scripts/findings")
            for dot in os.listdir(os.path.join(d, "findings")):
                with open(os.path.join(d, "findings", dot)) as f, open(os.path.join(self.REPORTS, dot)) as g:
                    self.assertEqual(f.read(), g.read(), dot)

    def test_the_reports_agree_with_a_fresh_sweep(self):
        # The canonical report's rows (executions, times, violations) are what the sweep gives now.
        r = run("verify", "trees:e=1..9", "graphs:n=2..5", "nary:N=2,r=4", "nary:N=5,r=2", "--robots", "1..3",
                "--baseline",
                os.path.join(self.REPORTS, "verify.json"))
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertIn("every row agrees", r.stdout)

    def test_refuted_claims_are_listed_with_their_smallest_instance(self):
        with open(os.path.join(self.DOCS, "findings.md")) as f:
            page = f.read()
        self.assertIn("| `lemma2` | **refuted** |", page)
        self.assertIn("`graphs:n=5,index=46` (5 vertices, root 4, edges 0-2, 0-3, 0-4, 1-4, 2-3, 2-4, 3-4), k = 2", page)
        self.assertIn("| `nary-symmetry` | **refuted** |", page)
        self.assertIn("| `theorem1` | holds up to the sizes checked |", page)

    def test_bad_reports(self):
        r = run("findings", "/nonexistent.json")
        self.assertEqual(r.returncode, 2)
        self.assertIn("cannot read", r.stderr)
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.json")
            with open(bad, "w") as f:
                json.dump({"version": 1, "specs": []}, f)
            out = os.path.join(d, "page.md")
            r = run("findings", bad, "--out", out)
            self.assertEqual(r.returncode, 2)
            self.assertIn('missing "rows"', r.stderr)
            self.assertFalse(os.path.exists(out))


class Report(unittest.TestCase):
    """The HTML report: mrdfs report REPORT.json --html and mrdfs verify --html."""

    def test_verify_and_report_write_the_same_page_of_a_run(self):
        with tempfile.TemporaryDirectory() as d:
            r = run("verify", "trees:e=1..3", "--robots", "1..2", "--json", os.path.join(d, "r.json"),
                    "--html", os.path.join(d, "verify.html"))
            self.assertEqual(r.returncode, 1, r.stderr)  # lemma3-statement fails on trees:e=2
            r = run("report", os.path.join(d, "r.json"), "--html", os.path.join(d, "report.html"))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("wrote " + os.path.join(d, "report.html"), r.stdout)
            with open(os.path.join(d, "verify.html")) as f:
                verify_page = f.read()
            with open(os.path.join(d, "report.html")) as f:
                report_page = f.read()
            self.assertIn('<article class="counterexample" id="cx-lemma3-statement"', report_page)
            # The same tables and animations; only the source named on the page differs.
            strip = lambda page: page.replace("r.json", "X").replace("mrdfs verify", "X").replace("mrdfs report", "X")
            self.assertEqual(strip(verify_page), strip(report_page))
            self.assertEqual(sorted(os.listdir(d)), ["r.json", "report.html", "verify.html"])

    def test_bad_input_writes_nothing(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "page.html")
            r = run("report", "/nonexistent.json", "--html", out)
            self.assertEqual(r.returncode, 2)
            self.assertIn("cannot read", r.stderr)
            r = run("report", os.path.join(SOURCE, "docs", "findings", "verify.json"))
            self.assertEqual(r.returncode, 2)
            self.assertIn("expected --html OUT.html", r.stderr)
            bad = os.path.join(d, "bad.json")
            with open(os.path.join(SOURCE, "docs", "findings", "verify.json")) as f:
                report = json.load(f)
            for claim in report["claims"]:
                if claim["id"] == "lemma2":
                    claim["smallest_counterexample"]["joint_moves"][3] = [0, 0]
            with open(bad, "w") as f:
                json.dump(report, f)
            r = run("report", bad, "--html", out)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("counterexample of lemma2 on graphs:n=5,index=46", r.stderr)
            self.assertIn("at t = 3 took port 0, which is not eligible", r.stderr)
            self.assertEqual(sorted(os.listdir(d)), ["bad.json"])


class Claims(unittest.TestCase):
    def test_catalogue_lists_every_claim_verify_knows(self):
        r = run("claims", "--json", "-")
        self.assertEqual(r.returncode, 0, r.stderr)
        ids = [c["id"] for c in json.loads(r.stdout)]
        for claim in ("lemma1", "lemma2", "theorem1", "lemma3-proof", "theorem3"):
            self.assertIn(claim, ids)
        text = run("claims").stdout
        self.assertIn("lemma2             [graphs]", text)
        # Every listed id is accepted by verify --claims.
        self.assertEqual(run("verify", "trees:e=1", "--robots", "1", "--claims", ",".join(ids)).returncode, 0)


class Help(unittest.TestCase):
    def test_help_lists_subcommands_and_exit_codes(self):
        r = run("--help")
        self.assertEqual(r.returncode, 0)
        for word in ("simulate", "replay", "generate", "Exit status"):
            self.assertIn(word, r.stdout)

    def test_subcommand_help(self):
        r = run("simulate", "--help")
        self.assertEqual(r.returncode, 0)
        self.assertIn("--policy", r.stdout)
        self.assertIn("literal-bounce", r.stdout)

    def test_help_topics(self):
        self.assertEqual(run("help", "variants").returncode, 0)
        self.assertEqual(run("help", "exit-codes").returncode, 0)
        self.assertEqual(run("help", "nonsense").returncode, 2)


# A small sweep that finishes at once: every rooted tree up to 3 edges, k = 1.
SMALL = ["verify", "trees:e=1..3", "--robots", "1", "--claims", "lemma1,theorem1"]


def dead_pid():
    """A process id that no running process has (that of a process that has ended)."""
    p = subprocess.Popen(["true"])
    p.wait()
    return p.pid


class OutputFiles(unittest.TestCase):
    """Issue 20, defects 6 and 11: what an output path names decides how it is written,
    and every output is checked before the sweep."""

    def assertReport(self, path):
        with open(path) as f:
            report = json.load(f)
        self.assertEqual(report["instances"], 7)
        self.assertTrue(report["complete"])

    def test_a_symlink_keeps_its_place_and_its_target_gets_the_report(self):
        with tempfile.TemporaryDirectory() as d:
            target = os.path.join(d, "target.json")
            with open(target, "w") as f:
                f.write("old\n")
            os.chmod(target, 0o640)
            os.symlink("target.json", os.path.join(d, "link.json"))
            os.makedirs(os.path.join(d, "sub"))
            os.symlink("../link.json", os.path.join(d, "sub", "chain.json"))  # a link to a link
            r = run(*SMALL, "--json", os.path.join(d, "sub", "chain.json"))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue(os.path.islink(os.path.join(d, "link.json")))
            self.assertTrue(os.path.islink(os.path.join(d, "sub", "chain.json")))
            self.assertReport(target)
            self.assertEqual(os.stat(target).st_mode & 0o777, 0o640)  # the permissions stay
            self.assertEqual(sorted(os.listdir(d)), ["link.json", "sub", "target.json"])
            # A link to a file not there yet: the file is made where it points.
            os.symlink("made.json", os.path.join(d, "dangling.json"))
            r = run(*SMALL, "--junit", os.path.join(d, "dangling.json"))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue(os.path.islink(os.path.join(d, "dangling.json")))
            with open(os.path.join(d, "made.json")) as f:
                self.assertIn("<testsuites>", f.read())

    def test_a_fifo_is_written_through_to_its_reader(self):
        with tempfile.TemporaryDirectory() as d:
            fifo = os.path.join(d, "fifo")
            os.mkfifo(fifo)
            process = subprocess.Popen([MRDFS, *SMALL, "--json", fifo], stdout=subprocess.PIPE,
                                       stderr=subprocess.PIPE, text=True)
            with open(fifo) as f:  # the reader the report goes to
                received = f.read()
            stdout, stderr = process.communicate(timeout=120)
            self.assertEqual(process.returncode, 0, stderr)
            self.assertEqual(json.loads(received)["instances"], 7)
            self.assertTrue(stat.S_ISFIFO(os.lstat(fifo).st_mode))
            self.assertEqual(os.listdir(d), ["fifo"])

    def test_a_character_device_stays_a_device(self):
        with tempfile.TemporaryDirectory() as d:
            null = os.path.join(d, "null")
            try:
                os.mknod(null, 0o666 | stat.S_IFCHR, os.makedev(1, 3))  # what /dev/null is
            except PermissionError:
                self.skipTest("making a device node needs root")
            for option in ("--json", "--junit", "--html", "--write-baseline"):
                r = run(*SMALL, option, null)
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assertTrue(stat.S_ISCHR(os.lstat(null).st_mode), option)
            r = run(*SMALL, "--checkpoint", null)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue(stat.S_ISCHR(os.lstat(null).st_mode))
            self.assertEqual(os.listdir(d), ["null"])
        self.assertTrue(stat.S_ISCHR(os.stat("/dev/null").st_mode))

    def test_dev_stdout_writes_to_standard_output_in_order(self):
        r = run(*SMALL, "--json", "/dev/stdout")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(r.stdout.startswith("claim "), r.stdout[:80])
        report = json.loads(r.stdout[r.stdout.index("\n{") + 1:])
        self.assertEqual(report["instances"], 7)
        # Standard output redirected to a file: the file keeps the table and gets the report after it.
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "out.txt")
            with open(out, "w") as f:
                inode = os.fstat(f.fileno()).st_ino
                code = subprocess.run([MRDFS, *SMALL, "--json", "/dev/stdout"], stdout=f, timeout=120).returncode
            self.assertEqual(code, 0)
            self.assertEqual(os.stat(out).st_ino, inode)
            with open(out) as f:
                text = f.read()
            self.assertTrue(text.startswith("claim "), text[:80])
            self.assertEqual(json.loads(text[text.index("\n{") + 1:])["instances"], 7)
            self.assertTrue(os.path.islink("/dev/stdout") or stat.S_ISCHR(os.stat("/dev/stdout").st_mode))

    def test_an_unwritable_output_is_refused_before_the_sweep(self):
        with tempfile.TemporaryDirectory() as d:
            missing = os.path.join(d, "no", "such", "dir", "out")
            for option in ("--json", "--junit", "--html", "--write-baseline", "--checkpoint"):
                r = run(*SMALL, option, missing)
                self.assertEqual(r.returncode, 2, option + r.stdout + r.stderr)
                self.assertIn(f"{option} {missing}: cannot write here", r.stderr)
                self.assertEqual(r.stdout, "", option)  # nothing searched
            r = run(*SMALL, "--json", d)
            self.assertEqual(r.returncode, 2)
            self.assertIn(f"--json {d}: is a directory", r.stderr)
            self.assertEqual(r.stdout, "")
            r = run("sample", "trees:e=2", "--runs", "1", "--json", missing)
            self.assertEqual(r.returncode, 2)
            self.assertIn(f"--json {missing}: cannot write here", r.stderr)
            r = run("merge", "x.json", "--json", missing)
            self.assertEqual(r.returncode, 2)
            self.assertIn(f"--json {missing}: cannot write here", r.stderr)

    def test_two_outputs_in_one_file_are_bad_usage(self):
        with tempfile.TemporaryDirectory() as d:
            f = os.path.join(d, "f.json")
            os.symlink("f.json", os.path.join(d, "alias.json"))
            for first, second, path in (("--json", "--checkpoint", f), ("--json", "--junit", f),
                                        ("--html", "--write-baseline", f),
                                        ("--json", "--junit", os.path.join(d, "alias.json"))):
                r = run(*SMALL, first, f, second, path)
                self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
                self.assertIn(f"{first} {f} and {second} {path} name the same file", r.stderr)
                self.assertEqual(r.stdout, "")
                self.assertFalse(os.path.exists(f))
            # --resume F keeps checkpointing into F: a report there would end the resume.
            checkpoint = os.path.join(d, "c.json")
            self.assertEqual(run(*SMALL, "--checkpoint", checkpoint).returncode, 0)
            r = run(*SMALL, "--resume", checkpoint, "--json", checkpoint)
            self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
            self.assertIn(f"--json {checkpoint} and --resume {checkpoint} name the same file", r.stderr)
            # Devices may take several outputs.
            self.assertEqual(run(*SMALL, "--json", "/dev/null", "--junit", "/dev/null").returncode, 0)

    def test_temporary_files_of_a_killed_run_are_removed_by_the_next(self):
        with tempfile.TemporaryDirectory() as d:
            report = os.path.join(d, "r.json")
            stale = f"{report}.partial.{dead_pid()}"
            alive = f"{report}.partial.{os.getpid()}"  # a running process's: left alone
            other = os.path.join(d, "other.json.partial.1")
            for path in (stale, alive, other):
                with open(path, "w") as f:
                    f.write("half a report")
            r = run(*SMALL, "--json", report)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertReport(report)
            self.assertEqual(sorted(os.listdir(d)), sorted(["r.json", os.path.basename(alive), "other.json.partial.1"]))


class Limits(unittest.TestCase):
    """Issue 20, defects 9 and 10: limits that must mean what they say, or be refused by name."""

    def assertBad(self, r, *fragments):
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertEqual(r.stdout, "")
        for fragment in fragments:
            self.assertIn(fragment, r.stderr)

    def test_time_limits_past_the_clock_are_no_limit(self):
        for limit in ("inf", "1e10", "1e400", "0"):
            r = run(*SMALL, "--time-limit", limit)
            self.assertEqual(r.returncode, 0, limit + r.stdout + r.stderr)
            self.assertNotIn("INCOMPLETE", r.stdout)

    def test_time_limits_that_are_not_times_are_refused(self):
        for limit in ("nan", "-1", "-inf", "ten", "1e-400", ""):
            self.assertBad(run(*SMALL, "--time-limit", limit), f"--time-limit {limit}: expected a number of seconds")
        self.assertBad(run("sample", "trees:e=2", "--runs", "1", "--time-limit", "nan"), "--time-limit nan")

    def test_counts_that_wrap_around_are_refused(self):
        self.assertBad(run(*SMALL, "--max-states", "-1"), "--max-states -1: expected a non-negative integer")
        self.assertBad(run(*SMALL, "--max-states", "18446744073709551616"), "--max-states 18446744073709551616")
        for jobs in ("256", "-1", "4294967296"):
            self.assertBad(run(*SMALL, "--jobs", jobs), f"--jobs {jobs}")
        self.assertBad(run(*SMALL, "--jobs", "256"), "--jobs 256: at most 255 worker threads")
        self.assertBad(run("sample", "trees:e=2", "--runs", "1", "--jobs", "-1"), "--jobs -1")
        r = run(*SMALL, "--jobs", "255")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("jobs: 255", r.stdout)

    def test_other_limits_of_long_runs(self):
        self.assertBad(run(*SMALL, "--checkpoint-interval", "nan"), "--checkpoint-interval nan")
        self.assertBad(run(*SMALL, "--checkpoint-interval", "-2"), "--checkpoint-interval -2")
        self.assertBad(run(*SMALL, "--rank-timeout", "0"), "--rank-timeout 0")
        with tempfile.TemporaryDirectory() as d:
            checkpoint = os.path.join(d, "c.json")
            r = run(*SMALL, "--checkpoint", checkpoint, "--checkpoint-interval", "inf")
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(checkpoint) as f:
                self.assertEqual(json.load(f)["instances"], 7)  # at the end

    def test_an_empty_reduction_list_is_not_none(self):
        for text in ("", ",", "robot-symmetry,", ",automorphisms", "robot-symmetry,,automorphisms"):
            self.assertBad(run(*SMALL, "--reductions", text), f"--reductions '{text}': expected 'none' or")

    def test_a_variant_named_twice_is_searched_once(self):
        with tempfile.TemporaryDirectory() as d:
            one, two = os.path.join(d, "one.json"), os.path.join(d, "two.json")
            self.assertEqual(run(*SMALL, "--variant", "async", "--json", one).returncode, 0)
            r = run(*SMALL, "--variant", "async,async,async", "--json", two)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(one) as f, open(two) as g:
                a, b = json.load(f), json.load(g)
            self.assertEqual(b["variants"], ["async"])
            self.assertEqual(b["searches"], a["searches"])
            self.assertEqual(b["claims"], a["claims"])
        r = run("verify", "trees:e=1", "--robots", "2", "--variant", "async+crash:1,crash:1+async", "--claims", "none")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("1 searches", r.stdout)


class BadFiles(unittest.TestCase):
    """Issue 20, defect 9: input that crashed or hung, each now exit 2 with the file named."""

    def assertBad(self, r, *fragments):
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr[:2000])
        self.assertLess(len(r.stderr), 2000, r.stderr[:2000])
        for fragment in fragments:
            self.assertIn(fragment, r.stderr)

    def test_dot_nested_thirty_thousand_deep(self):
        with tempfile.TemporaryDirectory() as d:
            g = os.path.join(d, "deep.dot")
            with open(g, "w") as f:
                f.write("graph {\n" + "{" * 30000 + "0 -- 1" + "}" * 30000 + "\n}\n")
            self.assertBad(run("verify", "file:" + g), f"{g}:2: braces nested more than 256 deep")
            self.assertBad(run("simulate", "--graph", g, "--robots", "1"), "braces nested more than 256 deep")
            # Braces in strings and comments are not nesting; a shallow subgraph reads.
            with open(g, "w") as f:
                f.write('graph { label="' + "{" * 1000 + '"; /* ' + "{" * 1000 + " */\n// {{{{\n"
                        "subgraph { 0 -- 1 } 1 -- 2 }\n")
            r = run("simulate", "--graph", g, "--robots", "1", "--json", "-")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(json.loads(r.stdout)["edges"], 2)

    def test_json_nested_a_hundred_thousand_deep(self):
        with tempfile.TemporaryDirectory() as d:
            deep = os.path.join(d, "deep.json")
            with open(deep, "w") as f:
                f.write('{"version": ' + "[" * 100000 + "]" * 100000 + "}")
            self.assertBad(run(*SMALL, "--baseline", deep), f"--baseline {deep}: at /version: expected")
            self.assertBad(run(*SMALL, "--resume", deep), f"--resume {deep}: at /version: expected")
            self.assertBad(run("merge", deep), f"{deep}: at /version: expected")
            with open(deep, "w") as f:
                f.write("[" * 100000 + "]" * 100000)
            self.assertBad(run("merge", deep), f"{deep}: at /: expected a report")

    def test_endless_files_are_read_up_to_a_limit(self):
        r = run("verify", "file:/dev/zero")
        self.assertBad(r, "/dev/zero: more than 64 MiB")
        with tempfile.TemporaryDirectory() as d:
            g6 = os.path.join(d, "zero.g6")
            os.symlink("/dev/zero", g6)
            self.assertBad(run("verify", "file:" + g6), f"{g6}: more than 64 MiB")
            self.assertBad(run("simulate", "--graph", g6, "--robots", "1"), f"{g6}: more than 64 MiB")
            self.assertBad(run(*SMALL, "--baseline", "/dev/zero"), "--baseline /dev/zero: more than 256 MiB")

    def test_sigterm_while_a_graph_file_is_read(self):
        with tempfile.TemporaryDirectory() as d:
            fifo = os.path.join(d, "graph.txt")
            os.mkfifo(fifo)
            process = subprocess.Popen([MRDFS, "verify", "file:" + fifo], stdout=subprocess.PIPE,
                                       stderr=subprocess.PIPE, text=True)
            with open(fifo, "w") as writer:  # opens once mrdfs reads, and never ends the file
                writer.write("0 1\n")
                writer.flush()
                time.sleep(0.2)
                process.send_signal(signal.SIGTERM)
                stdout, stderr = process.communicate(timeout=60)
            self.assertEqual(process.returncode, 2, stdout + stderr)
            self.assertIn(f"{fifo}: reading stopped by a signal", stderr)
            self.assertEqual(stdout, "")

    def test_a_graph_from_a_pipe_is_read_once(self):
        # file:<(mrdfs generate ...): the specs are parsed once for the count and the feed.
        read, write = os.pipe()
        os.write(write, b"0 1\n1 2\n")
        os.close(write)
        with tempfile.TemporaryDirectory() as d:
            report = os.path.join(d, "r.json")
            try:
                r = subprocess.run([MRDFS, "verify", f"file:/dev/fd/{read}", "--robots", "1", "--claims", "lemma1",
                                    "--progress", "--json", report], capture_output=True, text=True, timeout=120,
                                   pass_fds=(read,))
            finally:
                os.close(read)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(report) as f:
                self.assertEqual([(row["family"], row["size"]) for row in json.load(f)["rows"]], [("file", 2)])

    def test_counts_past_two_to_the_64(self):
        r = run("generate", "trees:e=47", "--count")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout, "51842285219378800562\n")  # OEIS A000081(48)
        r = run("generate", "trees:e=46", "--count")
        self.assertEqual(r.stdout, "18103111141539779470\n")  # A000081(47), the last below 2^64
        r = run("generate", "random-tree:e=3,seed=0..18446744073709551615", "--count")
        self.assertEqual(r.stdout, "18446744073709551616\n")

    def test_an_existential_claim_confirmed_exits_0_and_one_without_witness_exits_1(self):
        # A witness is not a counterexample: the exit code follows the verdict (README, "Exit codes").
        with tempfile.TemporaryDirectory() as d:
            junit = os.path.join(d, "t.xml")
            r = run("verify", "trees:e=1..2", "--robots", "1", "--variant", "erase-finished:inf", "--claims",
                    "erasure-nontermination", "--junit", junit)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertIn("erasure-nontermination is confirmed by a run of", r.stdout)
            r = run("verify", "trees:e=1..2", "--robots", "1", "--variant", "erase-finished:1", "--claims",
                    "erasure-nontermination", "--junit", junit)
            self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
            with open(junit) as f:  # a failure without a counterexample (it crashed JUnit's writer)
                self.assertIn('<failure message="no run confirms the claim"/>', f.read())

    def test_an_unknown_command_is_named(self):
        r = run("nosuchcommand")
        self.assertEqual(r.returncode, 2)
        self.assertIn("nosuchcommand", r.stderr)


if __name__ == "__main__":
    unittest.main()
