// Hand-checked whole runs: the paper's Fig. 2 and Fig. 3, single-robot DFS,
// paths, and Algorithm 1 against Algorithm 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <map>
#include <set>

#include "fixtures.hpp"

namespace mrdfs {
namespace {

using test::path;
using test::run;
using test::tree_from_parents;

TEST(Runs, OneRobotOnATreeTakesExactlyTwoE) {
  for (std::size_t n = 1; n <= 6; ++n)
    for (const Graph& g : test::all_labelled_trees(n)) {
      Model m(g, 1);
      RunSummary s = run(m);
      ASSERT_TRUE(s.complete);
      EXPECT_EQ(s.exploration_time, 2 * g.edge_count());
      // And on every execution, not only the policy's.
      SuccessorEnumerator en(m);
      std::vector<std::uint32_t> times;
      test::all_times(en, m.genesis(), times);
      for (std::uint32_t t : times) EXPECT_EQ(t, 2 * g.edge_count());
    }
}

TEST(Runs, APathOfLengthRTakesTwoRForEveryK) {
  for (std::size_t r = 1; r <= 6; ++r)
    for (std::size_t k = 1; k <= 5; ++k) {
      RunSummary s = run(Model(path(r), k));
      EXPECT_EQ(s.exploration_time, 2 * r) << "r=" << r << " k=" << k;
      for (std::uint32_t f : s.finish_times) EXPECT_EQ(f, 2 * r);
    }
}

// The paper's Fig. 2: a root of degree 4 with branches A (1 edge), B (path of
// 3), C (1 edge), D (path of 3). "At the beginning, each robot enters a branch
// that has not been used before. Only the last branch is entered by both
// robots. The robot that entered the last branch second (rob_2) meets after two
// steps the returning robot (rob_1), that entered the branch first, and they
// both return together to the starting vertex."
TEST(Runs, PaperFigure2TwoRobotsOnATreeOfDegreeFour) {
  //   vertices: A=1; B=2-3-4; C=5; D=6-7-8
  Graph g = tree_from_parents({0, 0, 2, 3, 0, 0, 6, 7});
  ASSERT_EQ(g.degree(0), 4u);
  Model m(g, 2);
  std::vector<std::vector<Vertex>> at;  // at[t][robot]
  auto policy = make_policy("first");
  World w;
  RunSummary s = run_policy(m, *policy, 100, w, [&](const StepRecord&, const std::uint8_t* world) {
    at.push_back({m.layout().vertex(world, 0), m.layout().vertex(world, 1)});
  });
  ASSERT_TRUE(s.complete);
  // Robot 0 (rob_1) explores A, then C, then enters D at t=4; robot 1 (rob_2)
  // explores B and enters D second at t=6.
  EXPECT_EQ(at[1], (std::vector<Vertex>{1, 2}));
  EXPECT_EQ(at[5], (std::vector<Vertex>{6, 2}));
  EXPECT_EQ(at[6], (std::vector<Vertex>{7, 0}));
  EXPECT_EQ(at[7][1], 6u);
  // Two steps after entering, rob_2 meets the returning rob_1 at vertex 7.
  EXPECT_EQ(at[8], (std::vector<Vertex>{7, 7}));
  // ... and they return together.
  EXPECT_EQ(at[9], (std::vector<Vertex>{6, 6}));
  EXPECT_EQ(s.exploration_time, 10u);
  EXPECT_EQ(s.finish_times, (std::vector<std::uint32_t>{10, 10}));
  // Only D's first two edges are used by both robots (Lemma 4: (16 + 2*2)/2 = 10).
  std::vector<std::uint32_t> expected(8, 1);
  expected[5] = expected[6] = 2;
  EXPECT_EQ(s.multiplicity, expected);
}

// Every sorted vector of "distinct robots per root edge" over all executions.
std::set<std::vector<int>> root_edge_counts(const Model& m) {
  SuccessorEnumerator en(m);
  const std::size_t k = m.robots();
  const std::size_t d = m.graph().degree(m.graph().root());
  std::set<std::pair<World, std::uint64_t>> seen;
  std::set<std::vector<int>> out;
  std::function<void(const World&, std::uint64_t)> search = [&](const World& w, std::uint64_t used) {
    if (!seen.insert({w, used}).second) return;
    if (m.is_final(w.data())) {
      std::vector<int> counts;
      for (std::size_t p = 0; p < d; ++p)
        counts.push_back(__builtin_popcountll((used >> (k * p)) & ((1u << k) - 1)));
      std::sort(counts.begin(), counts.end());
      out.insert(counts);
      return;
    }
    std::vector<std::pair<World, std::uint64_t>> next;
    en.for_each(w.data(), [&](std::span<const Port> jm, std::span<const std::uint8_t> s) {
      std::uint64_t u = used;
      for (std::size_t i = 0; i < k; ++i)
        if (m.layout().vertex(s.data(), i) == m.graph().root() && jm[i] != kNoPort)
          u |= std::uint64_t{1} << (k * jm[i] + i);
      next.emplace_back(World(s.begin(), s.end()), u);
    });
    for (auto& [n, u] : next) search(n, u);
  };
  search(m.genesis(), 0);
  return out;
}

// The paper's Fig. 3: the worst case of the decreasing branching property for
// d = j = 4, four robots using the four outgoing edges 4, 3, 2 and 1 times. On
// the spider with legs 1, 2, 3, 4 it needs the two robots coming back from
// the second leg together at t = 4 to both take the third leg. Under the
// least-used rule they must split over legs 3 and 4, and in general it cannot
// happen: when the third edge to finish is entered a third time, two robots
// are inside it and (least-used) at least two inside the last edge, five
// robots in all. So the proof's j, j-1, ..., j-d+1 is not reached; the figure's
// schedule is reproduced only without the preference.
TEST(Runs, PaperFigure3WorstCaseNeedsMoreThanTheLeastUsedRuleAllows) {
  Graph spider = tree_from_parents({0, 0, 2, 0, 4, 5, 0, 7, 8, 9});
  ASSERT_EQ(spider.degree(0), 4u);
  const std::vector<int> worst{1, 2, 3, 4};
  auto canonical = root_edge_counts(Model(spider, 4));
  EXPECT_FALSE(canonical.count(worst));
  EXPECT_TRUE(canonical.count({1, 2, 2, 4}));  // legs 3 and 4 split, then all join leg 4
  Rules free;
  free.no_preference = true;
  auto no_preference = root_edge_counts(Model(spider, 4, free));
  EXPECT_TRUE(no_preference.count(worst));
}

// Lock-step over every joint-move sequence: Algorithm 1 and Algorithm 2 must
// offer the same joint moves at every reachable pair of worlds.
void expect_same_successor_sets(const Graph& g, std::size_t k, Rules first, Rules second) {
  Model a(g, k, first), b(g, k, second);
  SuccessorEnumerator ea(a), eb(b);
  std::set<std::pair<World, World>> seen;
  std::vector<std::pair<World, World>> stack{{a.genesis(), b.genesis()}};
  while (!stack.empty()) {
    auto [wa, wb] = stack.back();
    stack.pop_back();
    if (!seen.insert({wa, wb}).second) continue;
    std::map<std::vector<Port>, World> na, nb;
    ea.for_each(wa.data(), [&](std::span<const Port> jm, std::span<const std::uint8_t> s) {
      na[std::vector<Port>(jm.begin(), jm.end())] = World(s.begin(), s.end());
    });
    eb.for_each(wb.data(), [&](std::span<const Port> jm, std::span<const std::uint8_t> s) {
      nb[std::vector<Port>(jm.begin(), jm.end())] = World(s.begin(), s.end());
    });
    ASSERT_EQ(na.size(), nb.size());
    for (auto& [jm, s] : na) {
      auto it = nb.find(jm);
      ASSERT_NE(it, nb.end());
      stack.push_back({s, it->second});
    }
  }
}

TEST(Runs, AlgorithmOneAndTwoGiveTheSameSuccessorSetsOnSmallTrees) {
  for (std::size_t n = 2; n <= 5; ++n)
    for (const Graph& g : test::all_labelled_trees(n))
      for (std::size_t k = 1; k <= 3; ++k) {
        Rules two;
        two.algorithm = Algorithm::tree;
        expect_same_successor_sets(g, k, Rules{}, two);
      }
}

TEST(Runs, CompactDeviceGivesTheSameSuccessorSetsAsTheCanonicalDevice) {
  Rules compact;
  compact.compact_device = true;
  std::vector<Graph> graphs = test::all_labelled_trees(4);
  graphs.push_back(Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}}));
  graphs.push_back(Graph::from_edges(4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}));
  graphs.push_back(Graph::from_edges(4, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
  graphs.push_back(Graph::from_edges(5, {{0, 1}, {1, 2}, {2, 0}, {2, 3}, {3, 4}, {4, 2}}));
  for (const Graph& g : graphs)
    for (std::size_t k = 1; k <= 3; ++k) expect_same_successor_sets(g, k, Rules{}, compact);
}

TEST(Runs, AlgorithmOneAndTwoDifferWhenTheTreeRuleIsBroken) {
  // A check that the lock-step comparison can fail: on a tree, Algorithm 1
  // under no-preference offers more joint moves than Algorithm 2 canonical.
  Graph g = tree_from_parents({0, 0, 0});
  Rules free;
  free.no_preference = true;
  Rules two;
  two.algorithm = Algorithm::tree;
  Model a(g, 2, free), b(g, 2, two);
  SuccessorEnumerator ea(a), eb(b);
  EXPECT_EQ(ea.for_each(a.genesis().data(), [](auto, auto) {}), 9u);
  EXPECT_EQ(eb.for_each(b.genesis().data(), [](auto, auto) {}), 6u);
}

}  // namespace
}  // namespace mrdfs
