// The frames of a counterexample (html/frames.hpp): robots' places, arrivals
// (first visit, bounce, return), devices, and the frame where the claim
// breaks; under every reading: crashes and erasures between steps, async
// events one by one, a lasso's loop.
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
  ASSERT_EQ(a.execution.frames.size(), 7u);
  const std::vector<Vertex> at = {0, 1, 2, 0, 2, 1, 0};
  const std::vector<std::string> arrival = {"", "first visit", "first visit", "bounce", "return", "return", "return"};
  for (std::size_t t = 0; t < at.size(); ++t) {
    const RobotPlace& r = a.execution.frames[t].robots[0];
    EXPECT_EQ(a.execution.frames[t].time, t);
    EXPECT_EQ(r.vertex, at[t]) << "t = " << t;
    EXPECT_EQ(r.arrived ? r.arrived->arrival : "", arrival[t]) << "t = " << t;
    if (t > 0) {
      EXPECT_EQ(r.arrived->from, at[t - 1]) << "t = " << t;
    }
  }
  EXPECT_EQ(a.execution.frames[3].event, "r0 2 \u2192 0 (bounce)");
  EXPECT_EQ(a.execution.frames[6].robots[0].status, RobotPlace::Status::terminated);
  EXPECT_EQ(a.execution.frames[6].event, "r0 1 \u2192 0 (return); r0 terminates at the root");
  EXPECT_EQ(a.execution.frames[0].event, "the robot starts at the root 0 and announces");
  // The bounce marks 0-2 (port 1 of the root) finished there, and is no departure.
  const Device& root = a.execution.frames[3].devices[0];
  EXPECT_TRUE(root.exits[1].finished);
  EXPECT_FALSE(root.exits[0].finished);
  EXPECT_EQ(root.exits[0].departures, 1u);
  EXPECT_EQ(root.exits[1].departures, 0u);
  EXPECT_EQ(a.execution.frames[3].robots[0].next_port, 1) << "straight back through the bounce edge";
}

TEST(Frames, DevicesHoldEachRobotsEntranceAndLastLeft) {
  const Animation a = animate_counterexample(triangle_claim());
  const Device& two = a.execution.frames[2].devices[2];  // the robot has just entered 2 through 1-2, port 0 of 2
  EXPECT_TRUE(two.robots[0].visited);
  EXPECT_EQ(two.robots[0].entrance, 0);
  EXPECT_EQ(two.robots[0].last_left, 1) << "it announced port 1 (to 0)";
  EXPECT_FALSE(a.execution.frames[1].devices[2].robots[0].visited);
  EXPECT_TRUE(a.execution.frames[0].devices[0].robots[0].visited);
  EXPECT_EQ(a.execution.frames[0].devices[0].robots[0].entrance, kNoPort) << "no entrance at the root";
}

TEST(Frames, TheClaimBreaksAtTheFrameOfItsTime) {
  nlohmann::json claim = triangle_claim();
  claim["smallest_counterexample"]["time"] = 3;
  const Animation a = animate_counterexample(claim);
  EXPECT_EQ(*a.execution.break_frame, 3u);
  EXPECT_EQ(a.execution.frames[3].breaks, std::vector<std::string>{"example"});
  EXPECT_TRUE(a.execution.frames[6].breaks.empty());
  EXPECT_FALSE(a.execution.loop_from.has_value());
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
    ASSERT_EQ(a.execution.frames.size(), 13u);
    EXPECT_EQ(*a.execution.break_frame, 12u);
    EXPECT_EQ(a.execution.frames[10].robots[0].status, RobotPlace::Status::terminated);
    EXPECT_EQ(a.execution.frames[10].robots[1].status, RobotPlace::Status::active);
    EXPECT_EQ(a.execution.frames[12].robots[1].status, RobotPlace::Status::terminated);
    EXPECT_EQ(a.execution.frames[12].robots[1].vertex, 4u) << "at the root";
    return;
  }
  FAIL() << "docs/findings/verify.json has no lemma2";
}

// Returns a claim whose smallest counterexample is `cx` (a JSON text).
nlohmann::json claim_of(const char* cx, const char* quantifier = "universal") {
  nlohmann::json claim = {{"id", "example"}, {"statement", "a statement"}, {"quantifier", quantifier}};
  claim["smallest_counterexample"] = nlohmann::json::parse(cx);
  return claim;
}

