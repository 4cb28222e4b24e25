// The fast successor enumerator against the literal one (every announcement
// order x every tie, deduplicated), at every reachable world of small
// instances, under every rule variant without interleaving.
#include "mrdfs/model/successors.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "fixtures.hpp"

namespace mrdfs {
namespace {

using Successors = std::map<std::vector<Port>, World>;

Successors successors(SuccessorEnumerator& en, const World& w) {
  Successors out;
  std::size_t count = en.for_each(w.data(), [&](std::span<const Port> jm, std::span<const std::uint8_t> s) {
    auto [it, fresh] = out.emplace(std::vector<Port>(jm.begin(), jm.end()), World(s.begin(), s.end()));
    EXPECT_TRUE(fresh) << "a joint move was listed twice";
  });
  EXPECT_EQ(count, out.size());
  return out;
}

// Returns the number of reachable worlds; fails the test on any difference.
std::size_t compare_everywhere(const Model& m) {
  SuccessorEnumerator fast(m, Enumeration::fast), literal(m, Enumeration::literal);
  std::set<World> seen;
  std::vector<World> stack{m.genesis()};
  while (!stack.empty()) {
    World w = std::move(stack.back());
    stack.pop_back();
    if (!seen.insert(w).second) continue;
    Successors a = successors(fast, w), b = successors(literal, w);
    EXPECT_EQ(a, b) << "fast and literal enumeration differ at time " << m.layout().time(w.data());
    if (a != b) return seen.size();
    for (auto& [jm, s] : a) stack.push_back(s);
  }
  return seen.size();
}

std::vector<Graph> small_graphs() {
  std::vector<Graph> g;
  for (std::size_t n = 1; n <= 5; ++n)
    for (Graph& t : test::all_labelled_trees(n)) g.push_back(std::move(t));
  g.push_back(Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}}));
  g.push_back(Graph::from_edges(4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}));
  g.push_back(Graph::from_edges(4, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
  g.push_back(Graph::from_edges(4, {{1, 0}, {1, 2}, {1, 3}, {2, 3}}));
  g.push_back(Graph::from_edges(5, {{0, 1}, {1, 2}, {2, 0}, {2, 3}, {3, 4}, {4, 2}}));
  return g;
}

TEST(Successors, FastEqualsLiteralOnSmallInstances) {
  std::size_t worlds = 0;
  for (const Graph& g : small_graphs())
    for (std::size_t k = 1; k <= 3; ++k) worlds += compare_everywhere(Model(g, k));
  EXPECT_GT(worlds, 10000u);
}

TEST(Successors, FastEqualsLiteralUnderEachVariant) {
  for (const RuleVariant& v : rule_variants()) {
    if (v.flag == nullptr || v.flag == &Rules::interleaved || v.flag == &Rules::async) continue;
    Rules rules;
    rules.*(v.flag) = true;
    for (const Graph& g : small_graphs())
      for (std::size_t k = 1; k <= 2; ++k) compare_everywhere(Model(g, k, rules));
  }
}

TEST(Successors, FourRobotsAtOneVertexAgree) {
  Graph star = test::tree_from_parents({0, 0, 0});
  compare_everywhere(Model(star, 4));
  compare_everywhere(Model(test::tree_from_parents({0, 0, 1, 1, 2}), 4));
}

TEST(Successors, ExecutionCountOfTheStarIsHandChecked) {
  // Star with 2 leaves, k = 2: at t=0 two joint moves; each robot returns at
  // t=2 and both terminate: 2 executions. k = 3: 3 * 2 = 6 assignments at t=0
  // (one leaf gets two robots: 2 leaves x 3 ways), then forced: 6 executions.
  Graph star = test::tree_from_parents({0, 0});
  for (auto [k, expected] : {std::pair{2u, 2u}, {3u, 6u}}) {
    Model m(star, k);
    SuccessorEnumerator en(m);
    std::vector<std::uint32_t> times;
    test::all_times(en, m.genesis(), times);
    EXPECT_EQ(times.size(), expected);
    for (std::uint32_t t : times) EXPECT_EQ(t, 2u);
  }
}

}  // namespace
}  // namespace mrdfs
