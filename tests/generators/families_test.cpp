// Unit tests of the families: the shape of each (edges, radius, degrees),
// portable seeded sampling pinned to exact values, reproducibility and
// uniformity of the random families.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <vector>

#include "brute_force.hpp"
#include "ports.hpp"
#include "mrdfs/generators/families.hpp"
#include "mrdfs/generators/random.hpp"

namespace mrdfs::generators {
namespace {

std::vector<std::size_t> degrees(const Graph& g) {
  std::vector<std::size_t> d;
  for (Vertex v = 0; v < g.vertex_count(); ++v) d.push_back(g.degree(v));
  return d;
}

std::size_t leaves(const Graph& g) {
  std::size_t count = 0;
  for (Vertex v = 0; v < g.vertex_count(); ++v)
    if (v != g.root() && g.degree(v) == 1) ++count;
  return count;
}

std::size_t max_degree(const Graph& g) {
  const auto d = degrees(g);
  return *std::max_element(d.begin(), d.end());
}

std::vector<std::pair<Vertex, Vertex>> edge_pairs(const Graph& g) {
  std::vector<std::pair<Vertex, Vertex>> pairs;
  for (const Edge& e : g.edges()) pairs.emplace_back(e.u, e.v);
  return pairs;
}

TEST(Families, PathHasNEdgesRadiusNAndDegreeAtMostTwo) {
  const Graph g = path(5);
  EXPECT_TRUE(g.is_tree());
  EXPECT_EQ(g.edge_count(), 5u);
  EXPECT_EQ(g.radius(), 5u);
  EXPECT_EQ(g.degree(0), 1u);
  EXPECT_EQ(max_degree(g), 2u);
  EXPECT_EQ(path(0).vertex_count(), 1u);
}

TEST(Families, StarHasNLeavesAtTheRoot) {
  const Graph g = star(4);
  EXPECT_EQ(g.edge_count(), 4u);
  EXPECT_EQ(g.radius(), 1u);
  EXPECT_EQ(g.degree(0), 4u);
  EXPECT_EQ(leaves(g), 4u);
}

TEST(Families, SpiderHasLegsOfEqualLength) {
  const Graph g = spider(3, 4);
  EXPECT_TRUE(g.is_tree());
  EXPECT_EQ(g.edge_count(), 12u);
  EXPECT_EQ(g.radius(), 4u);
  EXPECT_EQ(g.degree(0), 3u);
  EXPECT_EQ(leaves(g), 3u);
  for (Vertex v = 1; v < g.vertex_count(); ++v)
    if (g.degree(v) == 1) {
      EXPECT_EQ(g.depth(v), 4u);
    }
}

TEST(Families, CaterpillarIsASpineWithLegsOnEverySpineVertex) {
  const Graph g = caterpillar(4, 2);
  EXPECT_TRUE(g.is_tree());
  EXPECT_EQ(g.edge_count(), 4u + 5u * 2u);
  EXPECT_EQ(g.radius(), 5u);
  EXPECT_EQ(leaves(g), 10u);
  // Spine vertices 0..4: the ends have degree 3, the inner ones 4.
  EXPECT_EQ(g.degree(0), 3u);
  for (Vertex v = 1; v <= 3; ++v) EXPECT_EQ(g.degree(v), 4u);
  EXPECT_EQ(g.degree(4), 3u);
  // Without its leaves it is a path.
  for (Vertex v = 0; v < g.vertex_count(); ++v)
    if (g.degree(v) > 1) {
      EXPECT_LE(v, 4u);
    }
}

TEST(Families, FullNaryTreeHasNChildrenEverywhereAndAllLeavesAtRadius) {
  const Graph g = full_nary_tree(2, 3);
  EXPECT_EQ(g.edge_count(), 14u);
  EXPECT_EQ(g.radius(), 3u);
  EXPECT_EQ(g.degree(0), 2u);
  EXPECT_EQ(leaves(g), 8u);
  for (Vertex v = 1; v < g.vertex_count(); ++v) {
    if (g.degree(v) == 1) EXPECT_EQ(g.depth(v), 3u);
    else EXPECT_EQ(g.degree(v), 3u);
  }
  const Graph ternary = full_nary_tree(3, 2);
  EXPECT_EQ(ternary.edge_count(), 3u + 9u);
  EXPECT_EQ(full_nary_tree(4, 0).vertex_count(), 1u);
}

TEST(Families, CycleCompleteAndGridHaveTheirEdgeCountsAndRadii) {
  const Graph c6 = cycle(6);
  EXPECT_EQ(c6.edge_count(), 6u);
  EXPECT_EQ(c6.radius(), 3u);
  EXPECT_EQ(degrees(c6), std::vector<std::size_t>(6, 2));
  EXPECT_TRUE(c6.is_bipartite());
  EXPECT_FALSE(cycle(5).is_bipartite());

  const Graph k4 = complete_graph(4);
  EXPECT_EQ(k4.edge_count(), 6u);
  EXPECT_EQ(k4.radius(), 1u);
  EXPECT_EQ(degrees(k4), std::vector<std::size_t>(4, 3));

  const Graph g = grid(3, 2);
  EXPECT_EQ(g.vertex_count(), 6u);
  EXPECT_EQ(g.edge_count(), 7u);  // 2 rows of 2 + 3 columns of 1
  EXPECT_EQ(g.radius(), 3u);
  EXPECT_EQ(max_degree(g), 3u);
  EXPECT_TRUE(g.is_bipartite());
  EXPECT_EQ(grid(4, 4).edge_count(), 24u);
}

TEST(Families, GraphFamiliesListNeighboursInIncreasingLabel) {
  for (const Graph& g : {cycle(7), complete_graph(5), grid(4, 3), random_connected_graph(9, 15, 3)})
    EXPECT_TRUE(testing::ports_in_label_order(g));
  EXPECT_EQ(testing::neighbours_in_port_order(cycle(7), 0), (std::vector<Vertex>{1, 6}));
  EXPECT_EQ(testing::neighbours_in_port_order(grid(3, 2), 4), (std::vector<Vertex>{1, 3, 5}));
}

TEST(Families, TreeFamiliesPutTheParentEdgeAtPortZero) {
  for (const Graph& g : {spider(3, 3), caterpillar(3, 2), full_nary_tree(3, 2), long_tree(30, 3, 5),
                         wide_tree(30, 3, 5), random_labelled_tree(30, 5)}) {
    ASSERT_TRUE(g.is_tree());
    ASSERT_EQ(g.root(), 0u);
    EXPECT_TRUE(testing::ports_in_tree_order(g));
    for (Vertex v = 1; v < g.vertex_count(); ++v) EXPECT_EQ(g.parent_port(v), 0);
  }
  // Vertex 1 of the caterpillar: parent 0, then spine vertex 2, then its legs 6, 7.
  EXPECT_EQ(testing::neighbours_in_port_order(caterpillar(3, 2), 1), (std::vector<Vertex>{0, 2, 6, 7}));
}

TEST(PortableSampling, MersenneTwisterMatchesTheStandardsCheckValue) {
  RandomEngine engine;  // [rand.predef]: the 10000th output of the default seed
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ull);
}

TEST(PortableSampling, UniformBelowIsPinnedAndInRange) {
  RandomEngine engine(1);
  std::vector<std::uint64_t> drawn;
  for (int i = 0; i < 8; ++i) drawn.push_back(uniform_below(engine, 10));
  EXPECT_EQ(drawn, (std::vector<std::uint64_t>{8, 2, 0, 6, 4, 9, 8, 5}));
  RandomEngine other(7);
  EXPECT_EQ(uniform_below(other, 1), 0u);
  const std::uint64_t big = (std::uint64_t{1} << 63) + 1;  // rejects almost half the outputs
  for (int i = 0; i < 100; ++i) EXPECT_LT(uniform_below(other, big), big);
}

TEST(PortableSampling, UniformBelowIsUniform) {
  RandomEngine engine(2024);
  std::vector<int> counts(3, 0);
  for (int i = 0; i < 30000; ++i) ++counts[uniform_below(engine, 3)];
  for (int c : counts) EXPECT_NEAR(c, 10000, 300);  // 3.5 standard deviations
}

TEST(RandomFamilies, SeedsArePinnedToExactInstances) {
  EXPECT_EQ(edge_pairs(random_labelled_tree(6, 42)),
            (std::vector<std::pair<Vertex, Vertex>>{{0, 6}, {6, 4}, {6, 5}, {4, 3}, {5, 2}, {3, 1}}));
  EXPECT_EQ(edge_pairs(long_tree(12, 3, 42)),
            (std::vector<std::pair<Vertex, Vertex>>{{0, 1}, {0, 2}, {0, 3}, {1, 4}, {2, 5}, {3, 6},
                                                    {4, 10}, {5, 7}, {10, 11}, {7, 8}, {11, 12}, {8, 9}}));
  EXPECT_EQ(edge_pairs(wide_tree(12, 3, 42)),
            (std::vector<std::pair<Vertex, Vertex>>{{0, 1}, {0, 4}, {0, 5}, {0, 6}, {0, 7}, {1, 2},
                                                    {1, 12}, {5, 9}, {5, 10}, {5, 11}, {7, 8}, {2, 3}}));
  EXPECT_EQ(edge_pairs(random_connected_graph(6, 9, 42)),
            (std::vector<std::pair<Vertex, Vertex>>{
                {0, 1}, {0, 2}, {0, 4}, {0, 5}, {1, 3}, {2, 3}, {2, 4}, {3, 5}, {4, 5}}));
}

TEST(RandomFamilies, SameSeedSameInstanceOtherSeedOtherInstance) {
  EXPECT_EQ(long_tree(40, 3, 9), long_tree(40, 3, 9));
  EXPECT_EQ(wide_tree(40, 3, 9), wide_tree(40, 3, 9));
  EXPECT_EQ(random_labelled_tree(40, 9), random_labelled_tree(40, 9));
  EXPECT_EQ(random_connected_graph(12, 20, 9), random_connected_graph(12, 20, 9));
  std::set<std::uint64_t> codes;  // canonical forms, so these differ as rooted trees
  for (std::uint64_t seed = 1; seed <= 5; ++seed) codes.insert(testing::rooted_canonical_code(wide_tree(8, 3, seed)));
  EXPECT_GE(codes.size(), 3u);
  EXPECT_NE(random_labelled_tree(40, 1), random_labelled_tree(40, 2));
}

TEST(RandomFamilies, LongTreesHaveTheirBranchesAndRadiusNearEdgesOverBranches) {
  double total_radius = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Graph g = long_tree(60, 3, seed);
    ASSERT_TRUE(g.is_tree());
    EXPECT_EQ(g.edge_count(), 60u);
    EXPECT_EQ(g.degree(0), 3u);
    EXPECT_GE(g.radius(), 15u);  // e / branches = 20
    EXPECT_LE(g.radius(), 35u);
    total_radius += static_cast<double>(g.radius());
  }
  EXPECT_NEAR(total_radius / 20, 22.0, 4.0);
  EXPECT_EQ(long_tree(5, 5, 1), star(5));
}

