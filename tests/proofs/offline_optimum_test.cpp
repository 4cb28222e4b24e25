// The offline optimum: Z3 Optimize against an independent brute force (every
// k-tuple of root-containing subtrees whose union is the edge set) on every
// recursive tree with e <= 5 and k <= 3, and hand-checked values.
#include <gtest/gtest.h>

#include <algorithm>

#include "mrdfs/proofs/offline_optimum.hpp"

namespace mrdfs::proofs {
namespace {

// Every rooted subtree containing the root, as an edge bitmask (edge of vertex v = bit v-1;
// recursive_trees numbers vertices so that parent(v) < v and edge v-1 joins parent(v), v).
std::vector<unsigned> rooted_subtrees(const Graph& tree) {
  const unsigned e = static_cast<unsigned>(tree.edge_count());
  std::vector<unsigned> parent(e + 1, 0);
  for (EdgeId id = 0; id < e; ++id) parent[tree.edge(id).v] = tree.edge(id).u;
  std::vector<unsigned> result;
  for (unsigned mask = 0; mask < (1u << e); ++mask) {
    bool closed = true;
    for (unsigned v = 1; v <= e && closed; ++v)
      if ((mask >> (v - 1) & 1) && parent[v] != 0 && !(mask >> (parent[v] - 1) & 1)) closed = false;
    if (closed) result.push_back(mask);
  }
  return result;
}

unsigned cover_brute_force(const Graph& tree, unsigned k) {
  const std::vector<unsigned> subtrees = rooted_subtrees(tree);
  const unsigned all = (1u << tree.edge_count()) - 1;
  unsigned best = ~0u;
  std::vector<std::size_t> pick(k, 0);
  while (true) {
    unsigned cover = 0, longest = 0;
    for (std::size_t p : pick) {
      cover |= subtrees[p];
      longest = std::max(longest, 2u * static_cast<unsigned>(__builtin_popcount(subtrees[p])));
    }
    if (cover == all) best = std::min(best, longest);
    std::size_t i = 0;
    for (; i < k; ++i) {
      if (++pick[i] < subtrees.size()) break;
      pick[i] = 0;
    }
    if (i == k) break;
  }
  return best;
}

TEST(OfflineOptimum, Z3EqualsBothBruteForcesOnAllSmallTrees) {
  for (unsigned e = 1; e <= 5; ++e)
    for (const Graph& tree : recursive_trees(e))
      for (unsigned k = 1; k <= 3; ++k) {
        const OfflineOptimum z = offline_optimum_z3(tree, k, 30000);
        ASSERT_EQ(z.verdict, Verdict::proved);
        const unsigned expected = cover_brute_force(tree, k);
        EXPECT_EQ(z.steps, expected) << "e=" << e << " k=" << k;
        EXPECT_EQ(offline_optimum_brute_force(tree, k), expected) << "e=" << e << " k=" << k;
        EXPECT_GE(z.steps * k, 2 * e);
        EXPECT_GE(z.steps, 2 * tree.radius());
      }
}

TEST(OfflineOptimum, HandCheckedValues) {
  // Path of 3 edges: every robot that reaches the end walks 6 steps.
  const Graph path = Graph::from_edges(4, {{0, 1}, {1, 2}, {2, 3}});
  EXPECT_EQ(offline_optimum_z3(path, 2, 30000).steps, 6u);
  // Star with 4 leaves and 2 robots: two leaves each, 4 steps.
  const Graph star = Graph::from_edges(5, {{0, 1}, {0, 2}, {0, 3}, {0, 4}});
  EXPECT_EQ(offline_optimum_z3(star, 2, 30000).steps, 4u);
  EXPECT_EQ(offline_optimum_z3(star, 3, 30000).steps, 4u);
  EXPECT_EQ(offline_optimum_z3(star, 1, 30000).steps, 8u);
  // Spider with legs 1 and 3, 2 robots: the long leg alone costs 6.
  const Graph spider = Graph::from_edges(5, {{0, 1}, {0, 2}, {2, 3}, {3, 4}});
  const OfflineOptimum s = offline_optimum_z3(spider, 2, 30000);
  EXPECT_EQ(s.steps, 6u);
  EXPECT_EQ(s.owner.size(), 4u);
}

TEST(OfflineOptimum, RecursiveTreesCountIsEFactorial) {
  EXPECT_EQ(recursive_trees(1).size(), 1u);
  EXPECT_EQ(recursive_trees(3).size(), 6u);
  EXPECT_EQ(recursive_trees(4).size(), 24u);
}

TEST(OfflineOptimum, ClaimProvedOnTreesUpToFourEdges) {
  const ProofResult r = check_offline_optimum(4, 3, 30000);
  EXPECT_EQ(r.verdict, Verdict::proved) << r.detail;
}

}  // namespace
}  // namespace mrdfs::proofs
