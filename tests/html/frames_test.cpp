// The frames of a counterexample (html/frames.hpp): robots' places, arrivals
// (first visit, bounce, return), devices, and the frame where the claim breaks.
#include <gtest/gtest.h>

#include "mrdfs/findings/counterexample.hpp"
#include "mrdfs/html/frames.hpp"
#include "reports.hpp"

namespace mrdfs::html {
namespace {

// One robot on a triangle 0-1, 1-2, 0-2 rooted at 0: out through 1 and 2, a
// bounce back at the root through 0-2, then back the way it came.
nlohmann::json triangle_claim() {
  return nlohmann::json::parse(R"({"id": "example", "statement": "a statement", "smallest_counterexample": {
    "instance": "triangle", "robots": 1, "variant": "canonical", "time": 6, "explanation": "because",
    "graph": {"vertices": 3, "edges": [[0, 1], [1, 2], [0, 2]], "root": 0},
    "joint_moves": [[0], [1], [1], [1], [0], [0], [null]]}})");
}

TEST(Frames, OneFramePerTimeWithTheRobotsPlaces) {
  const Animation a = animate_counterexample(triangle_claim());
  ASSERT_EQ(a.frames.size(), 7u);
  const std::vector<Vertex> at = {0, 1, 2, 0, 2, 1, 0};
  const std::vector<std::string> arrival = {"", "first visit", "first visit", "bounce", "return", "return", "return"};
  for (std::size_t t = 0; t < at.size(); ++t) {
    const RobotPlace& r = a.frames[t].robots[0];
    EXPECT_EQ(a.frames[t].time, t);
    EXPECT_EQ(r.vertex, at[t]) << "t = " << t;
    EXPECT_EQ(r.arrived ? r.arrived->arrival : "", arrival[t]) << "t = " << t;
    if (t > 0) {
      EXPECT_EQ(r.arrived->from, at[t - 1]) << "t = " << t;
    }
  }
  EXPECT_EQ(a.frames[3].event, "r0 2 \u2192 0 (bounce)");
  EXPECT_EQ(a.frames[6].robots[0].status, RobotPlace::Status::terminated);
  EXPECT_EQ(a.frames[6].event, "r0 1 \u2192 0 (return); r0 terminates at the root");
  EXPECT_EQ(a.frames[0].event, "the robot starts at the root 0 and announces");
  // The bounce marks 0-2 (port 1 of the root) finished there, and is no departure.
  const Device& root = a.frames[3].devices[0];
  EXPECT_TRUE(root.exits[1].finished);
  EXPECT_FALSE(root.exits[0].finished);
  EXPECT_EQ(root.exits[0].departures, 1u);
  EXPECT_EQ(root.exits[1].departures, 0u);
  EXPECT_EQ(a.frames[3].robots[0].next_port, 1) << "straight back through the bounce edge";
}

TEST(Frames, DevicesHoldEachRobotsEntranceAndLastLeft) {
  const Animation a = animate_counterexample(triangle_claim());
  const Device& two = a.frames[2].devices[2];  // the robot has just entered 2 through 1-2, port 0 of 2
  EXPECT_TRUE(two.robots[0].visited);
  EXPECT_EQ(two.robots[0].entrance, 0);
  EXPECT_EQ(two.robots[0].last_left, 1) << "it announced port 1 (to 0)";
  EXPECT_FALSE(a.frames[1].devices[2].robots[0].visited);
  EXPECT_TRUE(a.frames[0].devices[0].robots[0].visited);
  EXPECT_EQ(a.frames[0].devices[0].robots[0].entrance, kNoPort) << "no entrance at the root";
}

TEST(Frames, TheClaimBreaksAtTheFrameOfItsTime) {
  nlohmann::json claim = triangle_claim();
  claim["smallest_counterexample"]["time"] = 3;
  const Animation a = animate_counterexample(claim);
  EXPECT_EQ(a.break_frame, 3u);
  EXPECT_EQ(a.frames[3].breaks, std::vector<std::string>{"example"});
  EXPECT_TRUE(a.frames[6].breaks.empty());
  EXPECT_FALSE(a.loop_from.has_value());
}

TEST(Frames, TheJsonHasEveryFrameAndThePortsOfEveryVertex) {
  const nlohmann::json j = animation_json(animate_counterexample(triangle_claim()));
  EXPECT_EQ(j["claim"], "example");
  EXPECT_EQ(j["frames"].size(), 7u);
  EXPECT_EQ(j["break_frame"], 6);
  EXPECT_TRUE(j["loop_from"].is_null());
  EXPECT_EQ(j["graph"]["ports"][0][1], (nlohmann::json{{"to", 2}, {"edge", 2}}));
  EXPECT_EQ(j["frames"][3]["robots"][0],
            (nlohmann::json{{"status", "active"}, {"vertex", 0}, {"next_port", 1},
                            {"arrived", {{"edge", 2}, {"from", 2}, {"arrival", "bounce"}}}}));
  EXPECT_EQ(j["frames"][3]["devices"][0]["exits"][1], (nlohmann::json{{"finished", true}, {"departures", 0}}));
  EXPECT_EQ(j["frames"][6]["robots"][0]["next_port"], nullptr);
  EXPECT_EQ(j["replay"], "mrdfs verify triangle --robots 1 --variant canonical --claims example --counterexamples DIR");
}

TEST(Frames, Lemma2BreaksWhenTheSecondRobotFinishes) {
  const findings::Report r = findings::test::read_report(findings::test::docs("findings/verify.json"));
  for (const nlohmann::json& c : r.json["claims"]) {
    if (c["id"] != "lemma2") continue;
    const Animation a = animate_counterexample(c);
    ASSERT_EQ(a.frames.size(), 13u);
    EXPECT_EQ(a.break_frame, 12u);
    EXPECT_EQ(a.frames[10].robots[0].status, RobotPlace::Status::terminated);
    EXPECT_EQ(a.frames[10].robots[1].status, RobotPlace::Status::active);
    EXPECT_EQ(a.frames[12].robots[1].status, RobotPlace::Status::terminated);
    EXPECT_EQ(a.frames[12].robots[1].vertex, 4u) << "at the root";
    return;
  }
  FAIL() << "docs/findings/verify.json has no lemma2";
}

}  // namespace
}  // namespace mrdfs::html
