// The Section V experiments (experiments/): which points each figure plans,
// what a run gives on trees whose exploration time is known by hand, the
// bound check, the CSV and gnuplot output, and determinism across threads.
#include <gtest/gtest.h>

#include <atomic>
#include <sstream>

#include "mrdfs/experiments/gnuplot.hpp"
#include "mrdfs/experiments/section5.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::experiments {
namespace {

Settings small() {
  Settings s;
  s.trees = 3;
  s.max_edges = 30;
  s.points = 3;
  return s;
}

std::string csv(const Figure& f) {
  std::ostringstream out;
  write_csv(out, f);
  return out.str();
}

Figure run(int number, const Settings& s) {
  Figure f = plan_figure(number, s);
  std::atomic<std::size_t> done{0};
  run_figure(f, s, true, done);
  EXPECT_EQ(done.load(), run_count(f));
  return f;
}

TEST(Figures, NamesSelectOneFigureOrAll) {
  EXPECT_EQ(figures_named("all"), (std::vector<int>{6, 7, 8, 9, 10}));
  EXPECT_EQ(figures_named("fig8"), (std::vector<int>{8}));
  try {
    figures_named("fig11");
    FAIL() << "fig11 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("reproduce fig11: unknown figure"), std::string::npos) << e.what();
  }
}

TEST(Figures, PlansThePapersPanelsAndSizes) {
  const Settings s;  // the command's defaults: 20 sizes up to 2000 edges
  const Figure six = plan_figure(6, s);
  ASSERT_EQ(six.points.size(), 4u * 20u);  // panels k = 2, 3, 5, 20
  EXPECT_EQ(six.points.front().panel, "k=2");
  EXPECT_EQ(six.points.front().edges, 100u);
  EXPECT_EQ(six.points[19].edges, 2000u);
  EXPECT_EQ(six.points.back().robots, 20u);
  EXPECT_EQ(six.points.back().runs, 100u);
  // Fig. 8: N = 2, 3, 5 with radii up to 12, 8, 6, k = 2..6.
  EXPECT_EQ(plan_figure(8, s).points.size(), 5u * (12 + 8 + 6));
  // Fig. 9: the full 7-ary tree of radius 5 has 7 + 49 + ... + 7^5 = 19607 edges.
  const Figure nine = plan_figure(9, s);
  ASSERT_EQ(nine.points.size(), 15u);
  EXPECT_EQ(nine.points.front().edges, 19607u);
  EXPECT_EQ(nine.points.back().robots, 15u);
  EXPECT_EQ(plan_figure(10, s).points.size(), 2u * 20u);  // long and wide, k = 2
}

TEST(Figures, BadSettingsAreInputErrors) {
  Settings s = small();
  s.policy = "bogus";
  EXPECT_THROW(plan_figure(6, s), InputError);
  s = small();
  s.trees = 0;
  EXPECT_THROW(plan_figure(6, s), InputError);
  s = small();
  s.points = 40;  // more points than edges
  EXPECT_THROW(plan_figure(7, s), InputError);
  EXPECT_THROW(plan_figure(5, small()), InputError);
}

TEST(Runs, OneRobotTakesExactlyTwiceTheEdges) {
  // A single robot is depth-first search: t_c = 2e on every tree, which is
  // also the lower bound max(2e/1, 2r), and it saves nothing against 2e.
  Settings s = small();
  s.nary_runs = 2;
  s.policy = "first";
  const Figure nine = run(9, s);
  const Point& one = nine.points.front();
  ASSERT_EQ(one.robots, 1u);
  EXPECT_EQ(one.exploration_time_mean, 2.0 * 19607);
  EXPECT_EQ(one.exploration_time_min, 2u * 19607);
  EXPECT_EQ(one.lower_bound_mean, 2.0 * 19607);
  EXPECT_EQ(one.reduction_mean, 0.0);
  EXPECT_EQ(one.radius_mean, 5.0);
  EXPECT_TRUE(bound_violations(nine).empty());
  for (const Point& p : nine.points) {
    EXPECT_LE(p.lower_bound_mean, p.exploration_time_mean) << "k = " << p.robots;
    EXPECT_LE(p.exploration_time_mean, p.theorem2_mean) << "k = " << p.robots;
  }
}

TEST(Runs, TheSameSettingsGiveTheSameNumbersWithAnyThreadCount) {
  Settings one = small(), two = small();
  one.jobs = 1;
  two.jobs = 2;
  const Figure a = run(10, one), b = run(10, two);
  EXPECT_EQ(csv(a), csv(b));
  ASSERT_EQ(a.runs.size(), b.runs.size());
  for (std::size_t i = 0; i < a.runs.size(); ++i) EXPECT_EQ(a.runs[i].instance, b.runs[i].instance);
  Settings other = small();
  other.seed = 2;
  EXPECT_NE(csv(a), csv(run(10, other)));
}

TEST(Runs, BoundViolationsNameThePointAndTheBound) {
  Figure f;
  f.points.resize(2);
  f.points[1].above_theorem2 = 2;
  f.points[1].incomplete = 1;
  const std::vector<BoundViolation> v = bound_violations(f);
  ASSERT_EQ(v.size(), 2u);
  EXPECT_EQ(v[0].point, 1u);
  EXPECT_EQ(v[0].runs, 2u);
  EXPECT_EQ(v[0].bound, "above Theorem 2's bound");
  EXPECT_EQ(v[1].bound, "not finished within 4e + 16 steps");
}

TEST(Runs, TwoRobotReductionIsTheMeanOverRuns) {
  Figure f;
  f.points.resize(3);
  f.points[0] = Point{};
  f.points[0].kind = TreeKind::long_tree, f.points[0].robots = 2, f.points[0].runs = 1, f.points[0].reduction_mean = 0.5;
  f.points[1].kind = TreeKind::long_tree, f.points[1].robots = 2, f.points[1].runs = 3, f.points[1].reduction_mean = 0.2;
  f.points[2].kind = TreeKind::long_tree, f.points[2].robots = 3, f.points[2].runs = 5, f.points[2].reduction_mean = 0.9;
  EXPECT_DOUBLE_EQ(two_robot_reduction(f, TreeKind::long_tree), (0.5 + 3 * 0.2) / 4);
  EXPECT_EQ(two_robot_reduction(f, TreeKind::wide_tree), 0.0);
}

TEST(Output, CsvHasTheColumnsAndOneLinePerPoint) {
  const Figure f = run(7, small());
  const std::string text = csv(f);
  std::string header;
  for (std::string_view c : csv_columns()) header += (header.empty() ? "" : ",") + std::string(c);
  EXPECT_EQ(text.substr(0, text.find('\n')), header);
  EXPECT_EQ(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')), f.points.size() + 1);
  std::ostringstream runs;
  write_runs_csv(runs, f);
  EXPECT_NE(runs.str().find("\"wide:e=10,radius=3,seed="), std::string::npos) << runs.str();
}

TEST(Output, GnuplotScriptReadsItsCsvAndDrawsBothFormats) {
  const Settings s = small();
  std::ostringstream script;
  write_gnuplot_script(script, plan_figure(6, s), s);
  const std::string text = script.str();
  EXPECT_NE(text.find("if (!exists(\"data\")) data = \"fig6.csv\""), std::string::npos);
  EXPECT_NE(text.find("set multiplot layout 2,2"), std::string::npos);
  EXPECT_NE(text.find("do for [format in \"png svg\"]"), std::string::npos);
}

TEST(Gnuplot, StringsAreQuotedAndAMissingProgramIsSaidSo) {
  EXPECT_EQ(gnuplot_string("it's"), "'it''s'");
  EXPECT_EQ(plot("/nonexistent/gnuplot", "/tmp", "fig6"), PlotResult::missing);
}

}  // namespace
}  // namespace mrdfs::experiments
