"""End-to-end tests of `mpirun -np N mrdfs verify` (issue 13, item 4; docs/distributed.md).

Rank 0 hands the sweep's instances to the other ranks and merges their
reports; its JSON report must equal a single process's byte for byte, apart
from "seconds", "jobs" and "ranks", and its claims table line for line, apart
from the summary line. The ranks run with --oversubscribe (this machine may
have fewer cores than ranks) and, as root, with OpenMPI's permission to.
"""
import json
import os
import signal
import subprocess
import tempfile
import time
import unittest

from long_runs import MRDFS, report_text, run, wait_for_instances

MPIEXEC = os.environ.get("MPIEXEC", "mpirun")
# Under the asan preset: OpenMPI leaks in MPI_Init and MPI_Finalize, from
# plug-ins it has unloaded before LeakSanitizer runs, so no suppression can
# name them; the other checks of AddressSanitizer stay on.
ENV = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
           ASAN_OPTIONS=":".join(filter(None, [os.environ.get("ASAN_OPTIONS"), "detect_leaks=0"])))

# Every rooted tree up to 8 edges and graph up to 5 vertices, k = 1..3, every
# claim (two fail, so smallest counterexamples are merged), the tightness table.
SWEEP = ["verify", "--jobs", "1", "--tightness"]


def mpirun(ranks, *args):
    return subprocess.run([MPIEXEC, "--oversubscribe", "--bind-to", "none", "-np", str(ranks), MRDFS, *args],
                          capture_output=True, text=True, timeout=300, env=ENV)


def rank_0(mpirun_pid, rank=0):
    """The pid of rank 0 (or another rank) among mpirun's children (OpenMPI starts local ranks itself)."""
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/stat") as f:
                parent = int(f.read().rsplit(")", 1)[1].split()[1])
            with open(f"/proc/{pid}/environ", "rb") as f:
                environ = f.read().split(b"\0")
        except OSError:
            continue
        if parent == mpirun_pid and f"OMPI_COMM_WORLD_RANK={rank}".encode() in environ:
            return int(pid)
    raise AssertionError(f"rank {rank} not found")


def table(stdout):
    """The claims table and what follows, without the summary line (it names times and ranks)."""
    return [line for line in stdout.splitlines() if " instances, " not in line]


