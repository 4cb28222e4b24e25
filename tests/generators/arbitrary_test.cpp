// Property tests of the RapidCheck generators (mrdfs::generators_rc): what
// they generate is a rooted tree or a connected graph of the promised size,
// and every shrink is one again and strictly smaller.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "brute_force.hpp"
#include "mrdfs/generators/rapidcheck.hpp"

namespace mrdfs::generators {
namespace {

std::vector<Edge> edge_vector(const Graph& g) { return {g.edges().begin(), g.edges().end()}; }

std::size_t leaves(const Graph& g) {
  std::size_t count = 0;
  for (Vertex v = 0; v < g.vertex_count(); ++v)
    if (v != g.root() && g.degree(v) == 1) ++count;
  return count;
}

RC_GTEST_PROP(RootedTreeGen, GeneratesTreesRootedAtZeroWithinTheSize, ()) {
  const int size = *rc::gen::inRange(0, 60);
  const Graph tree = *rc::gen::resize(size, gen::rooted_tree());
  RC_ASSERT(tree.is_tree());
  RC_ASSERT(tree.root() == 0u);
  RC_ASSERT(tree.edge_count() <= static_cast<std::size_t>(size));
  RC_ASSERT(testing::connected_by_brute_force(tree.vertex_count(), edge_vector(tree)));
}

RC_GTEST_PROP(RootedTreeGen, EveryShrinkIsASmallerTreeRootedAtZero, (std::uint64_t seed)) {
  const rc::Shrinkable<Graph> shrinkable = gen::rooted_tree()(rc::Random(seed), 40);
  const Graph tree = shrinkable.value();
  std::size_t shrinks = 0;
  for (const rc::Shrinkable<Graph>& smaller : shrinkable.shrinks()) {
    const Graph g = smaller.value();
    RC_ASSERT(g.is_tree());
    RC_ASSERT(g.root() == 0u);
    RC_ASSERT(g.vertex_count() < tree.vertex_count());
    ++shrinks;
  }
  // One subtree removal per non-root vertex, one contraction per inner one.
  std::size_t inner = 0;
  for (Vertex v = 1; v < tree.vertex_count(); ++v) inner += tree.degree(v) > 1 ? 1 : 0;
  RC_ASSERT(shrinks == tree.vertex_count() - 1 + inner);
}

RC_GTEST_PROP(RootedConnectedGraphGen, GeneratesConnectedGraphsWithinTheSize, ()) {
  const int size = *rc::gen::inRange(1, 40);
  const Graph g = *rc::gen::resize(size, gen::rooted_connected_graph());
  RC_ASSERT(g.vertex_count() <= static_cast<std::size_t>(size));
  RC_ASSERT(g.edge_count() + 1 >= g.vertex_count());
  RC_ASSERT(g.edge_count() <= g.vertex_count() - 1 + static_cast<std::size_t>(size));
  RC_ASSERT(g.root() < g.vertex_count());
  RC_ASSERT(testing::connected_by_brute_force(g.vertex_count(), edge_vector(g)));
}

RC_GTEST_PROP(RootedConnectedGraphGen, EveryShrinkStaysConnectedAndLosesAVertexOrAnEdge, (std::uint64_t seed)) {
  const rc::Shrinkable<Graph> shrinkable = gen::rooted_connected_graph()(rc::Random(seed), 20);
  const Graph g = shrinkable.value();
  for (const rc::Shrinkable<Graph>& smaller : shrinkable.shrinks()) {
    const Graph s = smaller.value();
    RC_ASSERT(testing::connected_by_brute_force(s.vertex_count(), edge_vector(s)));
    RC_ASSERT(s.root() < s.vertex_count());
    const bool lost_vertex = s.vertex_count() + 1 == g.vertex_count() && s.edge_count() < g.edge_count();
    const bool lost_edge = s.vertex_count() == g.vertex_count() && s.edge_count() + 1 == g.edge_count();
    RC_ASSERT(lost_vertex || lost_edge);
  }
}

// Shrinks greedily the way RapidCheck does: the first shrink that still fails.
template <typename Fails>
Graph shrink_to_minimum(rc::Shrinkable<Graph> shrinkable, Fails fails) {
  for (bool progressed = true; progressed;) {
    progressed = false;
    for (const rc::Shrinkable<Graph>& smaller : shrinkable.shrinks())
      if (fails(smaller.value())) {
        shrinkable = smaller;
        progressed = true;
        break;
      }
  }
  return shrinkable.value();
}

TEST(RootedTreeGen, ACounterexampleShrinksToTheSmallestOne) {
  // The claim "a tree has at most two leaves" fails first on the star with 3 leaves.
  const auto fails = [](const Graph& t) { return leaves(t) >= 3; };
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const rc::Shrinkable<Graph> start = gen::rooted_tree()(rc::Random(seed), 60);
    if (!fails(start.value())) continue;
    ++found;
    const Graph minimum = shrink_to_minimum(start, fails);
    EXPECT_EQ(minimum.edge_count(), 3u) << "seed " << seed;
    EXPECT_EQ(minimum.degree(0), 3u) << "seed " << seed;
  }
  EXPECT_GE(found, 20);
}

TEST(RootedConnectedGraphGen, ACounterexampleShrinksToTheSmallestOne) {
  // The claim "a graph has no cycle" fails first on a triangle.
  const auto fails = [](const Graph& g) { return !g.is_tree(); };
  int found = 0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const rc::Shrinkable<Graph> start = gen::rooted_connected_graph()(rc::Random(seed), 30);
    if (!fails(start.value())) continue;
    ++found;
    const Graph minimum = shrink_to_minimum(start, fails);
    EXPECT_EQ(minimum.vertex_count(), 3u) << "seed " << seed;
    EXPECT_EQ(minimum.edge_count(), 3u) << "seed " << seed;
  }
  EXPECT_GE(found, 20);
}

}  // namespace
}  // namespace mrdfs::generators
