// The spider replay: hand-written schedules that the model must accept or
// refuse, so that "replayed in the model" means something.
#include <gtest/gtest.h>

#include "mrdfs/proofs/lemma3.hpp"

namespace mrdfs::proofs {
namespace {

// One robot, DFS over two legs of lengths 1 and 2 (time unit = 2 steps).
Lemma3Schedule single_robot() {
  Lemma3Schedule s;
  s.robots = 1;
  s.edges = 2;
  s.arrival = {0};
  s.announcements = {{0, 0, 0, 1, 1}, {0, 1, 1, 2, 3}, {0, 3, 2, 0, 0}};
  s.counts = {1, 1};
  return s;
}

TEST(Lemma3Replay, SingleRobotDepthFirstIsRealised) {
  const Lemma3Replay r = replay_on_spider(single_robot(), ChoiceRule::least_used);
  EXPECT_TRUE(r.realised) << r.message;
  EXPECT_EQ(r.legs, (std::vector<unsigned>{1, 2}));
  EXPECT_EQ(r.counts, (std::vector<unsigned>{1, 1}));
}

TEST(Lemma3Replay, WrongReturnTimeIsRefused) {
  Lemma3Schedule s = single_robot();
  s.announcements[2].time = 2;  // leaves at 2, but leg 2 (length 2) brings it back only at 3
  const Lemma3Replay r = replay_on_spider(s, ChoiceRule::least_used);
  EXPECT_FALSE(r.realised) << r.message;
}

TEST(Lemma3Replay, LeastUsedRefusesTwoRobotsOnOneEdgeAtTheStart) {
  Lemma3Schedule s;
  s.robots = 2;
  s.edges = 2;
  s.arrival = {0, 0};
  s.announcements = {{0, 0, 0, 1, 1}, {1, 0, 1, 1, 1}, {0, 1, 2, 2, 2}, {1, 1, 3, 2, 2},
                     {0, 2, 4, 0, 0}, {1, 2, 5, 0, 0}};
  s.counts = {2, 2};
  EXPECT_FALSE(replay_on_spider(s, ChoiceRule::least_used).realised);
  EXPECT_TRUE(replay_on_spider(s, ChoiceRule::no_preference).realised);
}

TEST(Lemma3Replay, StaggeredArrivalsAreNotReplayed) {
  Lemma3Schedule s = single_robot();
  s.robots = 2;
  s.arrival = {0, 1};
  const Lemma3Replay r = replay_on_spider(s, ChoiceRule::least_used);
  EXPECT_FALSE(r.realised);
  EXPECT_NE(r.message.find("different times"), std::string::npos);
}

}  // namespace
}  // namespace mrdfs::proofs
