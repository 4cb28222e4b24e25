// Trace format v2 (issue 12, item 4): events, faults between synchronous
// steps, lassos. Every seeded random run of the model, written as a v2 trace
// and read back, replays to the world the model reached with the work it did;
// an event changed to one the model refuses departs exactly where check_event
// refuses it, naming the line and the robot; faults between steps replay as
// the successor enumerator made them; the search's lassos close, and a loop
// cut short does not; live certification under async tries exactly the event
// orders there are.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <random>
#include <sstream>

#include "../checker/instances.hpp"
#include "mrdfs/certify/certify.hpp"
#include "mrdfs/certify/counterexample_trace.hpp"
#include "mrdfs/certify/live.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/events.hpp"
#include "mrdfs/model/simulate.hpp"
#include "mrdfs/model/successors.hpp"
#include "mrdfs/properties/registry.hpp"

namespace mrdfs {
namespace {

using ::testing::HasSubstr;

Rules reading(const char* name) { return *parse_variant(name); }

Trace read_text(const std::string& text) {
  std::istringstream in(text);
  return read_trace(in, "t.jsonl");
}

std::vector<Graph> instances() {
  std::vector<Graph> out;
  for (std::size_t n = 2; n <= 4; ++n)
    for (const Graph& g : test::all_labelled_trees(n)) out.push_back(g);
  for (const Graph& g : test::all_connected_graphs(4))
    if (!g.is_tree()) out.push_back(g);
  return out;
}

// A seeded random asynchronous run, as events and the worlds after each.
struct RandomRun {
  std::vector<Event> events;
  std::vector<World> worlds;
  EventRunSummary summary;
};

RandomRun random_run(const Model& model, std::uint64_t seed) {
  RandomRun run;
  std::mt19937_64 rng(seed);
  World last;
  run.summary = run_events(model, &rng, 100000, last, [&](const Event& e, const std::uint8_t*, const std::uint8_t* after) {
    run.events.push_back(e);
    run.worlds.emplace_back(after, after + model.layout().bytes);
  });
  return run;
}

std::string trace_text(const Model& model, const std::vector<Event>& events, bool end,
                       const std::vector<std::uint64_t>& work) {
  std::ostringstream out;
  write_trace_header(out, TraceHeader{model.graph(), model.robots(), model.rules(), "test"});
  for (const Event& e : events) write_trace_event(out, e);
  if (end) write_trace_work_end(out, work);
  return out.str();
}

TEST(TraceV2, RandomAsyncRunsReplayToTheModelsWorldAndWork) {
  std::size_t runs = 0;
  for (const Graph& g : instances())
    for (std::size_t k = 1; k <= 3; ++k)
      for (const char* name : {"async", "async+crash:1", "async+erase-finished:1", "literal-bounce+async"}) {
        if (reading(name).crash >= k) continue;
        const Model model(g, k, reading(name));
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
          RandomRun run = random_run(model, seed);
          ASSERT_TRUE(run.summary.complete) << test::describe(g, k, model.rules());
          Trace trace = read_text(trace_text(model, run.events, true, run.summary.work));
          EXPECT_EQ(trace.version, 2);
          ASSERT_EQ(trace.events.size(), run.events.size());
          TraceCertificate c = certify_trace(model, trace);
          ASSERT_TRUE(c.conforms) << test::describe(g, k, model.rules()) << " seed " << seed << ": "
                                  << (c.departure ? c.departure->message : "");
          EXPECT_TRUE(c.complete);
          EXPECT_EQ(c.events_checked, run.events.size());
          EXPECT_EQ(c.last, run.worlds.back());
          ++runs;
        }
      }
  EXPECT_GT(runs, 500u);
}

// At each event of a run, every other event (each robot's choose with each
// port or terminate, its arrival, its crash, each erasure) is put in its
// place: the trace departs at that line iff check_event refuses it there,
// and otherwise replays that far.
TEST(TraceV2, AChangedEventDepartsExactlyWhereTheModelRefusesIt) {
  std::size_t refused = 0, allowed = 0;
  for (const Graph& g : instances())
    for (std::size_t k = 1; k <= 2; ++k) {
      const Model model(g, k, reading(k == 2 ? "async+crash:1" : "async+erase-finished:1"));
      RandomRun run = random_run(model, 7);
      World world = model.genesis();
      for (std::size_t at = 0; at < run.events.size(); at += 3) {
        if (at > 0) world = run.worlds[at - 1];
        std::vector<Event> candidates;
        for (std::size_t i = 0; i < k; ++i) {
          const RobotId r = static_cast<RobotId>(i);
          for (Port p = 0; p < 4; ++p) candidates.push_back(Event{EventKind::choose, r, p, 0});
          candidates.push_back(Event{EventKind::choose, r, kNoPort, 0});
          candidates.push_back(Event{EventKind::arrive, r, kNoPort, 0});
          candidates.push_back(Event{EventKind::crash, r, kNoPort, 0});
        }
        for (Vertex v = 0; v < g.vertex_count(); ++v)
          for (Port p = 0; p < g.degree(v); ++p) candidates.push_back(Event{EventKind::erase, 0, p, v});
        for (const Event& e : candidates) {
          std::vector<Event> changed(run.events.begin(), run.events.begin() + static_cast<std::ptrdiff_t>(at));
          changed.push_back(e);
          TraceCertificate c = certify_trace(model, read_text(trace_text(model, changed, false, {})));
          const std::optional<std::string> refusal = check_event(model, world.data(), e);
          const std::string where = test::describe(g, k, model.rules()) + " event " + std::to_string(at) + " " +
                                    event_kind_name(e.kind) + " robot " + std::to_string(e.robot);
          if (refusal) {
            ++refused;
            ASSERT_FALSE(c.conforms) << where;
            EXPECT_EQ(c.departure_line, at + 2) << where;  // the header is line 1
            // The model's sentence, with the place named by the event's index:
            // there is no clock under async (issue 20, defect 4: it said "at t = 0").
            std::string expected = *refusal;
            if (const std::size_t t = expected.find(" at t = 0 "); t != std::string::npos)
              expected.replace(t, 10, " at event " + std::to_string(at) + " ");
            EXPECT_EQ(c.departure->message, expected) << where;
            EXPECT_EQ(c.departure->time, at) << where;
            if (e.kind != EventKind::erase) {
              EXPECT_EQ(c.departure->robot, e.robot) << where;
            }
            EXPECT_FALSE(c.departure->rule.empty()) << where;
          } else {
            ++allowed;
            ASSERT_TRUE(c.conforms) << where << ": " << c.departure->message;
            World expected = world;
            apply_event(model, expected.data(), e);
            EXPECT_EQ(c.last, expected) << where;
          }
        }
      }
    }
  EXPECT_GT(refused, 1000u);
  EXPECT_GT(allowed, 100u);
}

TEST(TraceV2, EventsForRobotsThatCannotActAreBadInputNamingLineRobotAndRule) {
  const std::string header =
      R"({"format": "mrdfs-trace", "version": 2, "graph": {"vertices": 3, "edges": [[0, 1], [1, 2]]}, "robots": 2, "rules": {"variant": "async+crash:1"}})"
      "\n";
  const Model model(test::path(2), 2, reading("async+crash:1"));
  struct Case {
    std::string lines;
    std::size_t line;
    std::string robot, rule;
  };
  const Case cases[] = {
      {R"({"kind": "choose", "robot": 0, "port": 0})" "\n" R"({"kind": "choose", "robot": 0, "port": 0})", 3,
       "robot 0 cannot choose now: it is travelling", "a robot chooses only when it is ready"},
      {R"({"kind": "arrive", "robot": 1})", 2, "robot 1 cannot arrive now: it is ready at vertex 0",
       "a robot arrives only while it is travelling"},
      {R"({"kind": "crash", "robot": 0})" "\n" R"({"kind": "crash", "robot": 1})", 3,
       "robot 1 cannot crash: crash:1 allows 1 crashes and 1 have happened", "at most 1 robots crash"},
      {R"({"kind": "crash", "robot": 0})" "\n" R"({"kind": "choose", "robot": 0, "port": 0})", 3,
       "robot 0 cannot choose now: it has crashed", "a robot chooses only when it is ready"},
      {R"({"kind": "erase", "vertex": 0, "port": 0})", 2, "no erasure is possible here",
       "only an erase-finished:m reading"},
      {R"({"kind": "choose", "robot": 1, "port": null})", 2, "robot 1 at vertex 0", "takes an eligible edge"},
  };
  for (const Case& c : cases) {
    Trace trace = read_text(header + c.lines + "\n");
    try {
      replay_trace(model, trace, "t.jsonl");
      ADD_FAILURE() << c.lines << " replays";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("t.jsonl:" + std::to_string(c.line) + ": ")) << c.lines;
      EXPECT_THAT(e.what(), HasSubstr(c.robot)) << c.lines;
      EXPECT_THAT(e.what(), HasSubstr(c.rule)) << c.lines;
    }
  }
}

