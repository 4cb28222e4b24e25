// report/sample_report.hpp: what `mrdfs sample` prints and writes: the seed
// line, the table's "not exhaustive" line, the JSON report's seed, and the
// command that draws a failing run again.
#include "mrdfs/report/sample_report.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace mrdfs::checker {
namespace {

// A sampled report of 3 runs in which claim "lemma2" failed on a run of two
// robots on the path 0-1 under durations:2.
SweepReport failed_sample() {
  SweepReport report;
  report.mode = "sampled";
  report.searches = 3;
  ClaimTotals lemma2;
  lemma2.id = "lemma2";
  lemma2.instances = 3;
  lemma2.fails = 1;
  lemma2.holds = 2;
  lemma2.executions = 3;
  FoundCounterexample found;
  found.instance = "paths:e=1";
  found.graph = Graph::from_edges(2, {{0, 1}});
  found.robots = 2;
  found.rules.durations = 2;
  found.counterexample.time = 4;
  lemma2.smallest = found;
  report.claims.push_back(lemma2);
  return report;
}

const std::vector<ClaimLabel> kLabels{{"lemma2", "graphs", "the robots finish together"}};

TEST(SampleReport, TheSeedLineNamesTheSeedAndTheRunsPerCombination) {
  EXPECT_EQ(sample_seed_line(7, 1),
            "sample: seed 7 (give --seed 7 to draw the same runs), 1 random run per instance, robot count and variant\n");
  EXPECT_EQ(sample_seed_line(12, 5),
            "sample: seed 12 (give --seed 12 to draw the same runs), 5 random runs per instance, robot count and "
            "variant\n");
}

TEST(SampleReport, TheTableSaysTheVerdictsCoverTheRunsDrawn) {
  std::ostringstream out;
  print_sample_table(out, failed_sample(), kLabels);
  const std::string text = out.str();
  EXPECT_NE(text.find("lemma2 | graphs"), std::string::npos) << text;
  const std::string last = "sampled 3 runs, not exhaustive: 'holds' means the claim held on every run drawn, "
                           "not on every execution\n";
  ASSERT_GE(text.size(), last.size());
  EXPECT_EQ(text.substr(text.size() - last.size()), last);
}

TEST(SampleReport, TheJsonReportCarriesTheSeedAndTheRuns) {
  const nlohmann::json j = sample_json(failed_sample(), kLabels, {"paths:e=1"}, 99, 3);
  EXPECT_EQ(j["mode"], "sampled");
  EXPECT_EQ(j["seed"], 99u);
  EXPECT_EQ(j["runs_per_combination"], 3u);
  EXPECT_EQ(j["claims"][0]["id"], "lemma2");
}

TEST(SampleReport, TheReproduceLineIsASimulateCommandWithTheRunSeed) {
  const SweepReport report = failed_sample();
  EXPECT_EQ(sample_reproduce_line(report.claims[0], 4242),
            "lemma2: reproduce with mrdfs simulate --family 'paths:e=1' --robots 2 --variant durations:2 --policy "
            "random --seed 4242\n");
}

}  // namespace
}  // namespace mrdfs::checker
