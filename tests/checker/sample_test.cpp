// checker/sample.hpp, sample_run_total: the runs a sample draws, for the
// progress line's total.
#include "mrdfs/checker/sample.hpp"

#include <gtest/gtest.h>

#include <cstdint>

namespace mrdfs::checker {
namespace {

TEST(SampleRunTotal, IsRunsTimesRobotCountsTimesVariantsPerInstance) {
  SampleOptions options;
  options.runs = 5;
  options.robots = {1, 2, 3};
  options.variants = {Rules{}, Rules{}};
  EXPECT_EQ(sample_run_total(7, options), std::optional<std::uint64_t>(7 * 5 * 3 * 2));
  EXPECT_EQ(sample_run_total(0, options), std::optional<std::uint64_t>(0));
}

TEST(SampleRunTotal, IsUnknownWithoutAnInstanceCountOrPast64Bits) {
  SampleOptions options;
  options.runs = 1000;
  options.robots = {1, 2};
  EXPECT_EQ(sample_run_total(std::nullopt, options), std::nullopt);
  EXPECT_EQ(sample_run_total(UINT64_MAX / 1000, options), std::nullopt);  // x 2000 overflows
  EXPECT_EQ(sample_run_total(UINT64_MAX / 2000, options), std::optional<std::uint64_t>(UINT64_MAX / 2000 * 2000));
}

}  // namespace
}  // namespace mrdfs::checker