std::vector<Vertex> vertices_of(const Frame& f) {
  std::vector<Vertex> at;
  for (const RobotPlace& r : f.robots) at.push_back(r.on_edge ? Vertex(1000 + r.edge) : r.vertex);
  return at;
}

// The README's lasso: one robot on the star with two leaves under
// erase-finished:inf; the adversary clears the marks so that it goes round
// for ever (the report of `mrdfs verify star:n=2 --robots 1 --variant
// erase-finished:inf`).
constexpr const char* kEraseLasso = R"({"instance": "star:n=2", "robots": 1, "variant": "erase-finished:inf",
  "time": 9, "explanation": "it repeats its loop forever", "graph": {"vertices": 3, "edges": [[0, 1], [0, 2]], "root": 0},
  "joint_moves": [[0], [0], [1], [0], [0], [0], [1], [0], [0]],
  "erasures": [null, null, null, null, 0, 1, 2, 0, 3], "loop_start": 5})";

TEST(Frames, AnErasureLassoLoopsBackToItsMarkerAndBreaksNowhere) {
  const Animation a = animate_counterexample(claim_of(kEraseLasso, "existential"));
  const std::vector<Frame>& f = a.execution.frames;
  EXPECT_TRUE(a.witness) << "erasure-nontermination's lasso confirms a prediction";
  ASSERT_EQ(f.size(), 14u) << "9 step lines and 5 erasures";
  ASSERT_TRUE(a.execution.loop_from.has_value());
  EXPECT_EQ(*a.execution.loop_from, 6u) << "5 step lines and 1 erasure before the marker";
  EXPECT_FALSE(a.execution.break_frame.has_value());
  for (const Frame& frame : f) EXPECT_TRUE(frame.breaks.empty());
  // The erasures are frames of their own, between the steps, the robot standing still.
  EXPECT_EQ(f[4].kind, "erase");
  EXPECT_EQ(f[4].label, "step 3 \u00b7 erase");
  EXPECT_EQ(f[4].event, "the adversary clears the finished mark of port 0 at 0 (edge 0-1)");
  EXPECT_FALSE(f[4].time.has_value()) << "erase-finished has no clock";
  EXPECT_TRUE(f[3].devices[0].exits[0].finished);
  EXPECT_FALSE(f[4].devices[0].exits[0].finished);
  EXPECT_EQ(f[5].label, "step 4");
  // The last frame's world is the marker's: the loop repeats for ever.
  EXPECT_EQ(vertices_of(f.back()), vertices_of(f[5]));
  for (std::size_t v = 0; v < 3; ++v)
    for (std::size_t p = 0; p < f[5].devices[v].exits.size(); ++p) {
      EXPECT_EQ(f.back().devices[v].exits[p].finished, f[5].devices[v].exits[p].finished);
      EXPECT_EQ(f.back().devices[v].exits[p].departures, f[5].devices[v].exits[p].departures);
    }
  const nlohmann::json j = animation_json(a);
  EXPECT_EQ(j["loop_from"], 6);
  EXPECT_TRUE(j["break_frame"].is_null());
  EXPECT_EQ(j["witness"], true);
}

