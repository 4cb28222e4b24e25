// Replaying a report's counterexample (findings/counterexample.hpp): the
// worlds it goes through, the graph it records or its spec names, and a
// counterexample that does not replay.
#include <gtest/gtest.h>

#include "mrdfs/findings/counterexample.hpp"
#include "mrdfs/model/errors.hpp"
#include "reports.hpp"

namespace mrdfs::findings {
namespace {

TEST(Counterexample, TheStarIsExploredOutAndBackTwice) {
  const ReplayedCounterexample r = replay_counterexample(test::star_counterexample(), "lemma3-statement");
  ASSERT_EQ(r.worlds.size(), 5u);
  const WorldLayout& L = r.model.layout();
  const std::vector<Vertex> at = {0, 1, 0, 2, 0};  // port 0 leads to 1, port 1 to 2
  for (std::size_t t = 0; t < at.size(); ++t) EXPECT_EQ(L.vertex(r.worlds[t].data(), 0), at[t]) << "t = " << t;
  EXPECT_TRUE(r.replay.complete);
  EXPECT_EQ(r.model.exploration_time(r.worlds.back().data()), 4u);
  EXPECT_EQ(edges_text(r.model.graph()), "3 vertices, root 0, edges 0-1, 0-2");
}

TEST(Counterexample, TheRecordedGraphIsUsedBeforeTheSpec) {
  nlohmann::json cx = test::star_counterexample();
  // The same star with its edges listed the other way round: port 0 of the root now leads to 2.
  cx["graph"] = nlohmann::json::parse(R"({"vertices": 3, "edges": [[0, 2], [0, 1]], "root": 0})");
  const ReplayedCounterexample r = replay_counterexample(cx, "lemma3-statement");
  EXPECT_EQ(r.model.layout().vertex(r.worlds[1].data(), 0), 2u);
  cx["graph"]["edges"] = nlohmann::json::parse("[[0, 2], [0]]");
  EXPECT_THROW(counterexample_graph(cx, "report.json"), InputError);
}

TEST(Counterexample, AJointMoveTheModelForbidsNamesTheStep) {
  nlohmann::json cx = test::star_counterexample();
  cx["joint_moves"][2] = nlohmann::json::array({0});  // back to 1, whose edge is finished now
  try {
    replay_counterexample(cx, "lemma3-statement");
    FAIL() << "a forbidden joint move replayed";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("counterexample of lemma3-statement on trees:e=2,index=1"), std::string::npos) << what;
    EXPECT_NE(what.find("robot 0 at vertex 0 at t = 2 took port 0, which is not eligible"), std::string::npos) << what;
  }
  cx = test::star_counterexample();
  cx["variant"] = "bogus";
  EXPECT_THROW(replay_counterexample(cx, "lemma3-statement"), InputError);
}

TEST(Counterexample, EveryCommittedFindingReplaysToItsTime) {
  const Report r = test::read_report(test::docs("findings/verify.json"));
  std::size_t replayed = 0;
  for (const nlohmann::json& c : r.json["claims"]) {
    const nlohmann::json& cx = c["smallest_counterexample"];
    if (cx.is_null()) continue;
    const ReplayedCounterexample x = replay_counterexample(cx, c["id"]);
    EXPECT_EQ(x.model.layout().time(x.worlds.back().data()), cx["time"].get<std::uint32_t>()) << c["id"];
    ++replayed;
    if (c["id"] == "lemma2") {
      // "the robots finish at different times: robot 0 at 10, robot 1 at 12"
      EXPECT_EQ(x.model.layout().finish_time(x.worlds.back().data(), 0), 10u);
      EXPECT_EQ(x.model.layout().finish_time(x.worlds.back().data(), 1), 12u);
    }
  }
  EXPECT_EQ(replayed, 4u);  // lemma2, lemma3-statement, remark2, nary-symmetry
}

TEST(Counterexample, DurationsCounterexamplesReplayWithTheirTravelMarks) {
  // docs/findings/durations.json: under durations:D a robot on its way has
  // "travel" in the joint move; every counterexample replays to its time.
  const Report r = test::read_report(test::docs("findings/durations.json"));
  std::size_t replayed = 0;
  for (const nlohmann::json& c : r.json["claims"]) {
    const nlohmann::json& cx = c["smallest_counterexample"];
    if (cx.is_null()) continue;
    const ReplayedCounterexample x = replay_counterexample(cx, c["id"]);
    EXPECT_EQ(x.model.layout().time(x.worlds.back().data()), cx["time"].get<std::uint32_t>()) << c["id"];
    ++replayed;
  }
  EXPECT_EQ(replayed, 23u);
  // theorem3-scaled on the root with two leaves, k = 2, durations:2: t_c = 7.
  const nlohmann::json cx = nlohmann::json::parse(R"({"instance": "trees:e=2,index=1", "family": "trees", "size": 2,
    "robots": 2, "variant": "durations:2", "time": 7,
    "joint_moves": [[0, 1], ["travel", 0], [0, "travel"], ["travel", 0], [null, "travel"], [null, 0],
                    [null, "travel"], [null, null]]})");
  const ReplayedCounterexample x = replay_counterexample(cx, "theorem3-scaled");
  EXPECT_EQ(x.model.layout().time(x.worlds.back().data()), 7u);
  EXPECT_EQ(x.model.layout().finish_time(x.worlds.back().data(), 0), 4u);
  // Without the reading, "travel" is named as the error.
  nlohmann::json sync = cx;
  sync["variant"] = "canonical";
  EXPECT_THROW(replay_counterexample(sync, "theorem3-scaled"), InputError);
}

TEST(Counterexample, TheDrawingIsTheLastWorldTitledWithTheClaim) {
  const std::string dot = counterexample_dot(test::star_counterexample(), "lemma3-statement");
  EXPECT_EQ(dot.rfind("graph mrdfs {", 0), 0u);
  EXPECT_NE(dot.find("lemma3-statement fails on trees:e=2,index=1, k = 1, canonical, t = 4"), std::string::npos);
  EXPECT_NE(dot.find("r0*"), std::string::npos) << "the robot has terminated at the root";
}

}  // namespace
}  // namespace mrdfs::findings