class Mpi(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory()
        cls.single = os.path.join(cls.dir.name, "single.json")
        r = run(*SWEEP, "--json", cls.single)
        assert r.returncode == 1, r.stdout + r.stderr
        cls.single_stdout = r.stdout

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_two_and_three_ranks_write_the_single_process_report(self):
        for ranks in (2, 3):
            with self.subTest(ranks=ranks):
                out = os.path.join(self.dir.name, f"ranks{ranks}.json")
                r = mpirun(ranks, *SWEEP, "--json", out)
                self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
                self.assertEqual(report_text(out), report_text(self.single))
                with open(out) as f:
                    self.assertEqual(json.load(f)["ranks"], ranks)
                self.assertEqual(table(r.stdout), table(self.single_stdout))
                self.assertIn(f"ranks: {ranks}", r.stdout)

    def test_more_threads_per_rank_change_nothing(self):
        out = os.path.join(self.dir.name, "threads.json")
        r = mpirun(2, "verify", "--jobs", "2", "--tightness", "--json", out)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertEqual(report_text(out), report_text(self.single))

    def test_a_checkpoint_killed_in_one_process_resumes_on_three_ranks(self):
        args = ["verify", "trees:e=1..9", "--robots", "1..3", "--claims", "lemma1,theorem1,lemma4"]
        with tempfile.TemporaryDirectory() as d:
            reference = os.path.join(d, "reference.json")
            self.assertEqual(run(*args, "--json", reference).returncode, 0)
            checkpoint = os.path.join(d, "checkpoint.json")
            process = subprocess.Popen([MRDFS, *args, "--jobs", "1", "--checkpoint", checkpoint,
                                        "--checkpoint-interval", "0"],
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
            self.assertTrue(wait_for_instances(process, checkpoint, 300),
                            "the sweep ended before it could be killed")
            process.send_signal(signal.SIGKILL)
            process.wait()
            final = os.path.join(d, "final.json")
            r = mpirun(3, *args, "--jobs", "1", "--resume", checkpoint, "--json", final)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertEqual(report_text(final), report_text(reference))

    def test_a_signal_to_rank_0_stops_every_rank_and_the_partial_report_resumes(self):
        # As SLURM's scancel --signal would, the signal goes to the rank itself;
        # mpirun would pass it on only after odls_base_sigkill_timeout (docs/distributed.md).
        args = ["verify", "trees:e=1..10", "--robots", "1..3", "--claims", "lemma1,theorem1,lemma4", "--jobs", "1"]
        with tempfile.TemporaryDirectory() as d:
            reference = os.path.join(d, "reference.json")
            self.assertEqual(run(*args, "--json", reference).returncode, 0)
            checkpoint = os.path.join(d, "checkpoint.json")
            partial = os.path.join(d, "partial.json")
            process = subprocess.Popen([MPIEXEC, "--oversubscribe", "--bind-to", "none", "-np", "3", MRDFS, *args,
                                        "--json", partial, "--checkpoint", checkpoint, "--checkpoint-interval", "0"],
                                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)
            self.assertTrue(wait_for_instances(process, checkpoint, 300),
                            "the sweep ended before it could be interrupted")
            os.kill(rank_0(process.pid), signal.SIGTERM)
            stdout, stderr = process.communicate(timeout=120)
            self.assertEqual(process.returncode, 3, stdout + stderr)
            self.assertIn("INCOMPLETE (stopped by interrupted)", stdout)
            self.assertEqual(stderr.count("SIGTERM: stopping"), 1, stderr)  # the others were told by rank 0
            with open(partial) as f:
                report = json.load(f)
            self.assertEqual(report["stopped_by"], "interrupted")
            self.assertLess(report["instances"], 3046)
            final = os.path.join(d, "final.json")
            r = run(*args, "--resume", checkpoint, "--json", final)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertEqual(report_text(final), report_text(reference))

    def stop_a_rank(self, d, sig, *extra):
        """Starts three ranks on a sweep, sends `sig` to rank 1 mid-way, and returns mpirun's
        exit code, stdout and stderr, the checkpoint and the report's path."""
        checkpoint, partial = os.path.join(d, "checkpoint.json"), os.path.join(d, "partial.json")
        process = subprocess.Popen([MPIEXEC, "--oversubscribe", "--bind-to", "none", "-np", "3", MRDFS, *self.LONG,
                                    "--json", partial, "--checkpoint", checkpoint, "--checkpoint-interval", "0",
                                    *extra],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)
        self.assertTrue(wait_for_instances(process, checkpoint, 300), "the sweep ended before a rank was stopped")
        rank_1 = rank_0(process.pid, 1)
        os.kill(rank_1, sig)
        try:
            stdout, stderr = process.communicate(timeout=120)
        finally:
            try:
                os.kill(rank_1, signal.SIGKILL)  # if it outlived mpirun, stopped
            except OSError:
                pass
        return process.returncode, stdout, stderr, checkpoint, partial

    LONG = ["verify", "trees:e=1..10", "--robots", "1..3", "--claims", "lemma1,theorem1,lemma4", "--jobs", "1"]

    def test_a_rank_that_stops_answering_is_given_up_with_a_partial_report(self):
        # Issue 20, defect 12: kill -STOP on a rank hung the job for ever.
        with tempfile.TemporaryDirectory() as d:
            code, stdout, stderr, checkpoint, partial = self.stop_a_rank(d, signal.SIGSTOP, "--rank-timeout", "2")
            self.assertEqual(code, 3, stdout + stderr)
            self.assertRegex(stderr, r"mrdfs: rank 1 has not answered for \d+ s \(stopped, hung, or its node was "
                                     r"lost\): the \d+ instances? it holds (is|are) left out of the report")
            # The other ranks' searches in progress were stopped too ("interrupted").
            self.assertRegex(stdout, r"INCOMPLETE \(stopped by (interrupted,)?rank-lost\)")
            with open(partial) as f:
                report = json.load(f)
            self.assertIn(report["stopped_by"], ("rank-lost", "interrupted,rank-lost"))
            self.assertFalse(report["all_instances_reached"])
            self.assertEqual({c["verdict"] for c in report["claims"]}, {"unknown"})
            # The checkpoint holds what came back; the rest is searched on resume.
            reference = os.path.join(d, "reference.json")
            self.assertEqual(run(*self.LONG, "--json", reference).returncode, 0)
            final = os.path.join(d, "final.json")
            r = run(*self.LONG, "--resume", checkpoint, "--json", final)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertEqual(report_text(final), report_text(reference))

    def test_a_killed_rank_promises_no_report_it_cannot_write(self):
        # Issue 20, defect 12: rank 0 said "the partial report follows" and was killed before it wrote one.
        with tempfile.TemporaryDirectory() as d:
            code, stdout, stderr, _, partial = self.stop_a_rank(d, signal.SIGKILL)
            self.assertNotEqual(code, 0, stdout + stderr)
            self.assertNotIn("report follows", stderr)
            if os.path.exists(partial):  # written before mpirun's SIGKILL came, if it came
                with open(partial) as f:
                    report = json.load(f)
                self.assertFalse(report["complete"])
                self.assertNotIn("holds", {c["verdict"] for c in report["claims"]})

    def test_states_split_between_ranks_give_the_single_process_report(self):
        # --distribute states: every instance searched by all ranks together,
        # each layer split between them; large layers (the spider and the star)
        # and counterexamples read back across ranks (Lemma 2 on graphs:n=5).
        args = ["verify", "graphs:n=2..5", "star:n=10", "--robots", "1..3", "--tightness", "--jobs", "1"]
        reference = os.path.join(self.dir.name, "states-single.json")
        single = run(*args, "--json", reference)
        self.assertEqual(single.returncode, 1, single.stdout + single.stderr)
        for ranks in (2, 3):
            with self.subTest(ranks=ranks):
                out = os.path.join(self.dir.name, f"states{ranks}.json")
                r = mpirun(ranks, *args, "--distribute", "states", "--json", out)
                self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
                self.assertEqual(report_text(out), report_text(reference))
                self.assertEqual(table(r.stdout), table(single.stdout))
        out = os.path.join(self.dir.name, "states-threads.json")
        r = mpirun(2, *args[:-1], "2", "--distribute", "states", "--json", out)
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
        self.assertEqual(report_text(out), report_text(reference))

    def test_async_layers_split_between_ranks_give_the_single_process_report(self):
        # Issue 21: the layered search keyed by the progress measure splits
        # async and async+crash:1 between ranks as the timed readings are split.
        args = ["verify", "star:n=6", "cycle:n=4", "--robots", "3", "--variant", "async,async+crash:1", "--jobs", "1"]
        reference = os.path.join(self.dir.name, "async-single.json")
        single = run(*args, "--json", reference)
        self.assertIn(single.returncode, (0, 1), single.stdout + single.stderr)
        for ranks in (2, 3):
            with self.subTest(ranks=ranks):
                out = os.path.join(self.dir.name, f"async{ranks}.json")
                r = mpirun(ranks, *args, "--distribute", "states", "--json", out)
                self.assertEqual(r.returncode, single.returncode, r.stdout + r.stderr)
                self.assertEqual(report_text(out), report_text(reference))
                self.assertEqual(table(r.stdout), table(single.stdout))

    def test_states_cannot_be_split_without_layers(self):
        r = mpirun(2, "verify", "trees:e=1..3", "--variant", "async+erase-finished:inf", "--distribute", "states")
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertIn("--distribute states: the reading 'async+erase-finished:inf' has no layers", r.stderr)
        r = run("verify", "trees:e=1..3", "--distribute", "lines")
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        self.assertIn("--distribute lines: expected 'instances' or 'states'", r.stderr)

    def test_a_signal_to_rank_0_stops_the_ranks_splitting_an_instance(self):
        # 5.4 M states (about 40 s here): still searching when the signal comes.
        args = ["verify", "star:n=12", "--robots", "4", "--reductions", "robot-symmetry", "--claims", "theorem1",
                "--jobs", "1", "--distribute", "states"]
        with tempfile.TemporaryDirectory() as d:
            partial = os.path.join(d, "partial.json")
            process = subprocess.Popen([MPIEXEC, "--oversubscribe", "--bind-to", "none", "-np", "2", MRDFS, *args,
                                        "--json", partial, "--progress"],
                                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)
            pid = None
            for _ in range(200):
                time.sleep(0.1)
                try:
                    pid = rank_0(process.pid)
                    break
                except AssertionError:
                    pass
            self.assertIsNotNone(pid, "rank 0 did not start")
            time.sleep(2)
            os.kill(pid, signal.SIGTERM)
            stdout, stderr = process.communicate(timeout=120)
            self.assertEqual(process.returncode, 3, stdout + stderr)
            self.assertIn("INCOMPLETE (stopped by interrupted)", stdout)
            with open(partial) as f:
                report = json.load(f)
            self.assertEqual(report["stopped_by"], "interrupted")
            self.assertEqual(report["ranks"], 2)

    def test_a_rank_that_stops_answering_ends_the_ranks_splitting_an_instance(self):
        # --distribute states: the layer exchange waits at most --rank-timeout for every rank.
        args = ["verify", "star:n=12", "--robots", "4", "--reductions", "robot-symmetry", "--claims", "theorem1",
                "--jobs", "1", "--distribute", "states", "--rank-timeout", "2"]
        process = subprocess.Popen([MPIEXEC, "--oversubscribe", "--bind-to", "none", "-np", "2", MRDFS, *args],
                                   stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV)
        rank_1 = None
        for _ in range(200):
            time.sleep(0.1)
            try:
                rank_1 = rank_0(process.pid, 1)
                break
            except AssertionError:
                pass
        self.assertIsNotNone(rank_1, "rank 1 did not start")
        time.sleep(2)  # searching
        os.kill(rank_1, signal.SIGSTOP)
        try:
            stdout, stderr = process.communicate(timeout=120)
        finally:
            try:
                os.kill(rank_1, signal.SIGKILL)
            except OSError:
                pass
        self.assertEqual(process.returncode, 3, stdout + stderr)
        # The rank is named where the wait is for its messages (not in a collective, which names none).
        self.assertRegex(stderr, r"no answer from the other ranks in a layer exchange for 2 s( \(still to answer: "
                                 r"rank 1\))?: a rank stopped, hung, or its node was lost")

    def test_an_error_on_rank_0_ends_every_rank(self):
        with tempfile.TemporaryDirectory() as d:
            missing = os.path.join(d, "missing.json")
            r = mpirun(3, "verify", "trees:e=1..5", "--resume", missing)
            self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
            self.assertIn("missing.json: cannot read the file", r.stderr)
            # Bad input that every rank sees is refused by all before MPI starts.
            r = mpirun(2, "verify", "trees:e=x")
            self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
            self.assertIn("trees:e=x", r.stderr)


if __name__ == "__main__":
    unittest.main()
