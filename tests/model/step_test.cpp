// One test per rule of SEMANTICS.md, each on a hand-checked scenario that
// fails if that rule is broken.
#include "mrdfs/model/step.hpp"

#include <gtest/gtest.h>

#include <set>

#include "fixtures.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs {
namespace {

using test::path;
using test::tree_from_parents;

// Every step of one `first`-policy run: positions after each step.
struct Recorded {
  RunSummary summary;
  std::vector<StepRecord> steps;
  std::vector<World> worlds;  // after each step
};

Recorded record(const Model& model, const char* policy = "first") {
  Recorded r;
  auto p = make_policy(policy);
  World w;
  r.summary = run_policy(model, *p, 1000, w, [&](const StepRecord& s, const std::uint8_t* world) {
    r.steps.push_back(s);
    r.worlds.emplace_back(world, world + model.layout().bytes);
  });
  return r;
}

Vertex at(const Model& m, const World& w, std::size_t robot) { return m.layout().vertex(w.data(), robot); }

std::set<std::vector<Port>> joint_moves(const Model& m, const World& w) {
  SuccessorEnumerator en(m);
  std::set<std::vector<Port>> out;
  en.for_each(w.data(), [&](std::span<const Port> jm, std::span<const std::uint8_t>) {
    out.insert(std::vector<Port>(jm.begin(), jm.end()));
  });
  return out;
}

// Triangle 0-1-2 with ports at 0: edge (0,1) = port 0, edge (2,0) = port 1.
Graph triangle() { return Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}}); }

TEST(Step, TimeZeroIsOnlyTheChoiceAtRoot) {
  Model m(test::tree_from_parents({0, 0}), 2);
  World g = m.genesis();
  auto moves = joint_moves(m, g);
  // Two robots, two fresh edges: each takes its own (least-used), in 2 ways.
  EXPECT_EQ(moves, (std::set<std::vector<Port>>{{0, 1}, {1, 0}}));
  SuccessorEnumerator en(m);
  en.for_each(g.data(), [&](std::span<const Port>, std::span<const std::uint8_t> s) {
    EXPECT_EQ(m.layout().time(s.data()), 0u);
    EXPECT_EQ(m.layout().vertex(s.data(), 0), 0u);
    EXPECT_EQ(m.layout().vertex(s.data(), 1), 0u);
  });
}

TEST(Step, MoveTraversesEveryChosenEdgeAtOnce) {
  Model m(tree_from_parents({0, 0}), 2);
  Recorded r = record(m);
  ASSERT_GE(r.worlds.size(), 2u);
  EXPECT_EQ(m.layout().time(r.worlds[1].data()), 1u);
  EXPECT_EQ(at(m, r.worlds[1], 0), 1u);
  EXPECT_EQ(at(m, r.worlds[1], 1), 2u);
}

TEST(Step, FirstVisitRecordsTheOriginalEntranceEdge) {
  Model m(path(2), 1);
  Recorded r = record(m);
  // At t = 1 robot 0 stands at 1, entered through 1's port 0 (edge 0-1).
  EXPECT_EQ(m.layout().entrance(r.worlds[1].data(), 0, 1), 0u);
  EXPECT_EQ(m.layout().entrance(r.worlds[1].data(), 0, 0), kNoEntrance);
  EXPECT_EQ(m.layout().entrance(r.worlds[1].data(), 0, 2), kNotVisited);
}

TEST(Step, BounceMarksFinishedAndGoesBackWithoutChangingLastLeft) {
  Model m(triangle(), 1);
  Recorded r = record(m);
  // t=1 at 1, t=2 at 2, t=3 back at 0 through port 1: a bounce.
  ASSERT_GE(r.steps.size(), 4u);
  EXPECT_EQ(r.steps[3].arrival[0], Arrival::bounce);
  const std::uint8_t* w3 = r.worlds[3].data();
  EXPECT_TRUE(m.layout().flags(w3, m.graph().first_slot(0) + 1) & kFinished);
  EXPECT_EQ(m.layout().next_port(w3, 0), 1u);              // straight back
  EXPECT_EQ(m.layout().last_left(w3, 0, 0), 0u);           // canonical: unchanged
  EXPECT_EQ(m.layout().departures(w3, m.graph().first_slot(0) + 1), 0u);  // not a departure
  // The robot later returns by port 0, its last-left edge, and terminates: 2e.
  EXPECT_EQ(r.summary.exploration_time, 6u);
}

