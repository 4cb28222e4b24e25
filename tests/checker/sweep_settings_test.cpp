// checker/sweep_settings.hpp: a sweep's settings as `mrdfs verify` and
// Python's verify spell them, parsed into SweepOptions, and refused with the
// option named.
#include "mrdfs/checker/sweep_settings.hpp"

#include <gtest/gtest.h>

#include <string>

#include "mrdfs/model/errors.hpp"

namespace mrdfs::checker {
namespace {

// Returns the message of the InputError that sweep_options throws.
std::string refusal(const SweepSettings& settings) {
  try {
    sweep_options(settings);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SweepSettings, TheCommandsWordsBecomeOptions) {
  SweepSettings s;
  s.robots = "3,1..2,2";
  s.variants = "async,canonical,crash:1+async";
  s.reductions = "none";
  s.max_states = "500";
  s.max_memory = "2G";
  s.jobs = "2";
  s.shard = "1/3";
  const SweepOptions o = sweep_options(s);
  EXPECT_EQ(o.robots, (std::vector<std::size_t>{3, 1, 2}));
  ASSERT_EQ(o.variants.size(), 3u);
  EXPECT_EQ(o.variants[0].variant_name(), "async");
  EXPECT_EQ(o.variants[2].variant_name(), "async+crash:1");
  EXPECT_FALSE(o.reductions.robot_symmetry);
  EXPECT_EQ(o.max_states, 500u);
  EXPECT_EQ(o.max_memory, std::uint64_t{2} << 30);
  EXPECT_EQ(o.jobs, 2u);
  EXPECT_EQ((std::pair{o.shard_index, o.shard_count}), (std::pair<std::size_t, std::size_t>{1, 3}));
  EXPECT_FALSE(o.deadline.has_value());
  s.time_limit = "inf";
  EXPECT_FALSE(sweep_options(s).deadline.has_value());
  s.time_limit = "5";
  EXPECT_TRUE(sweep_options(s).deadline.has_value());
}

TEST(SweepSettings, RefusalsNameTheOption) {
  auto with = [](auto change) {
    SweepSettings s;
    change(s);
    return refusal(s);
  };
  EXPECT_EQ(with([](SweepSettings& s) { s.robots = "0"; }), "--robots 0: the number of robots k must be at least 1");
  EXPECT_EQ(with([](SweepSettings& s) { s.robots = "1", s.variants = "crash:1"; }),
            "--variant crash:1 with --robots 1: crash:1 needs at least 2 robots (at least one survives)");
  EXPECT_EQ(with([](SweepSettings& s) { s.reductions = "automorphisms,"; }).rfind("--reductions 'automorphisms,': ", 0),
            0u);
  EXPECT_EQ(with([](SweepSettings& s) { s.shard = "3/3"; }), "--shard 3/3: expected i/N with 0 <= i < N");
  EXPECT_EQ(with([](SweepSettings& s) { s.max_states = "-1"; }), "--max-states -1: expected a non-negative integer");
  EXPECT_EQ(with([](SweepSettings& s) { s.time_limit = "nan"; }),
            "--time-limit nan: expected a number of seconds >= 0, or inf");
  EXPECT_EQ(with([](SweepSettings& s) { s.max_memory = "0"; }),
            "--max-memory 0: expected a positive size such as 800M or 2G");
  EXPECT_NE(with([](SweepSettings& s) { s.variants = "canonical,nonsense"; }).find("--variant canonical,nonsense: "),
            std::string::npos);
}

}  // namespace
}  // namespace mrdfs::checker
