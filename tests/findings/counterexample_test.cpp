// A report's counterexample as a trace, replayed (findings/counterexample.hpp):
// the worlds it goes through, the graph it records or its spec names, the
// faults, events and loops of the readings beyond the synchronous model, and
// counterexamples that do not replay.
#include <functional>
#include <gtest/gtest.h>

#include "mrdfs/findings/counterexample.hpp"
#include "mrdfs/model/errors.hpp"
#include "reports.hpp"

namespace mrdfs::findings {
namespace {

// Returns the vertex of each robot after each step line of the counterexample's trace, replayed.
std::vector<std::vector<Vertex>> positions(const CounterexampleTrace& t) {
  std::vector<std::vector<Vertex>> out;
  replay_counterexample(t, [&](const StepRecord&, const std::uint8_t* w) {
    std::vector<Vertex>& at = out.emplace_back();
    for (std::size_t i = 0; i < t.model.robots(); ++i) at.push_back(t.model.layout().vertex(w, i));
  });
  return out;
}

TEST(Counterexample, TheStarIsExploredOutAndBackTwice) {
  const CounterexampleTrace t = counterexample_trace(test::star_counterexample(), "lemma3-statement");
  // port 0 leads to 1, port 1 to 2
  EXPECT_EQ(positions(t), (std::vector<std::vector<Vertex>>{{0}, {1}, {0}, {2}, {0}}));
  const Replay replay = replay_counterexample(t);
  EXPECT_TRUE(replay.complete);
  EXPECT_EQ(t.model.exploration_time(replay.last.data()), 4u);
  EXPECT_EQ(edges_text(t.model.graph()), "3 vertices, root 0, edges 0-1, 0-2");
  // The trace is the one --counterexamples writes: five step lines and the end line.
  EXPECT_EQ(t.trace.steps.size(), 5u);
  ASSERT_TRUE(t.trace.end.has_value());
  EXPECT_EQ(t.trace.end->finish_times, std::vector<std::uint32_t>{4});
  EXPECT_NE(t.text.find("{\"moves\":[1],\"t\":2}\n"), std::string::npos) << t.text;
}

TEST(Counterexample, TheRecordedGraphIsUsedBeforeTheSpec) {
  nlohmann::json cx = test::star_counterexample();
  // The same star with its edges listed the other way round: port 0 of the root now leads to 2.
  cx["graph"] = nlohmann::json::parse(R"({"vertices": 3, "edges": [[0, 2], [0, 1]], "root": 0})");
  EXPECT_EQ(positions(counterexample_trace(cx, "lemma3-statement"))[1], std::vector<Vertex>{2});
  cx["graph"]["edges"] = nlohmann::json::parse("[[0, 2], [0]]");
  EXPECT_THROW(counterexample_graph(cx, "report.json"), InputError);
}

TEST(Counterexample, AJointMoveTheModelForbidsNamesTheStepAndTheRule) {
  nlohmann::json cx = test::star_counterexample();
  cx["joint_moves"][2] = nlohmann::json::array({0});  // back to 1, whose edge is finished now
  try {
    counterexample_trace(cx, "lemma3-statement");
    FAIL() << "a forbidden joint move replayed";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("counterexample of lemma3-statement on trees:e=2,index=1: line 4 of its trace"),
              std::string::npos) << what;
    EXPECT_NE(what.find("robot 0 at vertex 0 at t = 2 took port 0, which is not eligible"), std::string::npos) << what;
  }
  for (const char* bad : {R"({"variant": "bogus"})", R"({"joint_moves": [[0], [0, 1]]})", R"({"joint_moves": [["x"]]})",
                          R"({"erasures": [null]})", R"({"loop_start": 9})", R"({"time": -1})"}) {
    cx = test::star_counterexample();
    cx.update(nlohmann::json::parse(bad));
    EXPECT_THROW(counterexample_trace(cx, "lemma3-statement"), InputError) << bad;
  }
}

// The counterexamples of the readings beyond the synchronous model, as a
// report of `mrdfs verify` holds them: an erasure lasso (the README's) and
// an async run with a crash.
TEST(Counterexample, ErasuresAndALoopBecomeTheTracesLinesAndTheLoopCloses) {
  const nlohmann::json cx = nlohmann::json::parse(R"({"instance": "star:n=2", "robots": 1,
    "variant": "erase-finished:inf", "time": 9, "explanation": "never terminates",
    "graph": {"vertices": 3, "edges": [[0, 1], [0, 2]], "root": 0},
    "joint_moves": [[0], [0], [1], [0], [0], [0], [1], [0], [0]],
    "erasures": [null, null, null, null, 0, 1, 2, 0, 3], "loop_start": 5})");
  const CounterexampleTrace t = counterexample_trace(cx, "termination");
  EXPECT_EQ(t.trace.version, 2);
  EXPECT_EQ(t.trace.steps.size(), 9u);
  EXPECT_EQ(t.trace.events.size(), 5u);
  ASSERT_TRUE(t.trace.loop.has_value());
  EXPECT_EQ(t.trace.loop->steps, 5u);
  EXPECT_EQ(t.trace.loop->events, 1u);
  EXPECT_FALSE(t.trace.end.has_value()) << "a lasso never ends";
  EXPECT_TRUE(replay_counterexample(t).lasso);
  // The loop must close: without its last erasure the world differs at its end.
  nlohmann::json open = cx;
  open["erasures"][8] = nullptr;
  EXPECT_THROW(counterexample_trace(open, "termination"), InputError);
}