TEST(Step, LiteralBounceChangesLastLeftAndCostsTwoMoreSteps) {
  Rules rules;
  rules.literal_bounce = true;
  Model m(triangle(), 1, rules);
  Recorded r = record(m);
  EXPECT_EQ(m.layout().last_left(r.worlds[3].data(), 0, 0), 1u);
  // Back at 0 at t=6 through port 0, which is no longer "last left": a second
  // bounce, to 1 and back, so t_c = 8 > 2e (Theorem 1 fails under this reading).
  EXPECT_EQ(r.steps[6].arrival[0], Arrival::bounce);
  EXPECT_EQ(r.summary.exploration_time, 8u);
}

TEST(Step, ReturnMarksTheEdgeFinished) {
  Model m(path(2), 1);
  Recorded r = record(m);
  // t=3: back at 1 from 2 through 1's port 1 (its last-left edge).
  EXPECT_EQ(r.steps[3].arrival[0], Arrival::return_);
  EXPECT_TRUE(m.layout().flags(r.worlds[3].data(), m.graph().first_slot(1) + 1) & kFinished);
  EXPECT_FALSE(m.layout().flags(r.worlds[2].data(), m.graph().first_slot(1) + 1) & kFinished);
}

TEST(Step, NoEligibleEdgeMeansOriginalEntranceThenTerminationAtRoot) {
  Model m(path(2), 1);
  Recorded r = record(m);
  // t=2 at leaf 2: retreat through its entrance; t=4 at root: terminate.
  EXPECT_EQ(m.layout().next_port(r.worlds[2].data(), 0), m.graph().port_of(1, 2));
  EXPECT_EQ(r.summary.exploration_time, 4u);
  EXPECT_EQ(r.summary.finish_times, std::vector<std::uint32_t>{4});
  EXPECT_EQ(m.layout().status(r.worlds.back().data(), 0), RobotStatus::terminated);
}

TEST(Step, AnotherRobotsEntranceEdgeIsNotEligible) {
  // Triangle, two robots. t=0: robots take 0-1 and 0-2; t=1 both cross 1-2;
  // t=2 robot 0 at 2: (2,0) is robot 1's entrance and (2,1) its own, so it
  // must retreat to 1 instead of taking (2,0).
  Model m(triangle(), 2);
  Recorded r = record(m);
  ASSERT_GE(r.worlds.size(), 4u);
  EXPECT_EQ(at(m, r.worlds[2], 0), 2u);
  EXPECT_EQ(at(m, r.worlds[2], 1), 1u);
  EXPECT_EQ(at(m, r.worlds[3], 0), 1u);
  EXPECT_EQ(at(m, r.worlds[3], 1), 2u);
  EXPECT_EQ(r.summary.exploration_time, 4u);
}

TEST(Step, RobotsMayCrossOneEdgeInOppositeDirections) {
  // On a bipartite graph all robots stand on one colour class at each time, so
  // a crossing needs an odd cycle: in the triangle, robots at 1 and 2 at t=1
  // both take edge 1-2 and meet nothing; both arrive as first visits.
  Model m(triangle(), 2);
  Recorded r = record(m);
  ASSERT_GE(r.worlds.size(), 3u);
  EXPECT_EQ(at(m, r.worlds[1], 0), 1u);
  EXPECT_EQ(at(m, r.worlds[1], 1), 2u);
  EXPECT_EQ(at(m, r.worlds[2], 0), 2u);
  EXPECT_EQ(at(m, r.worlds[2], 1), 1u);
  EXPECT_EQ(r.steps[2].arrival[0], Arrival::first_visit);
  EXPECT_EQ(r.steps[2].arrival[1], Arrival::first_visit);
}

TEST(Step, ArrivalsAreAppliedBeforeAnyChoiceUnlessInterleaved) {
  // 0 has children 1 and 2; 1-3 is an edge. At t=3 robot 0 returns to 1 from 3
  // (finishing 1-3) while robot 1 first reaches 1. Canonical: robot 1 sees 1-3
  // finished and must retreat. Interleaved: if robot 1 announces first it may
  // still take 1-3.
  Graph g = tree_from_parents({0, 0, 1});
  Model canonical(g, 2);
  Recorded r = record(canonical);
  ASSERT_GE(r.worlds.size(), 4u);
  const World& before = r.worlds[2];  // t=2: robot 0 at 3, robot 1 at 0 heading to 1
  EXPECT_EQ(at(canonical, before, 0), 3u);
  EXPECT_EQ(at(canonical, before, 1), 0u);
  auto canonical_moves = joint_moves(canonical, before);
  Port to_parent = g.parent_port(1), to_3 = g.port_of(2, 1);
  EXPECT_EQ(canonical_moves, (std::set<std::vector<Port>>{{to_parent, to_parent}}));

  Rules rules;
  rules.interleaved = true;
  Model interleaved(g, 2, rules);
  auto interleaved_moves = joint_moves(interleaved, before);
  EXPECT_EQ(interleaved_moves,
            (std::set<std::vector<Port>>{{to_parent, to_parent}, {to_parent, to_3}}));
}

