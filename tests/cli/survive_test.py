"""End-to-end tests of long runs of `mrdfs verify` (issue 13, item 5) and `mrdfs merge`.

A sweep stopped by SIGINT or SIGTERM writes its partial report, marked
incomplete, and exits with 3; one killed by SIGKILL leaves its last checkpoint.
Either way `--resume` continues it, and the final report equals the report of
an uninterrupted run apart from timings ("seconds") and threads ("jobs"). The
runs are killed mid-way: once the checkpoint shows a few instances done and
well before the end. Progress goes to stderr only; --write-baseline writes a
baseline that --baseline accepts; merge turns shard reports into the whole
sweep's report.
"""
import json
import os
import pty
import signal
import subprocess
import tempfile
import time
import unittest

from long_runs import MRDFS, instances_done, reference_run, report_text, run, wait_for_instances

# About a second on one core; its first instances are tiny, its last ones
# (9 edges, k = 3) take most of the time, so there is time to kill it mid-way.
SWEEP = ["verify", "trees:e=1..9", "--robots", "1..3", "--claims", "lemma1,theorem1,lemma4,lemma3-statement"]
SWEEP_INSTANCES = 1204


class Survive(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        # lemma3-statement fails: exit code 1.
        cls.dir, cls.reference, cls.reference_text = reference_run([*SWEEP, "--jobs", "2"], 1)

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def start_and_kill(self, d, sig, after=100, extra=()):
        """Starts the sweep with a checkpoint and kills it with `sig` once `after` instances are done."""
        checkpoint = os.path.join(d, "checkpoint.json")
        report = os.path.join(d, "partial.json")
        process = subprocess.Popen([MRDFS, *SWEEP, "--jobs", "1", "--json", report, "--checkpoint", checkpoint,
                                    "--checkpoint-interval", "0", *extra],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        self.assertTrue(wait_for_instances(process, checkpoint, after),
                        "the sweep ended before it could be killed mid-way")
        process.send_signal(sig)
        stdout, stderr = process.communicate(timeout=120)
        done = instances_done(checkpoint)
        self.assertGreaterEqual(done, after)
        self.assertLess(done, SWEEP_INSTANCES, "killed too late to test a resume")
        return process.returncode, stdout, stderr, checkpoint, report

    def resume_and_compare(self, d, checkpoint, jobs="2"):
        final = os.path.join(d, "final.json")
        r = run(*SWEEP, "--jobs", jobs, "--json", final, "--resume", checkpoint)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)  # the complete verdicts: lemma3-statement fails
        self.assertIn("resuming", r.stderr)
        self.assertEqual(report_text(final), self.reference_text)
        # The checkpoint, kept up by the resumed run, now holds every instance.
        self.assertEqual(instances_done(checkpoint), SWEEP_INSTANCES)

    def test_sigint_writes_the_partial_report_and_resume_gives_the_full_one(self):
        with tempfile.TemporaryDirectory() as d:
            code, stdout, stderr, checkpoint, report = self.start_and_kill(d, signal.SIGINT)
            # lemma3-statement fails on the first trees: a counterexample outranks incomplete.
            self.assertEqual(code, 1, stdout + stderr)
            self.assertIn("SIGINT: stopping", stderr)
            self.assertIn("INCOMPLETE (stopped by interrupted)", stdout)
            self.assertIn("--resume " + checkpoint, stderr)
            with open(report) as f:
                partial = json.load(f)
            self.assertFalse(partial["complete"])
            self.assertEqual(partial["stopped_by"], "interrupted")
            self.assertLess(partial["instances"], SWEEP_INSTANCES)
            self.resume_and_compare(d, checkpoint)

    def test_sigterm_exits_3_when_nothing_failed(self):
        with tempfile.TemporaryDirectory() as d:
            report = os.path.join(d, "partial.json")
            checkpoint = os.path.join(d, "checkpoint.json")
            process = subprocess.Popen([MRDFS, "verify", "trees:e=1..9", "--robots", "1..3", "--claims",
                                        "lemma1,theorem1", "--jobs", "1", "--json", report,
                                        "--checkpoint", checkpoint, "--checkpoint-interval", "0"],
                                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            # The first checkpoint is written once the handlers are in place.
            self.assertTrue(wait_for_instances(process, checkpoint, 50),
                            "the sweep ended before it could be interrupted")
            process.send_signal(signal.SIGTERM)
            stdout, stderr = process.communicate(timeout=120)
            self.assertEqual(process.returncode, 3, stdout + stderr)
            self.assertIn("SIGTERM: stopping", stderr)
            with open(report) as f:
                partial = json.load(f)
            self.assertEqual(partial["stopped_by"], "interrupted")
            self.assertFalse(partial["all_instances_reached"])
            self.assertTrue(all(c["verdict"] == "unknown" for c in partial["claims"]), partial["claims"])

    def test_sigkill_leaves_a_checkpoint_that_resumes_to_the_full_report(self):
        with tempfile.TemporaryDirectory() as d:
            code, _, _, checkpoint, report = self.start_and_kill(d, signal.SIGKILL, after=300)
            self.assertEqual(code, -signal.SIGKILL)
            self.assertFalse(os.path.exists(report))  # killed: no report, and no half-written one
            # The checkpoint counts the time of the run killed; the resumed report adds its own
            # (docs/report-format.md: "seconds", the runs' sum).
            with open(checkpoint) as f:
                before = json.load(f)["seconds"]
            self.assertGreater(before, 0)
            self.resume_and_compare(d, checkpoint, jobs="1")
            with open(os.path.join(d, "final.json")) as f:
                self.assertGreater(json.load(f)["seconds"], before)

    def test_a_checkpoint_of_another_sweep_is_refused(self):
        with tempfile.TemporaryDirectory() as d:
            _, _, _, checkpoint, _ = self.start_and_kill(d, signal.SIGKILL, after=10)
            r = run("verify", "trees:e=1..9", "--robots", "1..2", "--claims", "lemma1,theorem1,lemma4,lemma3-statement",
                    "--resume", checkpoint)
            self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
            self.assertIn("--resume " + checkpoint + ": the checkpoint is of another sweep (--robots: 1,2,3 in the "
                          "checkpoint, 1,2 in this run)", r.stderr)
            with open(checkpoint) as f:
                broken = json.load(f)
            broken["rows"][0]["instances"] = "many"
            with open(checkpoint, "w") as f:
                json.dump(broken, f)
            r = run(*SWEEP, "--resume", checkpoint)
            self.assertEqual(r.returncode, 2)
            self.assertIn("at /rows/0/instances: expected a non-negative integer", r.stderr)
            r = run(*SWEEP, "--resume", os.path.join(d, "missing.json"))
            self.assertEqual(r.returncode, 2)
            self.assertIn("missing.json: cannot read the file", r.stderr)
            r = run(*SWEEP, "--resume", self.reference)
            self.assertEqual(r.returncode, 2)
            self.assertIn("at /checkpoint: missing (this is a report, not a checkpoint", r.stderr)
            r = run(*SWEEP, "--checkpoint", os.path.join(d, "no", "such", "dir", "c.json"))
            self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
            self.assertEqual(r.stdout, "")  # refused before any search

    def test_progress_goes_to_stderr_only(self):
        r = run("verify", "trees:e=1..6", "--robots", "1..2", "--progress")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        lines = [line for line in r.stderr.splitlines() if line.startswith("verify: ")]
        self.assertTrue(lines, r.stderr)
        last = lines[-1]
        self.assertRegex(last, r"^verify: \d+:\d\d 84/84 instances \(100\.0%\), [\d.]+ (k |M )?states/s, "
                               r"RSS \d+ MiB$")
        self.assertNotIn("states/s", r.stdout)
        self.assertNotIn("\r", r.stderr)  # not a terminal: plain lines
        quiet = run("verify", "trees:e=1..6", "--robots", "1..2")
        self.assertNotIn("states/s", quiet.stderr)

    def test_progress_on_a_terminal_is_one_line_rewritten_in_place(self):
        main, terminal = pty.openpty()
        process = subprocess.Popen([MRDFS, "verify", "trees:e=1..9", "--robots", "1..3", "--claims", "lemma1",
                                    "--jobs", "1"], stdout=subprocess.PIPE, stderr=terminal)
        os.close(terminal)
        seen = b""
        while True:
            try:
                chunk = os.read(main, 4096)
            except OSError:  # the other end closed
                break
            if not chunk:
                break
            seen += chunk
        stdout, _ = process.communicate(timeout=120)
        os.close(main)
        self.assertEqual(process.returncode, 0)
        self.assertRegex(seen, rb"\rverify: \d+:\d\d \d+/1204 instances \([\d.]+%\), [^\n]*RSS \d+ MiB[^\n]*\x1b\[K")
        self.assertNotIn(b"\n", seen.replace(b"\r\n", b""))  # no line of its own
        self.assertTrue(seen.endswith(b"\r\x1b[K"), seen[-80:])  # erased at the end
        self.assertNotIn(b"states/s", stdout)

    def test_write_baseline_is_a_baseline(self):
        with tempfile.TemporaryDirectory() as d:
            baseline = os.path.join(d, "baseline.json")
            r = run("verify", "trees:e=1..6", "graphs:n=2..4", "--write-baseline", baseline)
            self.assertEqual(r.returncode, 1, r.stdout + r.stderr)  # the known findings
            with open(baseline) as f:
                written = json.load(f)
            for key in ("seconds", "jobs", "ranks"):
                self.assertNotIn(key, written)
            self.assertTrue(written["complete"])
            again = run("verify", "trees:e=1..6", "graphs:n=2..4", "--jobs", "1", "--baseline", baseline)
            self.assertEqual(again.returncode, 0, again.stdout + again.stderr)
            self.assertIn("every row agrees", again.stdout)
            # The same sweep with one more robot count differs from it.
            more = run("verify", "trees:e=1..6", "graphs:n=2..4", "--robots", "1..4", "--baseline", baseline)
            self.assertEqual(more.returncode, 1)
            self.assertIn("not in the baseline", more.stdout)
            # An incomplete run writes no baseline.
            partial = os.path.join(d, "partial.json")
            r = run("verify", "trees:e=1..6", "--max-states", "5", "--write-baseline", partial)
            self.assertFalse(os.path.exists(partial))
            self.assertIn("not written, the run is incomplete", r.stderr)


# One instance whose last search (k = 3, async, no reduction: about 880,000
# states in some 50 layers) takes about a second: a run stopped in it leaves
# the window of layers of that search (issue 21, item 1).
ONE_INSTANCE = ["verify", "star:n=5", "--robots", "2..3", "--variant", "async", "--reductions", "none", "--jobs", "1"]
SNAPSHOT = "instance-0-k3-async.zst"


class LayerSnapshots(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir, cls.reference, cls.reference_text = reference_run(ONE_INSTANCE, 1)  # lemma3-statement fails

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def start_and_kill(self, d, sig):
        """Starts the run with a snapshot at every layer boundary; kills it once the k = 3 search has one."""
        checkpoint = os.path.join(d, "checkpoint.json")
        snapshot = os.path.join(checkpoint + ".layers", SNAPSHOT)
        process = subprocess.Popen([MRDFS, *ONE_INSTANCE, "--json", os.path.join(d, "partial.json"),
                                    "--checkpoint", checkpoint, "--checkpoint-interval", "0"],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.monotonic() + 120
        while not os.path.exists(snapshot) and process.poll() is None and time.monotonic() < deadline:
            time.sleep(0.002)
        self.assertIsNone(process.poll(), "the run ended before its k = 3 search could be stopped")
        process.send_signal(sig)
        stdout, stderr = process.communicate(timeout=120)
        self.assertTrue(os.path.exists(snapshot), stderr)
        self.assertEqual(instances_done(checkpoint), 0)  # the instance is not finished
        return process.returncode, stdout, stderr, checkpoint

    def resume_and_compare(self, d, checkpoint):
        final = os.path.join(d, "final.json")
        r = run(*ONE_INSTANCE, "--json", final, "--resume", checkpoint)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("verify: 1 search cut short continues from " + checkpoint + ".layers", r.stderr)
        self.assertEqual(report_text(final), self.reference_text)
        # A run that ended complete leaves no snapshot.
        self.assertFalse(os.path.exists(checkpoint + ".layers"))

    def test_sigint_in_a_search_resumes_from_its_layer(self):
        with tempfile.TemporaryDirectory() as d:
            code, stdout, stderr, checkpoint = self.start_and_kill(d, signal.SIGINT)
            self.assertIn(code, (1, 3), stdout + stderr)
            self.assertIn("INCOMPLETE (stopped by interrupted)", stdout)
            with open(os.path.join(d, "partial.json")) as f:
                self.assertEqual(json.load(f)["stopped_by"], "interrupted")
            self.resume_and_compare(d, checkpoint)

    def test_sigkill_in_a_search_resumes_from_its_last_snapshot(self):
        with tempfile.TemporaryDirectory() as d:
            code, _, _, checkpoint = self.start_and_kill(d, signal.SIGKILL)
            self.assertEqual(code, -signal.SIGKILL)
            self.assertFalse(os.path.exists(os.path.join(d, "partial.json")))
            self.resume_and_compare(d, checkpoint)

    def test_a_damaged_snapshot_or_one_of_another_search_is_refused(self):
        with tempfile.TemporaryDirectory() as d:
            _, _, _, checkpoint = self.start_and_kill(d, signal.SIGKILL)
            layers = checkpoint + ".layers"
            snapshot = os.path.join(layers, SNAPSHOT)
            final = os.path.join(d, "final.json")
            # The snapshot of k = 3 where the k = 2 search looks for its own.
            other = os.path.join(layers, "instance-0-k2-async.zst")
            os.rename(snapshot, other)
            r = run(*ONE_INSTANCE, "--json", final, "--resume", checkpoint)
            self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
            self.assertIn("layer checkpoint " + other + ": the snapshot is of another search ('robots 3' in the "
                          "snapshot, 'robots 2' in this run", r.stderr)
            self.assertFalse(os.path.exists(final))  # nothing half-written
            with open(other, "rb") as f:
                data = f.read()
            with open(snapshot, "wb") as f:
                f.write(data[:len(data) // 2])
            os.remove(other)
            r = run(*ONE_INSTANCE, "--json", final, "--resume", checkpoint)
            self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
            self.assertIn("layer checkpoint " + snapshot + ": cut short", r.stderr)
            self.assertFalse(os.path.exists(final))


class StoppedVerdicts(unittest.TestCase):
    """Issue 20, defect 5: a sweep stopped before its end never says "holds" for a claim
    on instances it did not reach: not in the table, the JSON or the JUnit file."""

    # Theorem 3 is checked on trees with k = 2: those up to 5 edges are searched
    # at once, the graphs (none a tree) take minutes, and the trees after them
    # are never reached when the sweep stops after a second.
    ARGS = ["verify", "trees:e=1..5", "graphs:n=7,nontree", "trees:e=6..8", "--robots", "2", "--claims",
            "theorem3", "--jobs", "1"]

    def check_stopped(self, d, stdout, reason):
        report_path, junit_path = os.path.join(d, "r.json"), os.path.join(d, "t.xml")
        line = [l for l in stdout.splitlines() if l.startswith("theorem3 ")][0]
        self.assertRegex(line, r"\| unknown \(holds on \d+ of 4743 instances\) \|")  # 36 + 4258 + 449
        self.assertIn(f"INCOMPLETE (stopped by {reason})", stdout)
        with open(report_path) as f:
            report = json.load(f)
        self.assertFalse(report["all_instances_reached"])
        self.assertEqual(report["sweep_instances"], 4743)
        claim = report["claims"][0]
        self.assertEqual((claim["verdict"], claim["verdict_on_reached"]), ("unknown", "holds"))
        self.assertEqual(claim["unknown"], 0)  # every search of theorem3 made held
        with open(junit_path) as f:
            junit = f.read()
        self.assertIn('name="theorem3"><skipped message="incomplete (stopped by ' + reason, junit)
        self.assertIn('skipped="1"', junit)

    def test_a_time_limit(self):
        with tempfile.TemporaryDirectory() as d:
            r = run(*self.ARGS, "--time-limit", "1", "--json", os.path.join(d, "r.json"), "--junit",
                    os.path.join(d, "t.xml"))
            self.assertEqual(r.returncode, 3, r.stdout + r.stderr)
            self.check_stopped(d, r.stdout, "time-limit")

    def test_a_signal(self):
        with tempfile.TemporaryDirectory() as d:
            checkpoint = os.path.join(d, "c.json")
            process = subprocess.Popen([MRDFS, *self.ARGS, "--json", os.path.join(d, "r.json"), "--junit",
                                        os.path.join(d, "t.xml"), "--checkpoint", checkpoint,
                                        "--checkpoint-interval", "0"],
                                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            self.assertTrue(wait_for_instances(process, checkpoint, 50), "the sweep ended early")  # in the graphs
            process.send_signal(signal.SIGINT)
            stdout, stderr = process.communicate(timeout=120)
            self.assertEqual(process.returncode, 3, stdout + stderr)
            self.assertIn("SIGINT: stopping the searches", stderr)
            self.check_stopped(d, stdout, "interrupted")
            # The checkpoint is a part of the sweep, and says so too.
            with open(checkpoint) as f:
                part = json.load(f)
            self.assertFalse(part["all_instances_reached"])
            self.assertEqual(part["claims"][0]["verdict"], "unknown")

    def test_a_state_limit_reaches_every_instance_and_its_cut_searches_are_unknown(self):
        with tempfile.TemporaryDirectory() as d:
            junit = os.path.join(d, "t.xml")
            r = run("verify", "trees:e=1..6", "--robots", "2", "--claims", "theorem3", "--max-states", "3",
                    "--junit", junit, "--json", os.path.join(d, "r.json"))
            self.assertEqual(r.returncode, 3, r.stdout + r.stderr)
            self.assertRegex(r.stdout, r"theorem3 +\| trees +\| +\d+ \| +\d+ \| unknown +\|")
            with open(os.path.join(d, "r.json")) as f:
                report = json.load(f)
            self.assertNotIn("all_instances_reached", report)
            self.assertEqual(report["claims"][0]["verdict"], "unknown")
            self.assertGreater(report["claims"][0]["unknown"], 0)
            with open(junit) as f:
                self.assertIn('<skipped message="incomplete (stopped by max-states): undecided on', f.read())

    def test_a_counterexample_outranks_incomplete(self):
        # README, "Exit codes": a counterexample found stands however the run ended: exit 1, and
        # the table still says the run is incomplete.
        r = run("verify", "trees:e=1..6", "--robots", "1..2", "--claims", "lemma3-statement,theorem1",
                "--max-states", "30")
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertIn("INCOMPLETE (stopped by max-states)", r.stdout)
        self.assertIn("incomplete: stopped by max-states", r.stdout)


class Merge(unittest.TestCase):
    ARGS = ["trees:e=1..7", "graphs:n=2..4", "--robots", "1..3", "--tightness"]

    def test_shards_merge_into_the_whole_sweep(self):
        with tempfile.TemporaryDirectory() as d:
            whole = os.path.join(d, "whole.json")
            self.assertEqual(run("verify", *self.ARGS, "--json", whole).returncode, 1)
            shards = []
            for i in range(3):
                shards.append(os.path.join(d, f"shard{i}.json"))
                r = run("verify", *self.ARGS, "--shard", f"{i}/3", "--json", shards[-1])
                self.assertIn(r.returncode, (0, 1), r.stdout + r.stderr)
            merged = os.path.join(d, "merged.json")
            r = run("merge", shards[2], shards[0], shards[1], "--json", merged)
            self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
            self.assertIn("lemma3-statement", r.stdout)
            self.assertEqual(report_text(merged), report_text(whole))

            r = run("merge", shards[0], shards[1])
            self.assertEqual(r.returncode, 2)
            self.assertIn("shard 2/3 missing", r.stderr)
            r = run("merge", shards[0], shards[1], shards[1], shards[2])
            self.assertEqual(r.returncode, 2)
            self.assertIn("shard 1/3 again", r.stderr)
            other = os.path.join(d, "other.json")
            run("verify", "trees:e=1..7", "--robots", "1..2", "--shard", "1/3", "--json", other)
            r = run("merge", shards[0], other, shards[2])
            self.assertEqual(r.returncode, 2)
            self.assertIn("not a shard of the sweep of", r.stderr)
            self.assertIn("--robots: 1,2,3 in", r.stderr)


class SampleSignals(unittest.TestCase):
    def test_sigint_stops_sampling_with_a_partial_report(self):
        with tempfile.TemporaryDirectory() as d:
            report = os.path.join(d, "sample.json")
            process = subprocess.Popen([MRDFS, "sample", "random-tree:e=200,seed=1..100000", "--robots", "1..8",
                                        "--runs", "5", "--seed", "1", "--claims", "lemma1,theorem1", "--jobs", "1",
                                        "--json", report],
                                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            # The seed line comes once the handlers are in place, just before the first run.
            self.assertIn("sample: seed 1", process.stdout.readline())
            time.sleep(0.2)
            self.assertIsNone(process.poll())
            process.send_signal(signal.SIGINT)
            stdout, stderr = process.communicate(timeout=120)
            self.assertEqual(process.returncode, 3, stdout + stderr)
            with open(report) as f:
                partial = json.load(f)
            self.assertEqual(partial["stopped_by"], "interrupted")
            self.assertGreater(partial["searches"], 0)


if __name__ == "__main__":
    unittest.main()
