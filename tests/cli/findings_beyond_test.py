"""End-to-end tests of issue 25: durations:D, Remark 2 and Section V's linear bound.

What a user touches: `--variant durations:D` everywhere a variant is taken (bad
counts named, exit 2), `mrdfs simulate --variant durations:3 --policy random`
drawing durations from the seed, its trace (format v2 with each traversal's
duration) replayed and certified, counterexamples under durations:D written as
traces that replay, the JSON report's "travel" marks, durations:1 giving the
synchronous results on a whole sweep, and `mrdfs prove linear-bound`.
"""
import json
import os
import subprocess
import tempfile
import unittest

MRDFS = os.environ.get("MRDFS", "mrdfs")


def run(*args):
    return subprocess.run([MRDFS, *args], capture_output=True, text=True, timeout=300)


class BadDurations(unittest.TestCase):
    def test_bad_counts_and_clockless_readings_are_named(self):
        for variant, words in [("durations:0", "'durations:0': durations takes a count"),
                               ("durations:-1", "'durations:-1': durations takes a count"),
                               ("durations:x", "'durations:x': durations takes a count"),
                               ("async+durations:2", "'async+durations:2': durations times traversals with a clock, "
                                                     "and async has none"),
                               ("durations:2+erase-finished:1", "erase-finished has none")]:
            for command in (["verify", "trees:e=2", "--robots", "1"],
                            ["simulate", "--family", "path:n=3", "--robots", "1"],
                            ["sample", "trees:e=2", "--runs", "1", "--robots", "1"]):
                r = run(*command, "--variant", variant)
                self.assertEqual(r.returncode, 2, (command, variant, r.stdout, r.stderr))
                self.assertIn(words, r.stderr, (command, variant))


class SimulateDurations(unittest.TestCase):
    def test_random_durations_come_from_the_seed_and_the_trace_replays_and_certifies(self):
        base = ["simulate", "--family", "nary:N=2,r=2", "--robots", "3", "--variant", "durations:3",
                "--policy", "random"]
        a = json.loads(run(*base, "--seed", "4", "--json", "-").stdout)
        b = json.loads(run(*base, "--seed", "4", "--json", "-").stdout)
        self.assertEqual(a, b)
        times = {json.loads(run(*base, "--seed", str(s), "--json", "-").stdout)["exploration_time"] for s in range(1, 9)}
        self.assertGreater(len(times), 1, "the seed draws the durations")
        sync = json.loads(run("simulate", "--family", "nary:N=2,r=2", "--robots", "3", "--json", "-").stdout)
        first = json.loads(run("simulate", "--family", "nary:N=2,r=2", "--robots", "3", "--variant", "durations:3",
                               "--json", "-").stdout)
        self.assertEqual(first["exploration_time"], sync["exploration_time"], "first takes every traversal in 1")
        with tempfile.TemporaryDirectory() as d:
            trace = os.path.join(d, "run.jsonl")
            r = run(*base, "--seed", "4", "--trace", trace)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("~", r.stdout, "the step table shows robots on their way")
            with open(trace) as f:
                lines = [json.loads(line) for line in f]
            self.assertEqual(lines[0]["version"], 2)
            self.assertEqual(lines[0]["rules"]["variant"], "durations:3")
            steps = [line for line in lines if "t" in line]
            self.assertTrue(all("durations" in s for s in steps))
            self.assertTrue(any("travel" in s["moves"] for s in steps))
            self.assertTrue(all(d is None or 1 <= d <= 3 for s in steps for d in s["durations"]))
            rep = run("replay", trace, "--json", "-")
            self.assertEqual(rep.returncode, 0, rep.stderr)
            self.assertEqual(json.loads(rep.stdout)["exploration_time"], a["exploration_time"])
            cert = run("certify", trace)
            self.assertEqual(cert.returncode, 0, cert.stdout + cert.stderr)
            self.assertIn("conforms", cert.stdout)
            # A duration that does not match the travel marks is a read error naming the line.
            for s in steps:
                if "travel" in s["moves"]:
                    i = s["moves"].index("travel")
                    break
            broken = os.path.join(d, "broken.jsonl")
            with open(broken, "w") as f:
                for line in lines:
                    if "t" in line:
                        line = dict(line, durations=[1 if x is not None else None for x in line["durations"]])
                    f.write(json.dumps(line) + "\n")
            bad = run("replay", broken)
            self.assertEqual(bad.returncode, 2, bad.stdout)
            self.assertIn("broken.jsonl:", bad.stderr)
            self.assertIn("is still on its way", bad.stderr)