TEST(Step, LeastUsedCountsDeparturesAnnouncedEarlierInTheSameStep) {
  // A star with 3 leaves: 3 robots spread 1-1-1 (3! joint moves); 4 robots
  // put two on one leaf (3 leaves x 4!/2! = 36); no-preference allows all 3^4.
  Graph star = tree_from_parents({0, 0, 0});
  EXPECT_EQ(joint_moves(Model(star, 3), Model(star, 3).genesis()).size(), 6u);
  EXPECT_EQ(joint_moves(Model(star, 4), Model(star, 4).genesis()).size(), 36u);
  Rules free;
  free.no_preference = true;
  Model m(star, 4, free);
  EXPECT_EQ(joint_moves(m, m.genesis()).size(), 81u);
}

TEST(Step, RetreatsAndBouncesDoNotCountAsDepartures) {
  Model m(path(1), 2);
  Recorded r = record(m);
  // Both robots leave 0 by port 0 (2 departures); at 1 both retreat (0 departures there).
  const std::uint8_t* last = r.worlds.back().data();
  EXPECT_EQ(m.layout().departures(last, m.graph().first_slot(0)), 2u);
  EXPECT_EQ(m.layout().departures(last, m.graph().first_slot(1)), 0u);
}

TEST(Step, PerformStepExplainsTheLeastUsedRule) {
  Graph star = tree_from_parents({0, 0, 0});
  Model m(star, 2);
  World w = m.genesis();
  // Both robots announce port 0: the second breaks the least-used rule.
  StepChoices choices{{0, {0, 1}, {0, 0}}};
  auto violation = perform_step(m, w.data(), choices);
  ASSERT_TRUE(violation);
  EXPECT_EQ(violation->robot, 1);
  EXPECT_EQ(violation->message,
            "robot 1 at vertex 0 at t = 0 took port 0 with 1 departure while port 1 (0 "
            "departures), port 2 (0 departures) were eligible: least-used rule, Algorithm 1 line 13");
  World ok = m.genesis();
  EXPECT_FALSE(perform_step(m, ok.data(), {{0, {1, 0}, {2, 0}}}));
}

TEST(Step, PerformStepExplainsThatARobotMustTerminateAtTheRoot) {
  // path(1), k = 1: at t = 2 the robot is back at the root with nothing
  // eligible. Announcing port 0 is refused; explaining it must not read the
  // flags of the "port" kNoPort (an out-of-bounds read that ASan caught).
  Model m(path(1), 1);
  World w = m.genesis();
  ASSERT_FALSE(perform_step(m, w.data(), {{0, {0}, {0}}}));
  ASSERT_FALSE(perform_step(m, w.data(), {{1, {0}, {0}}}));
  auto violation = perform_step(m, w.data(), {{0, {0}, {0}}});
  ASSERT_TRUE(violation);
  EXPECT_EQ(violation->message,
            "robot 0 at vertex 0 at t = 2 took port 0, but no edge is eligible there, so it must "
            "terminate at the root (Algorithm 1 line 15)");
}

TEST(Step, PerformStepRequiresEveryAnnouncingRobot) {
  Model m(path(1), 2);
  World w = m.genesis();
  auto violation = perform_step(m, w.data(), {{0, {0}, {0}}});
  ASSERT_TRUE(violation);
  EXPECT_EQ(violation->robot, 1);
  EXPECT_NE(violation->message.find("must announce"), std::string::npos);
}

TEST(Step, AlgorithmTwoRequiresATree) {
  Rules rules;
  rules.algorithm = Algorithm::tree;
  EXPECT_THROW(Model(triangle(), 1, rules), InputError);
  EXPECT_THROW(Model(path(2), 0), InputError);
}

}  // namespace
}  // namespace mrdfs
