// Certification you can trust (issue 14): the trace evaluator decides exactly
// what the successor enumerator decides, on every joint move from every
// reachable world of small instances; live certification and the trace of
// the same run blame the same robot, at the same step and vertex, with the
// same device; the referee's world before a step is that world; claims
// evaluated as a trace or a live run goes agree with checker::check_execution
// on the stored execution; and live runs evaluate every claim in scope.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <set>

#include "../checker/instances.hpp"
#include "mrdfs/certify/certify.hpp"
#include "mrdfs/checker/execution.hpp"
#include "mrdfs/certify/live.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/successors.hpp"
#include "mrdfs/properties/registry.hpp"

namespace mrdfs {
namespace {

using ::testing::HasSubstr;

// The instances of these tests: every labelled tree up to 5 vertices and every
// connected graph up to 4 vertices (with a few more edges than a tree).
std::vector<Graph> small_instances() {
  std::vector<Graph> out;
  for (std::size_t n = 1; n <= 5; ++n)
    for (const Graph& g : test::all_labelled_trees(n)) out.push_back(g);
  for (std::size_t n = 3; n <= 4; ++n)
    for (const Graph& g : test::all_connected_graphs(n))
      if (!g.is_tree()) out.push_back(g);
  return out;
}

std::vector<Rules> rule_sets(const Graph& g) {
  std::vector<Rules> out;
  for (const char* name : {"canonical", "interleaved", "literal-bounce", "no-preference", "compact-device",
                           "literal-bounce+interleaved"})
    out.push_back(*parse_variant(name));
  if (g.is_tree()) out.push_back(*parse_variant("canonical", Algorithm::tree));
  return out;
}

// Every joint move of robots at the given worlds' vertices: each active robot
// takes any port of the vertex it arrives at, or terminates; a terminated
// robot stays put (and, once, one that wrongly moves is tried too).
std::vector<std::vector<Port>> candidate_moves(const Model& m, const std::uint8_t* w) {
  const WorldLayout& L = m.layout();
  const Graph& g = m.graph();
  std::vector<std::vector<Port>> options(m.robots());
  for (std::size_t i = 0; i < m.robots(); ++i) {
    if (L.status(w, i) != RobotStatus::active) {
      options[i] = {kNoPort};
      continue;
    }
    Vertex v = L.vertex(w, i);
    if (L.phase(w) == Phase::running) v = g.target(v, L.next_port(w, i)).neighbour;
    options[i].push_back(kNoPort);
    for (Port p = 0; p < g.degree(v); ++p) options[i].push_back(p);
  }
  std::vector<std::vector<Port>> out{{}};
  for (const auto& choices : options) {
    std::vector<std::vector<Port>> next;
    for (const auto& prefix : out)
      for (Port p : choices) {
        next.push_back(prefix);
        next.back().push_back(p);
      }
    out = std::move(next);
  }
  for (std::size_t i = 0; i < m.robots(); ++i)
    if (L.status(w, i) != RobotStatus::active) {
      out.push_back(std::vector<Port>(m.robots(), kNoPort));
      out.back()[i] = 0;
      break;
    }
  return out;
}

TEST(TraceEvaluator, DecidesEveryJointMoveAsTheEnumeratorDoes) {
  std::uint64_t checked = 0, allowed_count = 0;
  for (const Graph& g : small_instances())
    for (const Rules& rules : rule_sets(g))
      for (std::size_t k = 1; k <= 3; ++k) {
        if (k == 3 && g.vertex_count() > 4) continue;
        Model model(g, k, rules);
        SuccessorEnumerator enumerator(model);
        // Depth-first over reachable worlds, with an evaluator that has
        // replayed the path to each (at most 60 worlds per instance).
        struct Node {
          World world;
          TraceEvaluator evaluator;
          std::uint32_t time;
        };
        std::vector<Node> stack;
        stack.push_back({model.genesis(), TraceEvaluator(model), 0});
        std::set<World> seen;
        std::size_t worlds = 0;
        while (!stack.empty() && worlds < 60) {
          Node node = std::move(stack.back());
          stack.pop_back();
          if (model.is_final(node.world.data()) || !seen.insert(node.world).second) continue;
          ++worlds;
          std::map<std::vector<Port>, World> successors;
          enumerator.for_each(node.world.data(), [&](std::span<const Port> move, std::span<const std::uint8_t> s) {
            successors[std::vector<Port>(move.begin(), move.end())] = World(s.begin(), s.end());
          });
          for (const std::vector<Port>& move : candidate_moves(model, node.world.data())) {
            TraceEvaluator evaluator = node.evaluator;
            TraceStep line{node.time, move, std::nullopt, 0};
            std::optional<Departure> departure = evaluator.step(line);
            auto it = successors.find(move);
            ++checked;
            ASSERT_EQ(!departure, it != successors.end())
                << "rules " << rules.variant_name() << ", k = " << k << ", t = " << node.time
                << (departure ? ": " + departure->message : ": accepted");
            if (departure) continue;
            ++allowed_count;
            ASSERT_EQ(World(evaluator.referee().world(), evaluator.referee().world() + model.layout().bytes),
                      it->second);
            // The same step with the announcements the evaluator found recorded conforms too.
            if (!evaluator.referee().record().choices.empty()) {
              TraceEvaluator recorded = node.evaluator;
              ASSERT_FALSE(recorded.step(TraceStep{node.time, move, evaluator.referee().record().choices, 0}));
            }
            stack.push_back({it->second, std::move(evaluator), node.time + 1});
          }
        }
      }
  EXPECT_GT(checked, 100000u);
  EXPECT_GT(allowed_count, 5000u);
}

// The reference robots, with some decisions replaced: a seeded hash of the
// run, time and robot picks which, and what they answer instead.
class Erratic final : public Implementation {
 public:
  explicit Erratic(std::uint64_t seed) : seed_(seed) {}
  std::string name() const override { return "erratic"; }
  void start_run(std::uint64_t run, std::size_t k, const std::string& i) override {
    run_ = run;
    decisions_.clear();
    inner_.start_run(run, k, i);
  }
  void end_run(std::uint64_t r) override { inner_.end_run(r); }
  Port decide(const Observation& o) override {
    Port p = inner_.decide(o);
    std::uint64_t h = (seed_ * 0x9E3779B97F4A7C15ull) ^ (run_ * 0xC2B2AE3D27D4EB4Full) ^ (o.time * 0x165667B19E3779F9ull) ^
                      (o.robot * 0x27D4EB2F165667C5ull);
    h ^= h >> 29;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 32;
    if (h % 7 == 0) {
      const std::size_t choices = o.ports.size() + 1;  // every port, and terminating
      const std::size_t pick = (h >> 8) % choices;
      p = pick == o.ports.size() ? kNoPort : static_cast<Port>(pick);
    }
    decisions_.push_back({o.time, o.robot, p});
    return p;
  }
  struct Decision {
    std::uint32_t time;
    RobotId robot;
    Port port;
  };
  const std::vector<Decision>& decisions() const { return decisions_; }