class DurationsSweeps(unittest.TestCase):
    def test_durations_one_gives_the_synchronous_results_on_a_whole_sweep(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "r.json")
            # The default sweep (every tree up to 8 edges, every graph up to 5 vertices, k = 1..3).
            r = run("verify", "trees:e=1..8", "graphs:n=2..5", "--robots", "1..3", "--variant",
                    "canonical,durations:1", "--json", out)
            self.assertIn(r.returncode, (0, 1), r.stderr)
            with open(out) as f:
                report = json.load(f)
        rows = {}
        for row in report["rows"]:
            rows.setdefault((row["family"], row["size"], row["robots"]), {})[row["variant"]] = row
        self.assertEqual(len(rows), (8 + 4) * 3, "every (family, size, k) of the default sweep")
        for key, by in rows.items():
            sync, one = by["canonical"], by["durations:1"]
            for field in ("instances", "executions", "states", "sum_min_time", "sum_max_time"):
                self.assertEqual(sync[field], one[field], (key, field))
            for claim, n in one["violations"].items():
                literal = claim[:-len("-scaled")] if claim.endswith("-scaled") else claim
                self.assertEqual(sync["violations"].get(literal, 0), n, (key, claim))
            for claim, n in sync["violations"].items():
                self.assertEqual(one["violations"].get(claim, 0), n, (key, claim))

    def test_durations_two_refutes_lemma2_and_its_counterexample_replays(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "r.json")
            r = run("verify", "trees:e=1..3", "--robots", "2", "--variant", "durations:2", "--claims",
                    "lemma2,lemma2-scaled,theorem1-scaled", "--counterexamples", d, "--json", out)
            self.assertEqual(r.returncode, 1, r.stdout + r.stderr)
            with open(out) as f:
                report = json.load(f)
            claims = {c["id"]: c for c in report["claims"]}
            cx = claims["lemma2"]["smallest_counterexample"]
            self.assertEqual(cx["variant"], "durations:2")
            self.assertTrue(any("travel" in m for m in cx["joint_moves"]))
            self.assertIsNone(claims["theorem1-scaled"]["smallest_counterexample"])
            rep = run("replay", os.path.join(d, "lemma2.trace.jsonl"))
            self.assertEqual(rep.returncode, 0, rep.stderr)


class LinearBound(unittest.TestCase):
    def test_prove_linear_bound_prints_the_bound_and_its_certificate(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "lb.json")
            r = run("prove", "linear-bound", "--robots", "2", "--max-edges", "6", "--check-edges", "7", "--json", out)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertIn("least total slack: t <= (2) e/k + (1) r + (0)   [optimal]", r.stdout)
            self.assertIn("\"a better bound exists\": unsat (optimal)", r.stdout)
            self.assertIn("check on every tree with 7..7 edges (115 trees): least total slack holds", r.stdout)
            with open(out) as f:
                j = json.load(f)
            self.assertEqual((j["lexicographic"]["a"], j["lexicographic"]["b"], j["lexicographic"]["c"]),
                             ("2", "1", "0"))
            self.assertTrue(j["lexicographic"]["tight"])
            self.assertTrue(j["lexicographic"]["tight"][0]["joint_moves"])
        r = run("prove", "linear-bound", "--robots", "2", "--max-edges", "0")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--max-edges 0 is out of range", r.stderr)


class FindingsPage(unittest.TestCase):
    def test_the_page_gains_durations_and_the_linear_bound_and_the_durations_page_is_written(self):
        docs = os.path.join(os.environ.get("MRDFS_SOURCE", "../.."), "docs", "findings")
        lb = [os.path.join(docs, f"linear-bound-k{k}.json") for k in (2, 3, 4)]
        with tempfile.TemporaryDirectory() as d:
            page, html = os.path.join(d, "findings.md"), os.path.join(d, "findings.html")
            r = run("findings", os.path.join(docs, "verify.json"), "--durations", os.path.join(docs, "durations.json"),
                    "--linear-bound", *lb, "--html", html, "--out", page)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(page) as f:
                text = f.read()
            self.assertIn("## Time under durations:D", text)
            self.assertIn("[findings-durations.html](findings-durations.html)", text)
            self.assertIn("- durations:2: the worst ratio is 3.500", text)
            self.assertIn("| 4 | 20298 trees, 1..12 edges | least total slack | t_c ≤ (8/3) e/k + (4/3) r + (0) |", text)
            with open(os.path.join(d, "findings-durations.html")) as f:
                self.assertIn('id="cx-theorem3-scaled"', f.read())
            # A linear-bound report without its fields is named, and nothing is written.
            bad = os.path.join(d, "bad.json")
            with open(bad, "w") as f:
                json.dump({"robots": 2}, f)
            out2 = os.path.join(d, "second.md")
            r = run("findings", os.path.join(docs, "verify.json"), "--linear-bound", bad, "--out", out2)
            self.assertEqual(r.returncode, 2, r.stdout)
            self.assertIn("bad.json: missing", r.stderr)
            self.assertFalse(os.path.exists(out2))


if __name__ == "__main__":
    unittest.main()
