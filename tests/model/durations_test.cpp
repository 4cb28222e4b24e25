// durations:D (SEMANTICS.md, "durations:D: a clock again, traversals of
// different lengths"): the successor enumerator lists every duration of every
// traversal, durations:1 is the synchronous model world for world, the
// policies draw durations, and a step refuses a traversal longer than D.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "fixtures.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs {
namespace {

Rules durations(std::uint8_t d, Rules base = {}) {
  base.durations = d;
  return base;
}

using Successors = std::map<std::vector<Port>, World>;

Successors successors(SuccessorEnumerator& en, const World& w) {
  Successors out;
  std::size_t count = en.for_each(w.data(), [&](std::span<const Port> jm, std::span<const std::uint8_t> s) {
    auto [it, fresh] = out.emplace(std::vector<Port>(jm.begin(), jm.end()), World(s.begin(), s.end()));
    EXPECT_TRUE(fresh) << "a joint move was listed twice";
  });
  EXPECT_EQ(count, out.size());
  EXPECT_EQ(en.count(w.data()), out.size());
  return out;
}

std::vector<Graph> small_graphs() {
  std::vector<Graph> g;
  for (std::size_t n = 1; n <= 4; ++n)
    for (Graph& t : test::all_labelled_trees(n)) g.push_back(std::move(t));
  g.push_back(Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}}));
  g.push_back(Graph::from_edges(4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}));
  g.push_back(Graph::from_edges(4, {{1, 0}, {1, 2}, {1, 3}, {2, 3}}));
  return g;
}

TEST(Durations, OneIsTheSynchronousModelAtEveryReachableWorld) {
  for (const Graph& g : small_graphs())
    for (std::size_t k = 1; k <= 3; ++k)
      for (const char* base : {"canonical", "literal-bounce", "crash:1"}) {
        Rules sync = *parse_variant(base);
        if (sync.crash >= k) continue;
        const Model a(g, k, sync), b(g, k, durations(1, sync));
        SuccessorEnumerator ea(a), eb(b);
        std::set<World> seen;
        std::vector<World> stack{a.genesis()};
        ASSERT_EQ(a.genesis(), b.genesis());
        while (!stack.empty()) {
          World w = std::move(stack.back());
          stack.pop_back();
          if (!seen.insert(w).second) continue;
          const Successors sa = successors(ea, w), sb = successors(eb, w);
          ASSERT_EQ(sa, sb) << "k = " << k << " " << base << " at time " << a.layout().time(w.data());
          for (const auto& [jm, s] : sa) stack.push_back(s);
        }
      }
}

TEST(Durations, ASingleEdgeWithDurationsTwoHasFourExecutions) {
  // Out and back, each traversal 1 or 2 time units: t_c = 2, 3, 3, 4.
  const Model m(test::path(1), 1, durations(2));
  SuccessorEnumerator en(m);
  std::vector<std::uint32_t> times;
  test::all_times(en, m.genesis(), times);
  std::sort(times.begin(), times.end());
  EXPECT_EQ(times, (std::vector<std::uint32_t>{2, 3, 3, 4}));
  // durations:3 on two edges in a path: 3^4 executions, from 4 to 12.
  const Model m3(test::path(2), 1, durations(3));
  SuccessorEnumerator en3(m3);
  times.clear();
  test::all_times(en3, m3.genesis(), times);
  EXPECT_EQ(times.size(), 81u);
  EXPECT_EQ(*std::min_element(times.begin(), times.end()), 4u);
  EXPECT_EQ(*std::max_element(times.begin(), times.end()), 12u);
}

TEST(Durations, ARobotOnItsWayIsTravellingInTheJointMoveAndNeitherArrivesNorChooses) {
  const Model m(test::tree_from_parents({0, 0}), 2, durations(2));
  SuccessorEnumerator en(m);
  World w = m.genesis();
  World next(m.layout().bytes);
  // Time 0: the two robots take the two leaves.
  ASSERT_TRUE(en.find(w.data(), std::vector<Port>{0, 1}, next.data()));
  w = next;
  // Step to time 1: robot 0 arrives and turns back, robot 1 is still on its way.
  const Successors s = successors(en, w);
  ASSERT_TRUE(s.count({0, kTravelling}));
  EXPECT_EQ(s.size(), 4u);  // each of the two arrives or not
  const World& after = s.at({0, kTravelling});
  EXPECT_EQ(m.layout().vertex(after.data(), 1), 0u);  // still counted at its origin
  EXPECT_EQ(m.layout().travelled(after.data(), 1), 1);
  EXPECT_EQ(m.layout().time(after.data()), 1u);
  // Now robot 1 must arrive: D = 2 time units are up.
  bool travels = false;
  en.for_each(after.data(), [&](std::span<const Port> jm, std::span<const std::uint8_t>) {
    travels = travels || jm[1] == kTravelling;
  });
  EXPECT_FALSE(travels);
  World out(m.layout().bytes);
  EXPECT_FALSE(en.find(after.data(), std::vector<Port>{kTravelling, kTravelling}, out.data()));
}

