// certify/counterexample_trace.hpp, write_sampled_counterexample: a sampled
// run's counterexample, drawn again from its run seed, written as a trace
// with its announcements that replays to the counterexample's final world.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "mrdfs/certify/counterexample_trace.hpp"
#include "mrdfs/certify/trace.hpp"
#include "mrdfs/checker/sample.hpp"
#include "mrdfs/properties/registry.hpp"

namespace mrdfs {
namespace {

TEST(SampledCounterexample, IsWrittenWithItsAnnouncementsAndReplaysToItsEnd) {
  // Remark 2 fails on every run of two robots on the root with a leaf and a
  // child with two leaves (docs/findings.md).
  const Graph g = Graph::from_edges(5, {{0, 1}, {0, 4}, {1, 2}, {1, 3}});
  bool given = false;
  checker::InstanceFeed feed = [&](checker::SweepInstance& out) {
    if (given) return false;
    given = true;
    out = checker::SweepInstance{"file", 4, "remark2-tree", g, {}};
    return true;
  };
  std::vector<const checker::Property*> properties{&properties::find_claim("remark2")->property()};
  checker::SampleOptions options;
  options.robots = {2};
  options.runs = 20;
  options.seed = 4;
  const checker::SampleResult result = checker::sample(feed, properties, options);
  ASSERT_TRUE(result.report.claims[0].smallest);
  ASSERT_TRUE(result.counterexample_seeds[0]);
  const checker::FoundCounterexample& found = *result.report.claims[0].smallest;
  const std::uint64_t seed = *result.counterexample_seeds[0];

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mrdfs_sampled_counterexample_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "remark2.trace.jsonl").string();
  write_sampled_counterexample(path, found, seed);
  std::ifstream in(path);
  const Trace trace = read_trace(in, path);
  EXPECT_EQ(trace.header.policy, "mrdfs sample: random(seed=" + std::to_string(seed) +
                                     "), counterexample to remark2-tree");
  EXPECT_EQ(trace.header.robots, 2u);
  ASSERT_EQ(trace.steps.size(), found.counterexample.joint_moves.size());
  for (std::size_t t = 0; t < trace.steps.size(); ++t) {
    EXPECT_EQ(trace.steps[t].moves, found.counterexample.joint_moves[t]) << "step " << t;
    EXPECT_TRUE(trace.steps[t].choices) << "step " << t << " has no announcements";
  }
  // Remark 2 is decided at the end of the run: the world is final, the end line written.
  ASSERT_TRUE(trace.end);
  EXPECT_EQ(trace.end->exploration_time, found.counterexample.time);
  const Model model(g, 2);
  const Replay replay = replay_trace(model, trace, path);
  EXPECT_TRUE(replay.complete);
  EXPECT_EQ(replay.steps, found.counterexample.joint_moves.size());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mrdfs
