"""Out of memory is a limit like any other (issue 20, defect 7).

Under an address-space limit (`ulimit -v`), a search whose layers outgrow the
memory stops cleanly: `mrdfs verify` exits with 3, prints and writes its
partial report with `stopped_by: "memory"`, and never crashes, with one
thread or two (before, two threads corrupted the heap: SIGSEGV or "double free
or corruption", because a helper thread still copied into a layer the main
thread had freed, and an exception in a helper called std::terminate).
`--max-memory` stops a search once the process's resident memory passes it
("max-memory"), and its bad values are bad usage.
"""
import json
import os
import resource
import subprocess
import tempfile
import unittest

MRDFS = os.environ.get("MRDFS", "mrdfs")

# One instance whose layers need far more than the limit below (about 0.6 GB
# with two threads), reached within a few seconds; the small trees before it
# finish, so the partial report holds searches that completed.
BIG = ["star:n=12", "--robots", "4", "--reductions", "robot-symmetry", "--claims", "theorem1"]
LIMIT_BYTES = 400 * 1024 * 1024


def limited(limit):
    def set_limit():
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    return set_limit


def run(args, limit=None):
    return subprocess.run([MRDFS, *args], capture_output=True, text=True, timeout=300,
                          preexec_fn=limited(limit) if limit else None)


@unittest.skipIf(os.environ.get("MRDFS_SANITIZED"), "AddressSanitizer reserves more address space than the limit")
class OutOfMemory(unittest.TestCase):
    def check_stopped_by_memory(self, jobs):
        with tempfile.TemporaryDirectory() as d:
            report = os.path.join(d, "report.json")
            r = run(["verify", "trees:e=1..3", *BIG, "--jobs", str(jobs), "--json", report], LIMIT_BYTES)
            where = f"--jobs {jobs}: exit {r.returncode}\n{r.stdout}\n{r.stderr}"
            self.assertEqual(r.returncode, 3, where)
            self.assertIn("INCOMPLETE (stopped by memory)", r.stdout, where)
            self.assertIn("incomplete: stopped by memory", r.stdout, where)
            self.assertNotIn("internal error", r.stderr, where)
            with open(report) as f:
                partial = json.load(f)
            self.assertFalse(partial["complete"])
            self.assertEqual(partial["stopped_by"], "memory")
            # The trees were searched to the end, the star was not.
            rows = {(row["family"], row["size"]): row for row in partial["rows"]}
            self.assertEqual(rows[("trees", 3)]["incomplete"], 0)
            self.assertEqual(sum(row["incomplete"] for row in partial["rows"]), 1)
            theorem1 = next(c for c in partial["claims"] if c["id"] == "theorem1")
            self.assertEqual(theorem1["verdict"], "unknown")

    def test_one_thread(self):
        for _ in range(2):
            self.check_stopped_by_memory(1)

    def test_two_threads(self):
        # The heap corruption showed in 20 of 29 runs: a few runs catch it.
        for _ in range(4):
            self.check_stopped_by_memory(2)


class MaxMemory(unittest.TestCase):
    def test_a_search_past_the_limit_stops_with_max_memory(self):
        for jobs in ("1", "2"):
            with tempfile.TemporaryDirectory() as d:
                report = os.path.join(d, "report.json")
                r = run(["verify", "trees:e=1..3", *BIG, "--jobs", jobs, "--max-memory", "150M", "--json", report])
                where = f"--jobs {jobs}: exit {r.returncode}\n{r.stdout}\n{r.stderr}"
                self.assertEqual(r.returncode, 3, where)
                self.assertIn("INCOMPLETE (stopped by max-memory)", r.stdout, where)
                with open(report) as f:
                    partial = json.load(f)
                self.assertEqual(partial["stopped_by"], "max-memory")
                self.assertEqual(sum(row["incomplete"] for row in partial["rows"]), 1)

    def test_a_limit_that_is_not_reached_changes_nothing(self):
        r = run(["verify", "trees:e=1..4", "--max-memory", "2G"])
        self.assertEqual(r.returncode, 1, r.stdout + r.stderr)  # lemma3-statement fails, as without the limit
        self.assertNotIn("INCOMPLETE", r.stdout)

    def test_bad_values_are_bad_usage(self):
        for value in ("abc", "-1", "0", "12X", "1.5.2G", ""):
            r = run(["verify", "trees:e=1", "--max-memory", value])
            self.assertEqual(r.returncode, 2, f"--max-memory {value!r}: {r.stdout}{r.stderr}")
            self.assertIn("--max-memory", r.stderr)


if __name__ == "__main__":
    unittest.main()