TEST(Durations, EverySuccessorIsFoundByItsJointMove) {
  for (std::uint8_t d : {std::uint8_t{2}, std::uint8_t{3}})
    for (const Graph& g : {test::path(2), test::tree_from_parents({0, 0, 1}),
                           Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}})})
      for (std::size_t k = 1; k <= 2; ++k) {
        const Model m(g, k, durations(d));
        SuccessorEnumerator en(m), finder(m);
        std::set<World> seen;
        std::vector<World> stack{m.genesis()};
        World out(m.layout().bytes);
        while (!stack.empty()) {
          World w = std::move(stack.back());
          stack.pop_back();
          if (!seen.insert(w).second) continue;
          for (const auto& [jm, s] : successors(en, w)) {
            ASSERT_TRUE(finder.find(w.data(), jm, out.data()));
            EXPECT_EQ(out, s);
            stack.push_back(s);
          }
        }
      }
}

TEST(Durations, TraversalDurationsAreReadOffTheJointMoves) {
  const std::vector<std::vector<Port>> moves{
      {0, 1}, {kTravelling, 0}, {kTravelling, kNoPort}, {0, kNoPort}, {kTravelling, kNoPort}};
  const auto d = traversal_durations(moves);
  EXPECT_EQ(d[0], (std::vector<std::uint8_t>{3, 1}));  // robot 0's first traversal ends at step 3
  EXPECT_EQ(d[1], (std::vector<std::uint8_t>{0, 1}));
  EXPECT_EQ(d[2], (std::vector<std::uint8_t>{0, 0}));
  EXPECT_EQ(d[3], (std::vector<std::uint8_t>{0, 0}));  // still on its way at the last step: unknown
  EXPECT_EQ(traversal_durations(std::vector<std::vector<Port>>{{0}, {kCrashed}})[0][0], 0);
}

TEST(Durations, PoliciesDrawDurationsAndTheirStepsAreSuccessors) {
  const Graph g = test::tree_from_parents({0, 0, 1, 1, 2, 2});
  for (std::uint8_t d : {std::uint8_t{1}, std::uint8_t{2}, std::uint8_t{3}})
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const Model m(g, 3, durations(d));
      auto policy = make_policy("random", seed);
      SuccessorEnumerator en(m);
      World w = m.genesis(), before, expected(m.layout().bytes);
      StepRecord record;
      std::size_t travelling = 0;
      while (!m.is_final(w.data())) {
        before = w;
        policy_step(m, w.data(), *policy, record);
        const std::vector<Port> jm = joint_move_of(m, record, w.data());
        travelling += static_cast<std::size_t>(std::count(jm.begin(), jm.end(), kTravelling));
        ASSERT_TRUE(en.find(before.data(), jm, expected.data())) << "seed " << seed;
        ASSERT_EQ(expected, w);
      }
      if (d == 1) {
        EXPECT_EQ(travelling, 0u);
      }
    }
  // The same seed gives the same run; first takes every traversal in one time unit.
  const Model m3(g, 3, durations(3));
  EXPECT_EQ(test::run(m3, "random", 5).finish_times, test::run(m3, "random", 5).finish_times);
  EXPECT_EQ(test::run(m3, "first").exploration_time, test::run(Model(g, 3), "first").exploration_time);
  // Some seed makes a traversal take longer than one unit.
  bool slower = false;
  for (std::uint64_t seed = 1; seed <= 20 && !slower; ++seed)
    slower = test::run(m3, "random", seed).exploration_time > test::run(Model(g, 3), "random", seed).exploration_time;
  EXPECT_TRUE(slower);
}

TEST(Durations, AStepRefusesATraversalLongerThanD) {
  const Model m(test::path(1), 1, durations(2));
  World w = m.genesis();
  ASSERT_FALSE(perform_step(m, w.data(), {{0, {0}, {0}}}));
  const std::uint8_t on[] = {1};
  ASSERT_FALSE(perform_step(m, w.data(), {}, nullptr, on));  // one unit on the way: allowed
  const std::optional<StepViolation> v = perform_step(m, w.data(), {}, nullptr, on);
  ASSERT_TRUE(v);
  EXPECT_NE(v->message.find("durations:2 allows at most 2"), std::string::npos) << v->message;
}

TEST(Durations, TheModelRefusesReadingsWithoutAClock) {
  Rules r = durations(2);
  r.async = true;
  EXPECT_THROW(Model(test::path(1), 1, r), InputError);
  r.async = false;
  r.erase_finished = 1;
  EXPECT_THROW(Model(test::path(1), 1, r), InputError);
}

}  // namespace
}  // namespace mrdfs