TEST(RandomFamilies, WideTreesHaveExactlyTheirRadiusAndManyLeaves) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Graph g = wide_tree(100, 3, seed);
    ASSERT_TRUE(g.is_tree());
    EXPECT_EQ(g.edge_count(), 100u);
    EXPECT_EQ(g.radius(), 3u);
    EXPECT_GE(leaves(g), 50u);
  }
  EXPECT_EQ(wide_tree(2, 3, 1).radius(), 2u);  // min(radius, e)
  EXPECT_EQ(wide_tree(253, 1, 1), star(253));  // radius 1 fills the root
  EXPECT_EQ(wide_tree_capacity(1), 253u);
  EXPECT_EQ(wide_tree_capacity(2), 253u + 253u * 252u);
  const Graph full = wide_tree(wide_tree_capacity(2), 2, 1);
  EXPECT_EQ(max_degree(full), kMaxDegree);
}

TEST(RandomFamilies, PruferTreesAreUniformOverLabelledTrees) {
  // On 3 vertices there are 3 labelled trees, told apart by their centre.
  std::map<Vertex, int> centre;
  for (std::uint64_t seed = 1; seed <= 3000; ++seed) {
    const Graph g = random_labelled_tree(2, seed);
    for (Vertex v = 0; v < 3; ++v)
      if (g.degree(v) == 2) ++centre[v];
  }
  ASSERT_EQ(centre.size(), 3u);
  for (const auto& [v, count] : centre) EXPECT_NEAR(count, 1000, 100) << "centre " << v;  // 3.9 sd
}

TEST(RandomFamilies, RandomConnectedGraphsHaveTheirEdgesAndStayConnected) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Graph g = random_connected_graph(10, 20, seed);
    EXPECT_EQ(g.vertex_count(), 10u);
    EXPECT_EQ(g.edge_count(), 20u);
    EXPECT_EQ(g.root(), 0u);
    EXPECT_TRUE(testing::connected_by_brute_force(10, {g.edges().begin(), g.edges().end()}));
  }
  EXPECT_EQ(random_connected_graph(6, 15, 1), complete_graph(6));
  EXPECT_TRUE(random_connected_graph(7, 6, 1).is_tree());
  EXPECT_EQ(random_connected_graph(1, 0, 1).vertex_count(), 1u);
}

}  // namespace
}  // namespace mrdfs::generators
