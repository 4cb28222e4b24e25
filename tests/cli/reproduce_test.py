"""End-to-end tests of `mrdfs reproduce` (the paper's Section V, Figs. 6-10).

Each test runs the built binary ($MRDFS) on a small version of a figure (few
trees, small e) and checks the CSV it writes: its columns and row count, the
bounds in every row, values computed by hand, agreement with `mrdfs simulate`
run by run, determinism, the plots, and the exit codes of README's contract.
"""
import csv
import os
import shutil
import subprocess
import tempfile
import unittest

MRDFS = os.environ.get("MRDFS", "mrdfs")

COLUMNS = ["figure", "panel", "family", "N", "radius_parameter", "k", "edges", "runs",
           "radius_mean", "t_c_mean", "t_c_min", "t_c_max", "lower_bound_mean", "theorem2_mean",
           "theorem3_mean", "single_robot_dfs", "reduction_mean", "below_lower_bound",
           "above_theorem2", "above_theorem3", "incomplete"]

# A small Fig. 6/7/10: 3 trees per point, e = 20, 40, 60.
SMALL = ["--trees", "3", "--max-edges", "60", "--points", "3", "--quiet"]


def run(*args):
    return subprocess.run([MRDFS, *args], capture_output=True, text=True, timeout=120)


def read_csv(path):
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        return header, [dict(zip(header, row)) for row in reader]


class Reproduce(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="mrdfs-reproduce-test-")
        self.addCleanup(shutil.rmtree, self.dir)

    def reproduce(self, *args, expect=0):
        r = run("reproduce", *args, "--out", self.dir)
        self.assertEqual(r.returncode, expect, r.stdout + r.stderr)
        return r

    def assertWithinBounds(self, rows):
        for row in rows:
            t = float(row["t_c_mean"])
            self.assertLessEqual(float(row["lower_bound_mean"]), t, row)
            self.assertLessEqual(t, float(row["theorem2_mean"]), row)
            self.assertLessEqual(float(row["theorem2_mean"]), float(row["single_robot_dfs"]), row)
            self.assertEqual(int(row["single_robot_dfs"]), 2 * int(row["edges"]), row)
            self.assertLessEqual(int(row["t_c_min"]), t, row)
            self.assertLessEqual(t, int(row["t_c_max"]), row)
            for column in ("below_lower_bound", "above_theorem2", "above_theorem3", "incomplete"):
                self.assertEqual(row[column], "0", row)
            if row["k"] == "2":
                self.assertLessEqual(t, float(row["theorem3_mean"]), row)
            else:
                self.assertEqual(row["theorem3_mean"], "", row)

    def test_fig9_one_robot_takes_2e_and_more_robots_take_less(self):
        self.reproduce("fig9", "--nary-runs", "2", "--no-plots", "--quiet")
        header, rows = read_csv(os.path.join(self.dir, "fig9.csv"))
        self.assertEqual(header, COLUMNS)
        self.assertEqual([int(row["k"]) for row in rows], list(range(1, 16)))
        self.assertWithinBounds(rows)
        # The full 7-ary tree of radius 5: 7 + 49 + 343 + 2401 + 16807 edges.
        self.assertTrue(all(row["edges"] == "19607" and row["radius_mean"] == "5.0000" for row in rows))
        self.assertEqual(float(rows[0]["t_c_mean"]), 39214)  # k = 1 is single-robot DFS: 2e
        self.assertEqual(float(rows[0]["reduction_mean"]), 0)
        times = [float(row["t_c_mean"]) for row in rows]
        self.assertEqual(times, sorted(times, reverse=True))  # "consistently reduced" (Section V)
        self.assertEqual(len(set(times)), 15)

    def test_fig8_rows_and_a_hand_checked_point(self):
        self.reproduce("fig8", "--nary-runs", "1", "--no-plots", "--quiet")
        header, rows = read_csv(os.path.join(self.dir, "fig8.csv"))
        self.assertEqual(header, COLUMNS)
        self.assertEqual(len(rows), 5 * (12 + 8 + 6))  # k = 2..6; r = 1..12, 1..8, 1..6 for N = 2, 3, 5
        self.assertEqual({row["panel"] for row in rows}, {"N=2", "N=3", "N=5"})
        self.assertWithinBounds(rows)
        point = {(row["N"], row["k"], row["radius_parameter"]): row for row in rows}
        # N = 3, r = 5, k = 2: e = 363, and the two robots take e + r = 368 (Theorem 3 is tight).
        self.assertEqual(point[("3", "2", "5")]["edges"], "363")
        self.assertEqual(float(point[("3", "2", "5")]["t_c_mean"]), 368)
        # N = 2, r = 1, k = 2: one robot per leaf, back at time 2.
        self.assertEqual(float(point[("2", "2", "1")]["t_c_mean"]), 2)

    def test_fig6_rows_by_panel_and_edges(self):
        self.reproduce("fig6", *SMALL, "--no-plots")
        header, rows = read_csv(os.path.join(self.dir, "fig6.csv"))
        self.assertEqual(header, COLUMNS)
        self.assertEqual([(row["k"], row["edges"]) for row in rows],
                         [(k, e) for k in ("2", "3", "5", "20") for e in ("20", "40", "60")])
        self.assertTrue(all(row["family"] == "long" and row["runs"] == "3" for row in rows))
        self.assertWithinBounds(rows)

    def test_fig10_runs_repeat_with_simulate_and_reductions_are_printed(self):
        r = self.reproduce("fig10", *SMALL, "--runs", "--no-plots")
        header, rows = read_csv(os.path.join(self.dir, "fig10.csv"))
        self.assertEqual([(row["panel"], row["edges"]) for row in rows],
                         [(p, e) for p in ("long", "wide") for e in ("20", "40", "60")])
        self.assertWithinBounds(rows)
        self.assertIn("wide trees: t_c ", r.stdout)
        self.assertIn("long trees: t_c ", r.stdout)
        self.assertIn("(the paper: about 50%)", r.stdout)
        _, runs = read_csv(os.path.join(self.dir, "fig10-runs.csv"))
        self.assertEqual(len(runs), 6 * 3)
        for one in runs[::4]:
            sim = run("simulate", "--family", one["instance"], "--robots", "2", "--policy", "random",
                      "--seed", one["policy_seed"], "--json", "-")
            self.assertEqual(sim.returncode, 0, sim.stderr)
            self.assertIn(f'"exploration_time": {one["t_c"]},', sim.stdout)
            self.assertIn(f'"radius": {one["radius"]},', sim.stdout)
        # The mean of a point is the mean of its runs.
        first = [int(one["t_c"]) for one in runs if one["panel"] == "long" and one["edges"] == "20"]
        self.assertAlmostEqual(float(rows[0]["t_c_mean"]), sum(first) / 3, places=3)

    def test_fig10_runs_the_two_robot_points_of_figs_6_and_7(self):
        self.reproduce("fig6", *SMALL, "--no-plots")
        self.reproduce("fig7", *SMALL, "--no-plots")
        self.reproduce("fig10", *SMALL, "--no-plots")
        _, long_rows = read_csv(os.path.join(self.dir, "fig6.csv"))
        _, wide_rows = read_csv(os.path.join(self.dir, "fig7.csv"))
        _, rows = read_csv(os.path.join(self.dir, "fig10.csv"))
        same = ("edges", "radius_mean", "t_c_mean", "t_c_min", "t_c_max", "theorem3_mean")
        expected = [[row[c] for c in same] for row in long_rows + wide_rows if row["k"] == "2"]
        self.assertEqual([[row[c] for c in same] for row in rows], expected)

    def test_same_seed_same_files_whatever_the_jobs_and_other_seed_other_trees(self):
        self.reproduce("fig7", *SMALL, "--no-plots", "--jobs", "1")
        with open(os.path.join(self.dir, "fig7.csv")) as f:
            one_job = f.read()
        self.reproduce("fig7", *SMALL, "--no-plots", "--jobs", "2")
        with open(os.path.join(self.dir, "fig7.csv")) as f:
            self.assertEqual(f.read(), one_job)
        self.reproduce("fig7", *SMALL, "--no-plots", "--seed", "2")
        with open(os.path.join(self.dir, "fig7.csv")) as f:
            self.assertNotEqual(f.read(), one_job)

    @unittest.skipUnless(shutil.which("gnuplot"), "gnuplot is not installed")
    def test_plots_are_written_whole(self):
        self.reproduce("fig10", *SMALL)
        names = sorted(os.listdir(self.dir))
        self.assertEqual(names, ["fig10.csv", "fig10.gp", "fig10.png", "fig10.svg"])
        with open(os.path.join(self.dir, "fig10.png"), "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")
        with open(os.path.join(self.dir, "fig10.svg")) as f:
            svg = f.read()
        self.assertIn("<svg", svg)
        self.assertIn("edges e", svg)
        self.assertIn("Theorem 3 bound e + r", svg)

    def test_missing_gnuplot_skips_plots_with_status_3(self):
        r = self.reproduce("fig10", *SMALL, "--gnuplot", os.path.join(self.dir, "no-such-gnuplot"), expect=3)
        self.assertIn("plots skipped", r.stderr)
        self.assertEqual(sorted(os.listdir(self.dir)), ["fig10.csv", "fig10.gp"])