TEST(Frames, AsyncEventsAreOneFrameEachWithRobotsOnTheirEdges) {
  const Animation a = animate_counterexample(claim_of(R"({"instance": "path:n=1", "robots": 2,
    "variant": "async+crash:1", "time": 6, "explanation": "e", "graph": {"vertices": 2, "edges": [[0, 1]], "root": 0},
    "joint_moves": [], "events": [{"kind": "choose", "robot": 0, "port": 0}, {"kind": "crash", "robot": 1},
      {"kind": "arrive", "robot": 0}, {"kind": "choose", "robot": 0, "port": 0}, {"kind": "arrive", "robot": 0},
      {"kind": "choose", "robot": 0, "port": null}]})"));
  const std::vector<Frame>& f = a.execution.frames;
  ASSERT_EQ(f.size(), 7u) << "the start and six events";
  EXPECT_EQ(f[0].kind, "start");
  EXPECT_EQ(f[0].event, "all 2 robots stand at the root 0, ready to choose");
  EXPECT_EQ(f[1].label, "event 1");
  EXPECT_EQ(f[1].event, "r0 chooses port 0 at 0 and sets out towards 1 (edge 0-1)");
  EXPECT_TRUE(f[1].robots[0].on_edge);
  EXPECT_EQ(f[1].robots[0].status, RobotPlace::Status::travelling);
  EXPECT_EQ(f[1].robots[0].from, 0u);
  EXPECT_EQ(f[1].robots[0].to, 1u);
  EXPECT_EQ(f[2].kind, "crash");
  EXPECT_EQ(f[2].robots[1].status, RobotPlace::Status::crashed);
  EXPECT_FALSE(f[2].robots[1].on_edge) << "it crashed standing at the root";
  EXPECT_EQ(f[2].event, "r1 crashes at 0: it stops there forever");
  EXPECT_EQ(f[3].event, "r0 arrives at 1 from 0 (first visit)");
  EXPECT_EQ(f[3].robots[0].vertex, 1u);
  EXPECT_EQ(f[3].robots[0].arrived->arrival, "first visit");
  EXPECT_EQ(f[5].robots[0].arrived->arrival, "return");
  EXPECT_EQ(f[6].event, "r0 chooses at the root 0: no edge is eligible, it terminates");
  EXPECT_EQ(f[6].robots[0].status, RobotPlace::Status::terminated);
  EXPECT_FALSE(f[6].time.has_value());
  EXPECT_EQ(*a.execution.break_frame, 6u) << "no clock: the run's end";
  EXPECT_EQ(f[6].breaks, std::vector<std::string>{"example"});
  const nlohmann::json j = animation_json(a);
  EXPECT_EQ(j["frames"][1]["robots"][0],
            (nlohmann::json{{"status", "travelling"}, {"edge", 0}, {"from", 0}, {"to", 1}}));
}

TEST(Frames, ACrashBetweenStepsIsAFrameAndTheRobotStopsWhereItStood) {
  // Two robots on one edge: both go out; robot 0 crashes at the leaf before step 2.
  const Animation a = animate_counterexample(claim_of(R"({"instance": "path:n=1", "robots": 2,
    "variant": "crash:1", "time": 2, "explanation": "e", "graph": {"vertices": 2, "edges": [[0, 1]], "root": 0},
    "joint_moves": [[0, 0], [0, 0], ["crash", null]]})"));
  const std::vector<Frame>& f = a.execution.frames;
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[2].kind, "crash");
  EXPECT_EQ(f[2].label, "t = 1 \u00b7 crash");
  EXPECT_EQ(f[2].event, "r0 crashes at 1: it stops there forever");
  EXPECT_EQ(f[3].robots[0].status, RobotPlace::Status::crashed);
  EXPECT_EQ(f[3].robots[0].vertex, 1u);
  EXPECT_EQ(f[3].robots[1].status, RobotPlace::Status::terminated);
  EXPECT_EQ(*a.execution.break_frame, 3u) << "the step frame of t = 2";
}

TEST(Frames, NarySymmetryDrawsAnExecutionOfTheLeastTimeBesideTheLargest) {
  const findings::Report r = findings::test::read_report(findings::test::docs("findings/verify.json"));
  for (const nlohmann::json& c : r.json["claims"]) {
    if (c["id"] != "nary-symmetry") continue;
    const Animation a = animate_counterexample(c);
    ASSERT_TRUE(a.compare.has_value());
    EXPECT_EQ(a.execution.frames.back().time, 26u);
    EXPECT_EQ(a.compare->frames.back().time, 24u);
    EXPECT_EQ(a.compare->caption, "an execution of the least exploration time, t_c = 24");
    EXPECT_FALSE(a.compare->break_frame.has_value());
    for (const RobotPlace& robot : a.compare->frames.back().robots)
      EXPECT_EQ(robot.status, RobotPlace::Status::terminated);
    EXPECT_EQ(animation_json(a)["compare"]["frames"].size(), 25u);
    return;
  }
  FAIL() << "docs/findings/verify.json has no nary-symmetry";
}

}  // namespace
}  // namespace mrdfs::html
