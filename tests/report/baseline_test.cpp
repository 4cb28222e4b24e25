// report/baseline.hpp: a baseline is the report without its timings, an
// incomplete run writes none, and the exit code of a sweep (README's
// contract) with and without a baseline.
#include "mrdfs/report/baseline.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace mrdfs::checker {
namespace {

// Returns a report with one universal claim counted `holds` and `fails` times.
SweepReport report_with(std::uint64_t holds, std::uint64_t fails, bool complete) {
  SweepReport report;
  ClaimTotals t;
  t.id = "lemma1";
  t.instances = holds + fails;
  t.holds = holds;
  t.fails = fails;
  report.claims.push_back(t);
  report.complete = complete;
  if (!complete) report.stopped_by = "max-states";
  return report;
}

TEST(Baseline, LeavesOutWhatChangesFromRunToRun) {
  const nlohmann::json j = baseline_json({{"seconds", 1.5}, {"jobs", 4}, {"ranks", 2}, {"rows", {1, 2}}});
  EXPECT_EQ(j, (nlohmann::json{{"rows", {1, 2}}}));
}

TEST(Baseline, AnIncompleteRunWritesNone) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "mrdfs_baseline_test.json";
  std::filesystem::remove(path);
  EXPECT_FALSE(write_baseline(path, report_with(1, 0, false), {{"seconds", 1}}));
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(write_baseline(path, report_with(1, 0, true), {{"seconds", 1}, {"claims", 1}}));
  std::ifstream in(path);
  EXPECT_EQ(nlohmann::json::parse(in), (nlohmann::json{{"claims", 1}}));
  std::filesystem::remove(path);
}

TEST(Baseline, ExitCodes) {
  EXPECT_EQ(sweep_exit_code(report_with(2, 0, true)), 0);
  EXPECT_EQ(sweep_exit_code(report_with(2, 1, true)), 1);
  EXPECT_EQ(sweep_exit_code(report_with(2, 0, false)), 3);
  EXPECT_EQ(sweep_exit_code(report_with(2, 1, false)), 1);  // a counterexample outranks incomplete
  // With a baseline its findings are known: only a difference fails.
  EXPECT_EQ(sweep_exit_code(report_with(2, 1, true), 0), 0);
  EXPECT_EQ(sweep_exit_code(report_with(2, 0, true), 1), 1);
  EXPECT_EQ(sweep_exit_code(report_with(2, 1, false), 0), 3);
}

}  // namespace
}  // namespace mrdfs::checker