class BadInput(unittest.TestCase):
    def assertBad(self, r, *fragments):
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        for fragment in fragments:
            self.assertIn(fragment, r.stderr)

    def test_unknown_figure(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "out")
            self.assertBad(run("reproduce", "fig5", "--out", out), "fig5", "unknown figure")
            self.assertFalse(os.path.exists(out))

    def test_out_under_a_file(self):
        with tempfile.TemporaryDirectory() as d:
            blocker = os.path.join(d, "file")
            with open(blocker, "w") as f:
                f.write("x")
            self.assertBad(run("reproduce", "fig9", "--out", os.path.join(blocker, "figures")), "cannot create")
            self.assertEqual(os.listdir(d), ["file"])

    def test_bad_values(self):
        with tempfile.TemporaryDirectory() as d:
            self.assertBad(run("reproduce", "fig6", "--trees", "0", "--out", d), "--trees 0")
            self.assertBad(run("reproduce", "fig9", "--policy", "bogus", "--out", d), "--policy bogus")
            self.assertBad(run("reproduce", "fig6", "--max-edges", "2", "--points", "3", "--out", d), "--max-edges 2")
            self.assertBad(run("reproduce", "fig6", "--max-edges", "6", "--points", "3", "--long-branches", "5",
                               "--out", d), "--long-branches 5")
            self.assertEqual(os.listdir(d), [])

    def test_help_describes_figures_outputs_and_exit_status(self):
        r = run("reproduce", "--help")
        self.assertEqual(r.returncode, 0)
        for fragment in ("fig6", "fig7", "fig8", "fig9", "fig10", "EXIT STATUS", "figN.csv", "--no-plots"):
            self.assertIn(fragment, r.stdout)


if __name__ == "__main__":
    unittest.main()
