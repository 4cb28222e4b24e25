// The exact offline optimum OPT_k (model/optimum.hpp): hand-computed trees,
// and every small rooted tree against a brute force written here, which tries
// every owner robot for every edge (k^e assignments) and shares nothing with
// the leaf search it checks.
#include "mrdfs/model/optimum.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <map>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs {
namespace {

using test::path;
using test::tree_from_parents;

Vertex parent_of(const Graph& tree, Vertex v) { return tree.target(v, tree.parent_port(v)).neighbour; }

// Per edge id, the set of edge ids on the path from the root down to and including it.
std::vector<std::uint64_t> root_path_masks(const Graph& tree) {
  std::vector<std::uint64_t> mask(tree.edge_count(), 0);
  for (Vertex v = 0; v < tree.vertex_count(); ++v) {
    if (v == tree.root()) continue;
    const EdgeId below = tree.target(v, tree.parent_port(v)).edge;
    for (Vertex u = v; u != tree.root(); u = parent_of(tree, u))
      mask[below] |= std::uint64_t{1} << tree.target(u, tree.parent_port(u)).edge;
  }
  return mask;
}

// Returns 2 max_i |S_i| where S_i is the root closure of the edges owned by robot i.
std::uint32_t longest_walk(const Graph& tree, std::size_t robots, const std::vector<std::uint32_t>& owner) {
  const std::vector<std::uint64_t> mask = root_path_masks(tree);
  std::vector<std::uint64_t> held(robots, 0);
  for (EdgeId id = 0; id < owner.size(); ++id) held[owner[id]] |= mask[id];
  int longest = 0;
  for (std::uint64_t h : held) longest = std::max(longest, std::popcount(h));
  return 2 * static_cast<std::uint32_t>(longest);
}

// Returns OPT_k by trying every owner robot for every edge.
std::uint32_t brute_force(const Graph& tree, std::size_t robots) {
  const std::vector<std::uint64_t> mask = root_path_masks(tree);
  const std::size_t e = tree.edge_count();
  std::vector<std::size_t> owner(e, 0);
  std::vector<std::uint64_t> held(robots);
  int best = static_cast<int>(e);
  while (true) {
    std::fill(held.begin(), held.end(), 0);
    for (std::size_t id = 0; id < e; ++id) held[owner[id]] |= mask[id];
    int longest = 0;
    for (std::uint64_t h : held) longest = std::max(longest, std::popcount(h));
    best = std::min(best, longest);
    std::size_t id = 0;
    for (; id < e; ++id) {
      if (++owner[id] < robots) break;
      owner[id] = 0;
    }
    if (id == e) break;
  }
  return 2 * static_cast<std::uint32_t>(best);
}

// The shape of the subtree below v, as a canonical string (children sorted).
std::string shape(const Graph& tree, Vertex v) {
  std::vector<std::string> children;
  for (std::size_t p = 0; p < tree.degree(v); ++p)
    if (static_cast<Port>(p) != tree.parent_port(v))
      children.push_back(shape(tree, tree.target(v, static_cast<Port>(p)).neighbour));
  std::sort(children.begin(), children.end());
  std::string out = "(";
  for (const std::string& c : children) out += c;
  return out + ")";
}

// Brute-force optima by shape and k, so each shape is brute-forced once.
class BruteForceTable {
 public:
  std::uint32_t operator()(const Graph& tree, std::size_t robots) {
    auto [it, fresh] = table_.try_emplace({shape(tree, tree.root()), robots}, 0);
    if (fresh) it->second = brute_force(tree, robots);
    return it->second;
  }

