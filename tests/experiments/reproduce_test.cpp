// experiments/reproduce.hpp: a run of Section V's figures as `mrdfs reproduce`
// makes it: the settings line, a figure run with its progress, its files, the
// bound check, Fig. 10's savings and the plots-skipped message.
#include "mrdfs/experiments/reproduce.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace mrdfs::experiments {
namespace {

Settings tiny() {
  Settings s;
  s.trees = 2;
  s.max_edges = 20;
  s.points = 2;
  s.jobs = 1;
  return s;
}

// Returns the figure run with progress to `progress` (not a terminal).
Figure run_tiny(int number, std::ostream* progress) {
  Figure f = plan_figure(number, tiny());
  run_figure_with_progress(f, tiny(), true, progress, false);
  return f;
}

TEST(Reproduce, TheSettingsLineNamesEverySettingThatFixesTheFiles) {
  EXPECT_EQ(settings_line("fig6", tiny()),
            "mrdfs reproduce fig6: --seed 1 --trees 2 --nary-runs 10 --max-edges 20 --points 2 --long-branches 3 "
            "--wide-radius 3 --policy random (jobs: 1)\n");
}

TEST(Reproduce, AFigureRunsToTheEndAndSaysHowManyRuns) {
  std::ostringstream progress;
  const Figure f = run_tiny(6, &progress);
  EXPECT_EQ(f.runs.size(), run_count(f));  // keep_runs: every run is kept
  EXPECT_EQ(progress.str().rfind("fig6: " + std::to_string(run_count(f)) + " runs in ", 0), 0u) << progress.str();
  const Figure quiet = run_tiny(6, nullptr);
  EXPECT_EQ(quiet.runs.size(), run_count(quiet));
}

TEST(Reproduce, TheBoundCheckNamesThePointsThatBreakABound) {
  Figure f = run_tiny(10, nullptr);
  std::ostringstream held;
  EXPECT_EQ(print_bound_check(held, f), 0u);
  EXPECT_EQ(held.str(), "every run within its bounds (lower bound <= t_c <= Theorem 2, Theorem 3)\n");
  f.points[1].above_theorem2 = 1;
  const Point& p = f.points[1];
  std::ostringstream broken;
  EXPECT_EQ(print_bound_check(broken, f), 1u);
  EXPECT_EQ(broken.str().rfind(fmt::format("  COUNTEREXAMPLE fig10 {} k={} e={}: 1 of {} runs ", p.panel, p.robots,
                                           p.edges, p.runs),
                               0),
            0u)
      << broken.str();
}

TEST(Reproduce, OnlyFigureTenHasTheTwoRobotSavings) {
  EXPECT_EQ(two_robot_savings(run_tiny(6, nullptr), tiny()), "");
  const std::string savings = two_robot_savings(run_tiny(10, nullptr), tiny());
  EXPECT_EQ(savings.rfind("two robots against single-robot DFS (mean of 1 - t_c / 2e over the 4 trees of Fig. 10 "
                          "per kind):\n  wide trees: t_c ",
                          0),
            0u)
      << savings;
  EXPECT_NE(savings.find("% below 2e (the paper: about 30%)\n"), std::string::npos) << savings;
}

TEST(Reproduce, TheFilesAreTheCsvTheScriptAndTheRuns) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mrdfs_reproduce_test";
  std::filesystem::create_directories(dir);
  const Figure f = run_tiny(7, nullptr);
  const std::vector<std::string> written = write_figure_files(dir.string(), f, tiny(), true);
  const std::string stem = dir.string() + "/fig7";
  EXPECT_EQ(written, (std::vector<std::string>{stem + ".csv", stem + ".gp", stem + "-runs.csv"}));
  std::ifstream csv(stem + ".csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("figure,panel,", 0), 0u) << header;
  EXPECT_EQ(write_figure_files(dir.string(), f, tiny(), false).size(), 2u);
  std::filesystem::remove_all(dir);
}

TEST(Reproduce, SkippedPlotsNameTheProgramAndTheScript) {
  EXPECT_EQ(plot_skipped_message(PlotResult::drawn, "gnuplot", "d/fig6"), "");
  EXPECT_EQ(plot_skipped_message(PlotResult::missing, "gp", "d/fig6"),
            "mrdfs: plots skipped: cannot run 'gp' (install gnuplot, or pass --gnuplot PROG or --no-plots); the CSV "
            "files and gnuplot scripts are written\n");
  EXPECT_EQ(plot_skipped_message(PlotResult::failed, "gp", "d/fig6"),
            "mrdfs: plots skipped: 'gp' failed on d/fig6.gp (its message is above); the CSV files and gnuplot "
            "scripts are written\n");
}

}  // namespace
}  // namespace mrdfs::experiments