TEST(TraceV2, MalformedEventLinesAreReadErrors) {
  const std::string header =
      R"({"format": "mrdfs-trace", "version": 2, "graph": {"vertices": 2, "edges": [[0, 1]]}, "robots": 1, "rules": {"variant": "async"}})"
      "\n";
  const std::pair<std::string, std::string> cases[] = {
      {R"({"kind": "fly", "robot": 0})", "\"kind\" must be choose, arrive, crash or erase"},
      {R"({"kind": "choose", "robot": 1, "port": 0})", "\"robot\" must be at most 0"},
      {R"({"kind": "choose", "robot": 0})", "missing \"port\""},
      {R"({"kind": "arrive", "robot": 0, "port": 0})", "an arrive event takes no port"},
      {R"({"kind": "erase", "robot": 0, "vertex": 0, "port": 0})", "names no robot"},
      {R"({"t": 0, "moves": [0]})", "step lines (\"t\") are for the synchronous readings"},
      {R"({"loop": true})", "the loop after the marker is empty"},
      {R"({"loop": 1})", "the loop marker is {\"loop\": true}"},
      {R"({"kind": "choose", "robot": 0, "port": 0})" "\n" R"({"end": {"exploration_time": 2, "finish_times": [2]}})",
       "missing \"work\""},
  };
  for (const auto& [line, fragment] : cases)
    EXPECT_THAT([&] { read_text(header + line + "\n"); }, ::testing::ThrowsMessage<InputError>(HasSubstr(fragment)))
        << line;
  // Version 1 has no events, and an async reading needs version 2.
  EXPECT_THAT([] { read_text(R"({"format": "mrdfs-trace", "version": 1, "graph": {"vertices": 2, "edges": [[0, 1]]}, "robots": 1})"
                             "\n" R"({"kind": "crash", "robot": 0})" "\n"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("need \"version\": 2")));
  EXPECT_THAT([] { read_text(R"({"format": "mrdfs-trace", "version": 1, "graph": {"vertices": 2, "edges": [[0, 1]]}, "robots": 1, "rules": {"variant": "async"}})"
                             "\n"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("needs \"version\": 2")));
  // A timed reading has no lasso.
  EXPECT_THAT([] { read_text(R"({"format": "mrdfs-trace", "version": 2, "graph": {"vertices": 2, "edges": [[0, 1]]}, "robots": 2, "rules": {"variant": "crash:1"}})"
                             "\n" R"({"loop": true})" "\n"); },
              ::testing::ThrowsMessage<InputError>(HasSubstr("a lasso needs a reading without a clock")));
}

// Synchronous runs with faults, written as simulate writes them (the faults
// before a step come before its line), replay to the world run_policy reached.
TEST(TraceV2, SynchronousFaultsBetweenStepsReplayAsTheModelMadeThem) {
  std::size_t faults = 0;
  const std::vector<const checker::Property*> sync_in_async =
      properties::properties_of(properties::parse_claims("sync-in-async"));
  for (const Graph& g : instances())
    for (std::size_t k = 2; k <= 3; ++k)
      for (const char* name : {"crash:1", "crash:2", "erase-finished:1", "crash:1+erase-finished:2"}) {
        if (reading(name).crash >= k) continue;
        const Model model(g, k, reading(name));
        for (std::uint64_t seed = 1; seed <= 6; ++seed) {
          auto policy = make_policy("random", seed);
          std::mt19937_64 rng(seed * 977);
          std::ostringstream out;
          write_trace_header(out, TraceHeader{g, k, model.rules(), "test"});
          std::uint32_t t = 0;
          World last;
          RunSummary s = run_policy(model, *policy, 1000, last, [&](const StepRecord& record, const std::uint8_t* w) {
            for (RobotId r : record.crashed) write_trace_event(out, Event{EventKind::crash, r, kNoPort, 0});
            if (record.erased_slot != kNoSlot) write_trace_event(out, erasure_of_slot(g, record.erased_slot));
            faults += record.crashed.size() + (record.erased_slot != kNoSlot);
            TraceStep step{t++, {}, record.choices};
            for (std::size_t i = 0; i < k; ++i)
              step.moves.push_back(model.layout().status(w, i) == RobotStatus::active ? model.layout().next_port(w, i)
                                                                                      : kNoPort);
            write_trace_step(out, step);
          }, &rng);
          TraceCertificate c = certify_trace(model, read_text(out.str()), sync_in_async);
          const std::string at = test::describe(g, k, model.rules()) + " seed " + std::to_string(seed);
          ASSERT_TRUE(c.conforms) << at << ": " << (c.departure ? c.departure->message : "") << "\n" << out.str();
          EXPECT_EQ(c.complete, s.complete) << at;
          EXPECT_EQ(c.last, last) << at;
          // A step after faults is an async run from the world before the faults (the claim
          // once saw the world after them and failed on every crash: "async allows no crash there").
          ASSERT_EQ(c.claims.size(), 1u);
          EXPECT_NE(c.claims[0].verdict, checker::Verdict::fails) << at << ": " << c.claims[0].explanation;
        }
      }
  EXPECT_GT(faults, 100u);
}

TEST(TraceV2, TwoErasuresBeforeOneStepDepart) {
  const Graph cherry = Graph::from_edges(3, {{0, 1}, {0, 2}});
  const Model model(cherry, 1, reading("erase-finished:inf"));
  // t = 0 out to 1; t = 1 back; t = 2 at root (0-1 finished at 1 and at 0).
  const std::string text =
      R"({"format": "mrdfs-trace", "version": 2, "graph": {"vertices": 3, "edges": [[0, 1], [0, 2]]}, "robots": 1, "rules": {"variant": "erase-finished:inf"}})"
      "\n" R"({"t": 0, "moves": [0]})" "\n" R"({"t": 1, "moves": [0]})" "\n" R"({"t": 2, "moves": [1]})"
      "\n" R"({"kind": "erase", "vertex": 0, "port": 0})" "\n" R"({"kind": "erase", "vertex": 1, "port": 0})" "\n";
  TraceCertificate c = certify_trace(model, read_text(text));
  ASSERT_FALSE(c.conforms);
  EXPECT_EQ(c.departure_line, 6u);
  EXPECT_THAT(c.departure->message, HasSubstr("at most one erasure per point"));
}

// The search's lassos (erase-finished:inf: async on the single edge,
// synchronous on a root with two leaves; docs/claims.md) written as traces
// close their loop; without the loop's last line they do not.
TEST(TraceV2, TheSearchsLassosCloseAndALoopCutShortDoesNot) {
  const checker::Property* termination = &properties::find_claim("termination")->property();
  const checker::Property* props[] = {termination};
  const Graph cherry = Graph::from_edges(3, {{0, 1}, {0, 2}});
  const std::pair<Graph, const char*> cases[] = {{test::path(2), "async+erase-finished:inf"},
                                                 {cherry, "erase-finished:inf"}};
  for (const auto& [g, name] : cases) {
    const Model model(g, 1, reading(name));
    checker::SearchResult r = checker::search(model, props);
    ASSERT_EQ(r.properties[0].verdict, checker::Verdict::fails) << name << " " << r.stopped_by;
    const checker::Counterexample& cx = *r.properties[0].counterexample;
    ASSERT_TRUE(cx.loop_start) << name;
    std::ostringstream out;
    const World last = write_counterexample_trace(out, model, cx, "test");
    Trace trace = read_text(out.str());
    ASSERT_TRUE(trace.loop) << name;
    EXPECT_FALSE(trace.end) << name;
    TraceCertificate c = certify_trace(model, trace);
    ASSERT_TRUE(c.conforms) << name << ": " << (c.departure ? c.departure->message : "") << "\n" << out.str();
    EXPECT_TRUE(c.lasso) << name;
    EXPECT_FALSE(c.complete) << name;
    EXPECT_EQ(c.last, last) << name;
    // Cut the loop's last line: the world at its end is not the one it began in.
    std::string text = out.str();
    text.erase(text.rfind('\n', text.size() - 2) + 1);
    c = certify_trace(model, read_text(text));
    ASSERT_FALSE(c.conforms) << name;
    EXPECT_EQ(c.departure_line, trace.loop->line) << name;
    EXPECT_THAT(c.departure->message, HasSubstr("does not return to the world where it began")) << name;
  }
}

// A counterexample as the search records a synchronous run with faults
// (kCrashed in the joint move of the step a robot crashes before; the erased
// slot per joint move), written by write_counterexample_trace, replays to the
// run's world.
TEST(TraceV2, CounterexamplesWithFaultsAreWrittenAsReplayableTraces) {
  std::size_t crashes = 0, erasures = 0;
  for (const Graph& g : instances())
    for (std::size_t k = 2; k <= 3; ++k)
      for (const char* name : {"crash:1", "crash:2", "erase-finished:1", "crash:1+erase-finished:2"}) {
        const Rules rules = reading(name);
        if (rules.crash >= k) continue;
        const Model model(g, k, rules);
        for (std::uint64_t seed = 1; seed <= 6; ++seed) {
          auto policy = make_policy("random", seed);
          std::mt19937_64 rng(seed * 31);
          checker::Counterexample cx;
          World last;
          run_policy(model, *policy, 1000, last, [&](const StepRecord& record, const std::uint8_t* w) {
            std::vector<Port> move(k);
            for (std::size_t i = 0; i < k; ++i)
              move[i] = model.layout().status(w, i) == RobotStatus::active ? model.layout().next_port(w, i) : kNoPort;
            for (RobotId r : record.crashed) move[r] = kCrashed;
            cx.joint_moves.push_back(move);
            if (rules.erase_finished) cx.erasures.push_back(record.erased_slot);
            crashes += record.crashed.size();
            erasures += record.erased_slot != kNoSlot;
          }, &rng);
          std::ostringstream out;
          const World written = write_counterexample_trace(out, model, cx, "test");
          const std::string at = test::describe(g, k, rules) + " seed " + std::to_string(seed);
          EXPECT_EQ(written, last) << at;
          Trace trace = read_text(out.str());
          TraceCertificate c = certify_trace(model, trace);
          ASSERT_TRUE(c.conforms) << at << ": " << (c.departure ? c.departure->message : "") << "\n" << out.str();
          EXPECT_TRUE(c.complete) << at;
          ASSERT_TRUE(trace.end) << at;
          EXPECT_EQ(trace.steps.size(), cx.joint_moves.size()) << at;
          EXPECT_EQ(c.last, last) << at;
        }
      }
  EXPECT_GT(crashes, 50u);
  EXPECT_GT(erasures, 50u);
}

// The number of event orders of the reference robots (ties to the lowest
// port): leaves of the tree of schedulable events, counted until `limit`.
std::uint64_t event_orders(const Model& m, const World& w, std::uint64_t limit) {
  const WorldLayout& L = m.layout();
  std::uint64_t leaves = 0;
  bool any = false;
  for (std::size_t i = 0; i < L.robots; ++i) {
    const RobotId r = static_cast<RobotId>(i);
    const RobotStatus s = L.status(w.data(), i);
    if (s != RobotStatus::ready && s != RobotStatus::active) continue;
    any = true;
    Event e{s == RobotStatus::ready ? EventKind::choose : EventKind::arrive, r, kNoPort, 0};
    if (s == RobotStatus::ready) {
      Port allowed[256];
      const std::size_t n = allowed_ports(m, w.data(), r, allowed);
      e.port = *std::min_element(allowed, allowed + n);
    }
    World next = w;
    apply_event(m, next.data(), e);
    leaves += event_orders(m, next, limit);
    if (leaves > limit) return leaves;
  }
  return any ? leaves : 1;
}

// The options of a check: at most `max_runs` runs, the orders and the seed.
LiveOptions runs_of(std::uint64_t max_runs, OrderSearch orders = OrderSearch::all, std::uint64_t seed = 1) {
  LiveOptions options;
  options.max_runs = max_runs;
  options.orders = orders;
  options.seed = seed;
  return options;
}

// Without reduction, live async tries every interleaving: as many runs as the
// model has event orders.
TEST(TraceV2, LiveAsyncTriesEveryEventOrderOnce) {
  std::size_t checks = 0;
  for (const Graph& g : instances())
    for (std::size_t k = 1; k <= 2; ++k) {
      const Model model(g, k, reading("async"));
      const std::uint64_t expected = event_orders(model, model.genesis(), 3000);
      if (expected > 3000) continue;
      ReferenceImplementation robots;
      LiveResult r = certify_live(model, "x", robots, runs_of(100000, OrderSearch::interleavings));
      ASSERT_TRUE(r.conforms) << test::describe(g, k, model.rules()) << ": "
                              << (r.departure ? r.departure->message : r.failure);
      EXPECT_TRUE(r.exhaustive);
      EXPECT_EQ(r.runs, expected) << test::describe(g, k, model.rules());
      EXPECT_GT(r.events, 0u);
      ++checks;
    }
  EXPECT_GT(checks, 20u);
}

// An implementation that always takes port 0 (never terminates, ignores
// least-used): rejected under async, the first robot to decide blamed.
class PortZero final : public Implementation {
 public:
  std::string name() const override { return "port zero"; }
  void start_run(std::uint64_t, std::size_t, const std::string&) override {}
  Port decide(const Observation&) override { return 0; }
  void end_run(std::uint64_t) override {}
};

TEST(TraceV2, LiveAsyncRejectsAWrongMoveNamingRobotAndRule) {
  const Graph star = Graph::from_edges(4, {{0, 1}, {0, 2}, {0, 3}});
  const Model model(star, 2, reading("async"));
  PortZero robots;
  LiveResult r = certify_live(model, "star", robots, runs_of(1000));
  ASSERT_FALSE(r.conforms);
  ASSERT_TRUE(r.departure);
  EXPECT_EQ(r.run, 1u);
  // Run 1 interleaves the robots (the one with fewest events first): robot 0
  // takes port 0, then robot 1, still at the root, takes port 0 again while
  // ports 1 and 2 have no departure.
  EXPECT_EQ(r.departure->robot, 1);
  EXPECT_EQ(r.departure->vertex, 0u);
  EXPECT_EQ(r.departure->time, 1u);
  EXPECT_THAT(r.departure->message, HasSubstr("robot 1 at vertex 0 at event 1 took port 0 with 1 departure"));
  EXPECT_THAT(r.departure->rule, HasSubstr("least-used rule, Algorithm 1 line 13"));
  // With sampled orders, the same implementation is rejected too.
  LiveResult s = certify_live(model, "star", robots, runs_of(10, OrderSearch::sample, 5));
  EXPECT_TRUE(s.departure);
}

}  // namespace
}  // namespace mrdfs