 private:
  std::map<std::pair<std::string, std::size_t>, std::uint32_t> table_;
};

// Every rooted tree with `edges` edges given by a parent array p(v) < v.
std::vector<Graph> recursive_trees(std::size_t edges) {
  std::vector<Graph> trees;
  std::vector<Vertex> parent(edges, 0);  // parent[v-1] < v
  while (true) {
    trees.push_back(tree_from_parents(parent));
    std::size_t v = 1;
    for (; v <= edges; ++v) {
      if (++parent[v - 1] < v) break;
      parent[v - 1] = 0;
    }
    if (v > edges) break;
  }
  return trees;
}

// Expects `result` to be OPT_k = `expected` with an owner table that is a cover of that cost.
void expect_optimum(const Graph& tree, std::size_t robots, const OfflineOptimum& result,
                    std::uint32_t expected) {
  ASSERT_EQ(result.steps, expected);
  ASSERT_EQ(result.owner.size(), tree.edge_count());
  for (std::uint32_t robot : result.owner) ASSERT_LT(robot, robots);
  ASSERT_EQ(longest_walk(tree, robots, result.owner), result.steps);
}

// A spider: `legs` legs of the given lengths from root 0.
Graph spider(const std::vector<std::size_t>& legs) {
  std::vector<Edge> e;
  Vertex next = 1;
  for (std::size_t length : legs)
    for (std::size_t i = 0; i < length; ++i, ++next) e.push_back({i == 0 ? Vertex{0} : next - 1, next});
  return Graph::from_edges(next, e);
}

Graph star(std::size_t leaves) { return spider(std::vector<std::size_t>(leaves, 1)); }

TEST(OfflineOptimum, OneRobotWalksEveryEdgeTwice) {
  for (const Graph& tree : {path(5), star(6), spider({1, 2, 3}), tree_from_parents({0, 1, 1, 0, 4, 4, 2})}) {
    const OfflineOptimum result = offline_optimum(tree, 1);
    expect_optimum(tree, 1, result, static_cast<std::uint32_t>(2 * tree.edge_count()));
    EXPECT_EQ(result.owner, std::vector<std::uint32_t>(tree.edge_count(), 0));
  }
}

TEST(OfflineOptimum, PathTakesTwiceItsLengthForEveryK) {
  for (std::size_t length = 1; length <= 6; ++length)
    for (std::size_t k = 1; k <= 5; ++k)
      expect_optimum(path(length), k, offline_optimum(path(length), k), static_cast<std::uint32_t>(2 * length));
}

TEST(OfflineOptimum, StarSplitsItsLeavesEvenly) {
  // Every walk on a star is a set of leaves, two steps each: 2 ceil(m/k).
  for (std::size_t m = 1; m <= 9; ++m)
    for (std::size_t k = 1; k <= 5; ++k)
      expect_optimum(star(m), k, offline_optimum(star(m), k), static_cast<std::uint32_t>(2 * ((m + k - 1) / k)));
}

TEST(OfflineOptimum, MoreRobotsThanLeaves) {
  // Three legs of length 1, 2, 3 and ten robots: one robot per leg, the longest 2 * 3.
  expect_optimum(spider({1, 2, 3}), 10, offline_optimum(spider({1, 2, 3}), 10), 6);
}

TEST(OfflineOptimum, Theorem3TreeTakesFourT) {
  // Theorem 3's tree: branches of length t, t and 2t at the root (e = 4t, r = 2t).
  // One robot walks both short branches (2t edges), the other the long one
  // (2t edges): 4t steps, which meets the lower bound max(2e/k, 2r) = 4t.
  for (std::size_t t = 1; t <= 4; ++t) {
    const Graph tree = spider({t, t, 2 * t});
    expect_optimum(tree, 2, offline_optimum(tree, 2), static_cast<std::uint32_t>(4 * t));
  }
}

TEST(OfflineOptimum, SharedTrunkKeepsTheOptimumAboveTheLowerBound) {
  // Edge root-a, then a has leaves b, c, d (e = 4, r = 2). With k = 2 the lower
  // bound is max(2e/k, 2r) = 4, but one robot gets two of the three leaves and
  // then holds root-a and two leaf edges: 3 edges, 6 steps ({a,b,c} and {a,d}).
  // With k = 3 each robot takes one leaf (2 edges): 4 steps; with k = 1, 2e = 8.
  const Graph tree = tree_from_parents({0, 1, 1, 1});
  expect_optimum(tree, 1, offline_optimum(tree, 1), 8);
  expect_optimum(tree, 2, offline_optimum(tree, 2), 6);
  expect_optimum(tree, 3, offline_optimum(tree, 3), 4);
  // A trunk of length 2 with four leaves (e = 6, r = 3, bound max(6, 6) = 6):
  // with k = 2 each robot needs the trunk and two leaves, 4 edges: 8 steps.
  const Graph longer = tree_from_parents({0, 1, 2, 2, 2, 2});
  expect_optimum(longer, 2, offline_optimum(longer, 2), 8);
}

TEST(OfflineOptimum, TreeWithoutEdgesTakesNoTime) {
  const OfflineOptimum result = offline_optimum(Graph::from_edges(1, {}), 3);
  EXPECT_EQ(result.steps, 0u);
  EXPECT_TRUE(result.owner.empty());
}

TEST(OfflineOptimum, RejectsGraphsThatAreNotTreesAndZeroRobots) {
  const Graph triangle = Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}});
  EXPECT_THROW(offline_optimum(triangle, 2), InputError);
  EXPECT_THROW(offline_optimum(path(3), 0), InputError);
}

TEST(OfflineOptimum, EqualsBruteForceOnEveryRecursiveTreeUpToSevenEdges) {
  BruteForceTable brute;
  for (std::size_t e = 1; e <= 7; ++e)
    for (const Graph& tree : recursive_trees(e))
      for (std::size_t k = 1; k <= 4; ++k) {
        SCOPED_TRACE("e=" + std::to_string(e) + " k=" + std::to_string(k) + " shape " + shape(tree, tree.root()));
        expect_optimum(tree, k, offline_optimum(tree, k), brute(tree, k));
        if (testing::Test::HasFatalFailure()) return;
      }
}

TEST(OfflineOptimum, EqualsBruteForceOnEveryRecursiveTreeWithEightEdges) {
  BruteForceTable brute;
  for (const Graph& tree : recursive_trees(8))
    for (std::size_t k = 2; k <= 3; ++k) {
      SCOPED_TRACE("k=" + std::to_string(k) + " shape " + shape(tree, tree.root()));
      expect_optimum(tree, k, offline_optimum(tree, k), brute(tree, k));
      if (testing::Test::HasFatalFailure()) return;
    }
}

TEST(OfflineOptimum, EqualsBruteForceForEveryRootAndEdgeOrder) {
  // Labelled trees list their edges in every order and the root is moved to
  // every vertex, so edge ids and ports differ from the DFS order of the leaves.
  BruteForceTable brute;
  for (const Graph& labelled : test::all_labelled_trees(6))
    for (Vertex root = 0; root < labelled.vertex_count(); ++root) {
      const Graph tree = labelled.with_root(root);
      for (std::size_t k = 1; k <= 3; ++k) {
        SCOPED_TRACE("root " + std::to_string(root) + " k=" + std::to_string(k));
        expect_optimum(tree, k, offline_optimum(tree, k), brute(tree, k));
        if (testing::Test::HasFatalFailure()) return;
      }
    }
}

}  // namespace
}  // namespace mrdfs
