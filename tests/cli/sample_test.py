"""End-to-end tests of `mrdfs sample`: random runs, every claim on every run.

Each test runs the built binary ($MRDFS) on instances small enough to take
seconds, with a fixed --seed, and checks the exit code (0 every claim held on
every run, 1 a claim failed, 2 bad input, 3 incomplete), the JSON report
(mode "sampled", one run counted per (instance, robots, variant, run)), and
that a counterexample written by --counterexamples replays.
"""
import json
import os
import subprocess
import tempfile
import unittest

MRDFS = os.environ.get("MRDFS", "mrdfs")


def run(*args):
    return subprocess.run([MRDFS, *args], capture_output=True, text=True, timeout=120)


class Sample(unittest.TestCase):
    def test_claims_hold_on_every_run_of_random_trees(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "report.json")
            r = run("sample", "random-tree:e=60,seed=1..3", "--robots", "1..4", "--runs", "5",
                    "--seed", "11", "--claims", "lemma1,theorem1,lemma4,theorem2", "--json", out)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertIn("sampled 60 runs, not exhaustive", r.stdout)
            self.assertIn("seed 11", r.stdout)
            with open(out) as f:
                report = json.load(f)
            self.assertEqual(report["mode"], "sampled")
            self.assertEqual(report["seed"], 11)
            self.assertEqual(report["instances"], 3)
            self.assertEqual(report["searches"], 3 * 4 * 5)
            self.assertEqual(report["executions"], "60")
            self.assertTrue(report["complete"])
            self.assertEqual(len(report["rows"]), 4)  # one size, four robot counts
            for row in report["rows"]:
                self.assertEqual(row["instances"], 3)
                self.assertEqual(row["executions"], "15")
                self.assertLessEqual(row["sum_min_time"], row["sum_max_time"])
            for claim in report["claims"]:
                self.assertEqual(claim["verdict"], "holds", claim["id"])
                self.assertEqual(claim["instances"], 60, claim["id"])
                self.assertEqual(claim["holds"], 60, claim["id"])

    def test_same_seed_same_report_for_any_number_of_jobs(self):
        reports = []
        with tempfile.TemporaryDirectory() as d:
            for jobs in ("1", "2"):
                out = os.path.join(d, jobs + ".json")
                r = run("sample", "graphs:n=5", "--robots", "2", "--runs", "20", "--seed", "3",
                        "--claims", "lemma2,theorem1", "--jobs", jobs, "--json", out)
                self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
                with open(out) as f:
                    reports.append(json.load(f))
        for key in ("rows", "claims", "states", "searches"):
            self.assertEqual(reports[0][key], reports[1][key], key)

    def test_lemma2_is_refuted_and_the_counterexample_replays(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "report.json")
            cx = os.path.join(d, "cx")
            r = run("sample", "graphs:n=5", "--robots", "2", "--runs", "20", "--seed", "3",
                    "--claims", "lemma2", "--json", out, "--counterexamples", cx)
            self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
            self.assertIn("lemma2: reproduce with mrdfs simulate --family", r.stdout)
            with open(out) as f:
                claim = json.load(f)["claims"][0]
            self.assertEqual(claim["id"], "lemma2")
            self.assertEqual(claim["verdict"], "fails")
            self.assertGreater(claim["fails"], 0)
            self.assertEqual(claim["instances"], claim["holds"] + claim["fails"])
            found = claim["smallest_counterexample"]
            self.assertEqual(found["robots"], 2)
            self.assertIn("policy random with seed", found["explanation"])
            trace = os.path.join(cx, "lemma2.trace.jsonl")
            replay = run("replay", trace, "--json", "-")
            self.assertEqual(replay.returncode, 0, replay.stderr)
            summary = json.loads(replay.stdout)
            self.assertEqual(summary["exploration_time"], found["time"])
            self.assertNotEqual(len(set(summary["finish_times"])), 1)  # the robots finish apart
            # The run's seed reproduces it under `mrdfs simulate`.
            seed = found["explanation"].rsplit(" ", 1)[1].rstrip(")")
            sim = run("simulate", "--family", found["instance"], "--robots", "2", "--policy", "random",
                      "--seed", seed, "--json", "-")
            self.assertEqual(sim.returncode, 0, sim.stderr)
            self.assertEqual(json.loads(sim.stdout)["finish_times"], summary["finish_times"])

    def test_time_limit_gives_a_partial_report_and_exit_3(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "report.json")
            r = run("sample", "random-tree:e=200,seed=1..1000000", "--robots", "1..20", "--runs", "10",
                    "--seed", "1", "--claims", "lemma1,theorem1", "--time-limit", "0.5", "--json", out)
            self.assertEqual(r.returncode, 3, r.stdout + r.stderr)
            self.assertIn("incomplete", r.stdout)
            with open(out) as f:
                report = json.load(f)
            self.assertFalse(report["complete"])
            self.assertEqual(report["stopped_by"], "time-limit")
            self.assertGreater(report["searches"], 0)


class SampleBadInput(unittest.TestCase):
    def assertBad(self, r, *fragments):
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        for fragment in fragments:
            self.assertIn(fragment, r.stderr)

    def test_zero_runs(self):
        self.assertBad(run("sample", "trees:e=3", "--runs", "0"), "--runs 0")

    def test_zero_robots(self):
        self.assertBad(run("sample", "trees:e=3", "--runs", "2", "--robots", "0"), "--robots 0", "at least 1")

    def test_bad_spec(self):
        self.assertBad(run("sample", "bogus:e=3", "--runs", "2"), "bogus", "unknown family")

    def test_unknown_claim(self):
        self.assertBad(run("sample", "trees:e=3", "--runs", "2", "--claims", "lemma9"), "lemma9")

    def test_runs_not_a_number(self):
        self.assertBad(run("sample", "trees:e=3", "--runs", "many"), "--runs many")

    def test_no_json_left_behind_on_bad_input(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "report.json")
            self.assertBad(run("sample", "trees:e=3", "--runs", "2", "--variant", "nonsense", "--json", out),
                           "nonsense")
            self.assertEqual(os.listdir(d), [])


if __name__ == "__main__":
    unittest.main()