TEST(Counterexample, AsyncEventsBecomeEventLinesWithTheirWork) {
  const nlohmann::json cx = nlohmann::json::parse(R"({"instance": "path:n=1", "robots": 2,
    "variant": "async+crash:1", "time": 5, "explanation": "e",
    "graph": {"vertices": 2, "edges": [[0, 1]], "root": 0}, "joint_moves": [],
    "events": [{"kind": "choose", "robot": 0, "port": 0}, {"kind": "crash", "robot": 1},
               {"kind": "arrive", "robot": 0}, {"kind": "choose", "robot": 0, "port": 0},
               {"kind": "arrive", "robot": 0}, {"kind": "choose", "robot": 0, "port": null}]})");
  const CounterexampleTrace t = counterexample_trace(cx, "x");
  EXPECT_EQ(t.trace.events.size(), 6u);
  ASSERT_TRUE(t.trace.end.has_value());
  EXPECT_EQ(t.trace.end->work, (std::vector<std::uint64_t>{2, 0}));
  EXPECT_TRUE(replay_counterexample(t).complete);
  nlohmann::json bad = cx;
  bad["events"][2]["robot"] = 1;  // the crashed robot cannot arrive
  try {
    counterexample_trace(bad, "x");
    FAIL() << "an impossible event replayed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 4 of its trace: robot 1 cannot arrive now: it has crashed"),
              std::string::npos) << e.what();
  }
}

// Replays every smallest counterexample of the committed report `report`
// (under docs/), expecting each to reach its time; calls `also` with each
// claim's id, trace and replay; returns how many were replayed.
std::size_t replay_every_counterexample(
    const std::string& report,
    const std::function<void(const std::string&, const CounterexampleTrace&, const Replay&)>& also = {}) {
  const Report r = test::read_report(test::docs(report));
  std::size_t replayed = 0;
  for (const nlohmann::json& c : r.json["claims"]) {
    const nlohmann::json& cx = c["smallest_counterexample"];
    if (cx.is_null()) continue;
    const CounterexampleTrace t = counterexample_trace(cx, c["id"]);
    const Replay x = replay_counterexample(t);
    EXPECT_EQ(t.model.layout().time(x.last.data()), cx["time"].get<std::uint32_t>()) << c["id"];
    ++replayed;
    if (also) also(c["id"].get<std::string>(), t, x);
  }
  return replayed;
}

TEST(Counterexample, EveryCommittedFindingReplaysToItsTime) {
  const std::size_t replayed = replay_every_counterexample(
      "findings/verify.json", [](const std::string& id, const CounterexampleTrace& t, const Replay& x) {
        if (id != "lemma2") return;
        // "the robots finish at different times: robot 0 at 10, robot 1 at 12"
        EXPECT_EQ(t.model.layout().finish_time(x.last.data(), 0), 10u);
        EXPECT_EQ(t.model.layout().finish_time(x.last.data(), 1), 12u);
      });
  EXPECT_EQ(replayed, 4u);  // lemma2, lemma3-statement, remark2, nary-symmetry
}

TEST(Counterexample, DurationsCounterexamplesReplayWithTheirTravelMarks) {
  // docs/findings/durations.json: under durations:D a robot on its way has
  // "travel" in the joint move; every counterexample replays to its time.
  EXPECT_EQ(replay_every_counterexample("findings/durations.json"), 23u);
  // theorem3-scaled on the root with two leaves, k = 2, durations:2: t_c = 7.
  const nlohmann::json cx = nlohmann::json::parse(R"({"instance": "trees:e=2,index=1", "family": "trees", "size": 2,
    "robots": 2, "variant": "durations:2", "time": 7,
    "joint_moves": [[0, 1], ["travel", 0], [0, "travel"], ["travel", 0], [null, "travel"], [null, 0],
                    [null, "travel"], [null, null]]})");
  const CounterexampleTrace t = counterexample_trace(cx, "theorem3-scaled");
  const Replay x = replay_counterexample(t);
  EXPECT_EQ(t.model.layout().time(x.last.data()), 7u);
  EXPECT_EQ(t.model.layout().finish_time(x.last.data(), 0), 4u);
  // Without the reading, "travel" is named as the error.
  nlohmann::json sync = cx;
  sync["variant"] = "canonical";
  EXPECT_THROW(counterexample_trace(sync, "theorem3-scaled"), InputError);
}

TEST(Counterexample, TheDrawingIsTheLastWorldTitledWithTheClaim) {
  const std::string dot = counterexample_dot(test::star_counterexample(), "lemma3-statement");
  EXPECT_EQ(dot.rfind("graph mrdfs {", 0), 0u);
  EXPECT_NE(dot.find("lemma3-statement fails on trees:e=2,index=1, k = 1, canonical, t = 4"), std::string::npos);
  EXPECT_NE(dot.find("r0*"), std::string::npos) << "the robot has terminated at the root";
}

}  // namespace
}  // namespace mrdfs::findings