 private:
  std::uint64_t seed_, run_ = 0;
  ReferenceImplementation inner_;
  std::vector<Decision> decisions_;
};

// Writes the run the decisions describe as a trace with its announcements,
// up to the line of the last decision (whose robot is the culprit): the
// robots are refereed in the order they decided, which gives the choices.
Trace trace_of(const Model& model, const std::vector<Erratic::Decision>& decisions) {
  Trace trace;
  trace.header = {model.graph(), model.robots(), model.rules(), "erratic"};
  Referee referee(model);
  for (std::size_t next = 0; next < decisions.size();) {
    referee.begin_step();
    TraceStep step{decisions[next].time, std::vector<Port>(model.robots(), kNoPort), StepChoices{}, 0};
    for (; next < decisions.size() && decisions[next].time == step.time; ++next) {
      const Erratic::Decision& d = decisions[next];
      referee.turn(d.robot);
      const bool bounce = referee.arrival(d.robot) == Arrival::bounce;
      const Vertex v = model.layout().vertex(referee.world(), d.robot);
      step.moves[d.robot] = d.port;
      if (!bounce || model.rules().interleaved) {
        if (step.choices->empty() || step.choices->back().vertex != v) step.choices->push_back({v, {}, {}});
        step.choices->back().order.push_back(d.robot);
        step.choices->back().ports.push_back(d.port);
      }
      if (referee.take(d.robot, d.port)) {  // the culprit: the trace ends with its line
        EXPECT_EQ(next + 1, decisions.size()) << "only the last decision is refused";
        trace.steps.push_back(std::move(step));
        return trace;
      }
    }
    referee.end_step();
    trace.steps.push_back(std::move(step));
  }
  return trace;
}

TEST(Culprit, LiveAndTheTraceOfTheSameRunBlameTheSameDecision) {
  std::uint64_t compared = 0;
  for (const Graph& g : small_instances()) {
    if (g.vertex_count() < 3) continue;
    for (const char* variant : {"canonical", "interleaved", "literal-bounce"})
      for (std::size_t k = 2; k <= 3; ++k)
        for (std::uint64_t seed = 1; seed <= 3; ++seed) {
          Model model(g, k, *parse_variant(variant));
          Erratic robots(seed);
          LiveOptions options;
          options.max_runs = 30;
          options.orders = OrderSearch::sample;
          options.seed = seed;
          LiveResult live = certify_live(model, "small", robots, options);
          if (!live.departure) continue;
          const Trace trace = trace_of(model, robots.decisions());
          TraceCertificate c = certify_trace(model, trace);
          ASSERT_TRUE(c.departure) << variant << ": the trace of a departing run conforms";
          const Departure& a = *live.departure;
          const Departure& b = *c.departure;
          ASSERT_EQ(std::tie(a.time, a.robot, a.vertex), std::tie(b.time, b.robot, b.vertex)) << variant << ": "
                                                                                               << a.message << " | "
                                                                                               << b.message;
          EXPECT_EQ(a.device, b.device);
          EXPECT_EQ(a.allowed, b.allowed);
          EXPECT_EQ(a.rule, b.rule);
          EXPECT_EQ(a.message, b.message);
          // Replay names the same decision.
          try {
            replay_trace(model, trace, "t");
            ADD_FAILURE() << "replay accepts a departing trace";
          } catch (const InputError& e) {
            EXPECT_THAT(e.what(), HasSubstr(a.message));
          }
          ++compared;
        }
  }
  EXPECT_GT(compared, 300u);
}

TEST(Culprit, WithoutChoicesTheFirstRobotInIncreasingIdIsBlamedAtAVertexNoOrderAllows) {
  // The star with three leaves, k = 3, at t = 0: robots 0 and 1 take port 0
  // and robot 2 port 1. In id order robot 1 is the first that may not: port 0
  // has 1 departure while ports 1 and 2 have none.
  Model model(Graph::from_edges(4, {{0, 1}, {0, 2}, {0, 3}}), 3);
  Trace trace;
  trace.header = {model.graph(), 3, model.rules(), ""};
  trace.steps.push_back({0, {0, 0, 1}, std::nullopt, 2});
  TraceCertificate c = certify_trace(model, trace);
  ASSERT_TRUE(c.departure);
  EXPECT_EQ(c.departure->robot, 1);
  EXPECT_EQ(c.departure_line, 2u);
  EXPECT_THAT(c.departure->device, HasSubstr("port 0 (to 1): 1 departure; port 1 (to 2): 0 departures"));
  // Robots 0 and 2 on port 0 and robot 1 on port 1: ports 0 and 1 end at 2
  // and 1 departures while port 2 stays at 0, which no order allows; in id
  // order robot 2 is the first that may not.
  trace.steps[0].moves = {0, 1, 0};
  c = certify_trace(model, trace);
  ASSERT_TRUE(c.departure);
  EXPECT_EQ(c.departure->robot, 2);
  // Where some order allows the moves, none is blamed: robot 0 takes port 0
  // after robots 1 and 2 took ports 1 and 2 (a step the order 1, 2, 0 gives).
  trace.steps[0].moves = {1, 0, 2};
  EXPECT_FALSE(certify_trace(model, trace).departure);
}

TEST(Referee, ThePreviousWorldIsTheWorldBeforeTheStep) {
  std::mt19937_64 rng(7);
  std::uint64_t steps = 0;
  for (const Graph& g : small_instances())
    for (const char* variant : {"canonical", "interleaved"})
      for (std::size_t k = 1; k <= 3; ++k) {
        Model model(g, k, *parse_variant(variant));
        Referee referee(model);
        while (!referee.final()) {
          const World before(referee.world(), referee.world() + model.layout().bytes);
          referee.begin_step();
          for (const Referee::Group& group : referee.groups()) {
            for (RobotId b : group.bouncers) {
              referee.turn(b);
              ASSERT_FALSE(referee.take(b, referee.arrival_port(b)));
            }
            std::vector<RobotId> order = group.announcers;
            std::shuffle(order.begin(), order.end(), rng);
            for (RobotId r : order) {
              referee.turn(r);
              Port allowed[256];
              std::size_t n = referee.arrival(r) == Arrival::bounce
                                  ? (allowed[0] = referee.arrival_port(r), 1)
                                  : allowed_ports(model, referee.world(), r, allowed);
              ASSERT_FALSE(referee.take(r, allowed[uniform_below(rng, n)]));
            }
          }
          referee.end_step();
          ++steps;
          ASSERT_EQ(World(referee.previous(), referee.previous() + before.size()), before);
          // The recorded choices perform the same step.
          World again = before;
          ASSERT_FALSE(perform_step(model, again.data(), referee.record().choices));
          ASSERT_EQ(again, World(referee.world(), referee.world() + before.size()));
        }
      }
  EXPECT_GT(steps, 1000u);
}

// A policy run as a trace (with its choices), and its worlds.
struct PolicyRun {
  Trace trace;
  std::vector<World> worlds;
  std::vector<std::vector<Port>> moves;
};

PolicyRun policy_run(const Model& model, std::uint64_t seed) {
  PolicyRun out;
  out.trace.header = {model.graph(), model.robots(), model.rules(), "random"};
  auto policy = make_policy("random", seed);
  World world = model.genesis();
  const WorldLayout& L = model.layout();
  while (!model.is_final(world.data())) {
    StepRecord record;
    policy_step(model, world.data(), *policy, record);
    std::vector<Port> moves(model.robots());
    for (std::size_t i = 0; i < moves.size(); ++i)
      moves[i] = L.status(world.data(), i) == RobotStatus::active ? L.next_port(world.data(), i) : kNoPort;
    out.trace.steps.push_back({record.time, moves, record.choices, 0});
    out.worlds.push_back(world);
    out.moves.push_back(moves);
  }
  return out;
}

TEST(Claims, OnATraceTheyAreWhatCheckExecutionGivesOnTheStoredExecution) {
  const std::vector<const checker::Property*> all = properties::properties_of(properties::parse_claims("all"));
  std::uint64_t failures = 0;
  for (const Graph& g : small_instances())
    for (std::size_t k = 1; k <= 3; ++k)
      for (std::uint64_t seed = 1; seed <= 2; ++seed) {
        Model model(g, k);
        PolicyRun run = policy_run(model, seed);
        const World genesis = model.genesis();
        std::vector<checker::ExecutionVerdict> stored =
            checker::check_execution(model, all, genesis.data(), run.worlds, run.moves, true);
        TraceCertificate c = certify_trace(model, run.trace, all);
        ASSERT_TRUE(c.conforms && c.complete);
        ASSERT_EQ(c.claims.size(), stored.size());
        for (std::size_t p = 0; p < stored.size(); ++p) {
          EXPECT_EQ(c.claims[p].id, stored[p].id);
          EXPECT_EQ(c.claims[p].verdict, stored[p].verdict) << stored[p].id;
          EXPECT_EQ(c.claims[p].explanation, stored[p].explanation) << stored[p].id;
          failures += stored[p].verdict == checker::Verdict::fails;
        }
      }
  EXPECT_GT(failures, 0u);  // some claims of the paper do fail on some of these executions
}

TEST(Live, EveryClaimInScopeIsEvaluatedOnEveryConformingRun) {
  const std::vector<const checker::Property*> all = properties::properties_of(properties::parse_claims("all"));
  // The cherry (root with two leaves): Lemma 3's statement read literally fails with k = 1.
  Model one(test::tree_from_parents({0, 0}), 1);
  ReferenceImplementation robots;
  LiveOptions options;
  options.max_runs = 100;
  options.properties = all;
  LiveResult r = certify_live(one, "cherry", robots, options);
  ASSERT_TRUE(r.conforms);
  ASSERT_EQ(r.claims.size(), all.size());
  std::map<std::string, ClaimTally> by_id;
  for (const ClaimTally& c : r.claims) by_id[c.id] = c;
  EXPECT_EQ(by_id["lemma3-statement"].runs, 1u);
  EXPECT_EQ(by_id["lemma3-statement"].fails, 1u);
  EXPECT_THAT(by_id["lemma3-statement"].first_failure, HasSubstr("run 1: vertex 0 is visited by j = 1 robots"));
  EXPECT_EQ(by_id["lemma1"].runs, 1u);
  EXPECT_EQ(by_id["lemma1"].fails, 0u);
  EXPECT_EQ(by_id["theorem3"].runs, 0u);  // k = 2 only
  // With k = 2 every run of every announcement order is evaluated.
  Model two(test::tree_from_parents({0, 0}), 2);
  r = certify_live(two, "cherry", robots, options);
  ASSERT_TRUE(r.conforms && r.exhaustive);
  for (const ClaimTally& c : r.claims)
    if (c.id == "lemma1" || c.id == "theorem3") {
      EXPECT_EQ(c.runs, r.runs) << c.id;
    }
}

}  // namespace
}  // namespace mrdfs
