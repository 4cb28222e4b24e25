"""One command line (issue 23, item 6): an option means the same in every subcommand
(-k/--robots the robots, --json FILE the command's JSON report, '-' for stdout); each
subcommand's --help ends with its own exit codes and no generic list contradicts them; the
long commands mutants and prove show progress and, stopped by SIGINT or SIGTERM, leave their
partial result marked incomplete (exit 3). Run by ctest (cli.command_line)."""
import json
import os
import re
import signal
import subprocess
import tempfile
import time
import unittest

MRDFS = os.environ["MRDFS"]
GENERIC = "every checked claim holds, or the requested run finished"
SUBCOMMANDS = ["verify", "sample", "claims", "findings", "simulate", "replay", "generate", "certify", "prove",
               "mutants", "reproduce", "report", "merge", "help"]


def run(*args, timeout=300):
    return subprocess.run([MRDFS, *args], capture_output=True, text=True, timeout=timeout)


def load(path):
    with open(path) as f:
        return json.load(f)


def exit_codes(help_text):
    """The codes of the 'Exit status:' section written by commands.hpp's exit_status()."""
    section = help_text[help_text.index("Exit status:\n"):]
    return [int(m) for m in re.findall(r"^  ([0-3])  ", section, re.M)]


class Help(unittest.TestCase):
    def test_the_top_level_help_lists_every_exit_code(self):
        r = run("--help")
        self.assertEqual(r.returncode, 0)
        self.assertIn(GENERIC, r.stdout)

    def test_each_subcommand_gives_its_own_exit_codes_and_no_generic_list(self):
        for command in SUBCOMMANDS:
            r = run(command, "--help")
            self.assertEqual(r.returncode, 0, command)
            self.assertNotIn(GENERIC, r.stdout, f"{command} --help repeats the generic list")
            self.assertRegex(r.stdout.lower(), r"exit status", f"{command} --help names no exit status")

    def test_the_exit_codes_are_the_command_s_own(self):
        expected = {"verify": [0, 1, 2, 3], "simulate": [0, 2, 3], "replay": [0, 2, 3], "claims": [0, 2],
                    "prove": [0, 1, 2, 3], "mutants": [0, 1, 2, 3]}
        for command, codes in expected.items():
            self.assertEqual(exit_codes(run(command, "--help").stdout), codes, command)


class SameOptions(unittest.TestCase):
    def test_k_is_the_robots_everywhere(self):
        self.assertEqual(run("verify", "trees:e=1..2", "-k", "1..2", "--claims", "lemma1").returncode, 0)
        self.assertEqual(run("sample", "trees:e=3", "-k", "2", "--runs", "2", "--seed", "1",
                             "--claims", "lemma1").returncode, 0)
        self.assertEqual(run("simulate", "--family", "path:n=2", "-k", "2").returncode, 0)
        self.assertIn(run("mutants", "trees:e=1", "-k", "1", "--variants", "canonical").returncode, (0, 1))
        for command in ("verify", "sample", "simulate", "mutants", "certify"):
            self.assertIn("-k,--robots", run(command, "--help").stdout, command)

    def test_json_file_writes_the_report_and_dash_prints_it(self):
        with tempfile.TemporaryDirectory() as d:
            trace, summary = os.path.join(d, "run.jsonl"), os.path.join(d, "summary.json")
            r = run("simulate", "--family", "star:n=2", "-k", "2", "--trace", trace, "--json", summary)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("exploration time t_c = 2", r.stdout, "the table and summary still print")
            self.assertEqual(load(summary)["exploration_time"], 2)
            only = run("simulate", "--family", "star:n=2", "-k", "2", "--json", "-")
            self.assertEqual(json.loads(only.stdout)["exploration_time"], 2, "with '-' the JSON is all there is")
            r = run("replay", trace, "--json", summary)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("replay: every step conforms to the model", r.stdout)
            self.assertEqual(load(summary)["finish_times"], [2, 2])
            self.assertEqual(json.loads(run("replay", trace, "--json", "-").stdout)["finish_times"], [2, 2])
            catalogue = os.path.join(d, "claims.json")
            self.assertEqual(run("claims", "--json", catalogue).returncode, 0)
            self.assertIn("lemma2", [c["id"] for c in load(catalogue)])
            self.assertIn("lemma2", [c["id"] for c in json.loads(run("claims", "--json", "-").stdout)])
            report = os.path.join(d, "report.json")
            self.assertEqual(run("verify", "trees:e=1", "-k", "1", "--json", report).returncode, 0)
            self.assertEqual(load(report)["instances"], 1)


class LongCommands(unittest.TestCase):
    def interrupt(self, args, after, sig=signal.SIGINT):
        process = subprocess.Popen([MRDFS, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        time.sleep(after)
        process.send_signal(sig)
        out, err = process.communicate(timeout=300)
        return process.returncode, out, err

    def test_mutants_stopped_leaves_the_matrix_so_far_marked_incomplete(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "kills.json")
            code, out, err = self.interrupt(["mutants", "--json", path, "--progress"], after=3)
            self.assertEqual(code, 3, out + err)
            self.assertIn("mrdfs: SIGINT: stopping", err)
            self.assertRegex(out, r"incomplete: interrupted after \d+ instances")
            matrix = load(path)
            self.assertEqual((matrix["complete"], matrix["stopped_by"]), (False, "interrupted"))
            self.assertEqual(len(matrix["mutants"]), 13)  # every seeded fault, durations-overrun (issue 25) the 13th

    def test_prove_stopped_leaves_its_rows_and_report_marked_incomplete(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "prove.json")
            # lemma3-proof: every attempt is proved, and the larger ones take seconds each.
            code, out, err = self.interrupt(["prove", "lemma3-proof", "--json", path], after=3, sig=signal.SIGTERM)
            self.assertEqual(code, 3, out + err)
            self.assertIn("mrdfs: SIGTERM: stopping after the proof attempt in progress", err)
            self.assertRegex(out, r"incomplete: interrupted after \d+ attempts, 0 of 1 claims finished")
            report = load(path)
            self.assertEqual((report["complete"], report["stopped_by"], report["exit_code"]), (False, "interrupted", 3))
            self.assertTrue(report["results"] and all(r["result"] == "proved" for r in report["results"]))
            # SIGINT too, which Z3 would otherwise take for itself.
            code, out, err = self.interrupt(["prove", "lemma3-proof"], after=3)
            self.assertEqual(code, 3, out + err)
            self.assertIn("mrdfs: SIGINT: stopping", err)

    def test_mutants_and_prove_show_progress(self):
        r = run("mutants", "trees:e=1..2", "-k", "1..2", "--variants", "canonical", "--progress")
        self.assertRegex(r.stderr, r"mutants: .* 3/3 instances")
        r = run("prove", "lemma5", "--max-k", "3", "--progress")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(r.stderr, r"prove: .* 1/1 claims")


if __name__ == "__main__":
    unittest.main()
