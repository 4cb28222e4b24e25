// Exhaustive tests of the rooted connected graphs: the counts of OEIS A126100,
// no two rooted graphs isomorphic (brute-force canonical forms with the root
// fixed, not nauty), the filters against every labelled graph, and the graph
// port convention.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "brute_force.hpp"
#include "ports.hpp"
#include "mrdfs/generators/instances.hpp"
#include "mrdfs/generators/rooted_graphs.hpp"

namespace mrdfs::generators {
namespace {

// OEIS A126100: rooted connected graphs on n vertices, n = 1..8.
const std::vector<std::uint64_t> kRootedGraphs = {0, 1, 1, 3, 11, 58, 407, 4306, 72489};

TEST(RootedGraphs, CountsMatchA126100ForOneToSevenVertices) {
  for (std::size_t n = 1; n <= 7; ++n) {
    InstanceSource source = InstanceSource::parse({"graphs:n=" + std::to_string(n)});
    EXPECT_EQ(source.count(), kRootedGraphs[n]) << "n=" << n;
    std::uint64_t streamed = 0;
    for (Instance instance; source.next(instance); ++streamed) ASSERT_EQ(instance.graph.vertex_count(), n);
    EXPECT_EQ(streamed, kRootedGraphs[n]) << "n=" << n;
  }
}

TEST(RootedGraphs, NoTwoRootedGraphsAreIsomorphicUpToSevenVertices) {
  InstanceSource source = InstanceSource::parse({"graphs:n=1..7"});
  std::set<std::uint64_t> codes;
  std::uint64_t streamed = 0;
  for (Instance instance; source.next(instance); ++streamed)
    EXPECT_TRUE(codes.insert(testing::rooted_canonical_code(instance.graph)).second) << instance.name;
  EXPECT_EQ(streamed, 1 + 1 + 3 + 11 + 58 + 407 + 4306u);
  EXPECT_EQ(codes.size(), streamed);
}

TEST(RootedGraphs, PortsListNeighboursInIncreasingLabel) {
  InstanceSource source = InstanceSource::parse({"graphs:n=5"});
  std::size_t checked = 0;
  for (Instance instance; source.next(instance); ++checked)
    EXPECT_TRUE(testing::ports_in_label_order(instance.graph)) << instance.name;
  EXPECT_EQ(checked, 58u);
}

TEST(RootedGraphs, RootsOfOneGraphAreItsOrbitRepresentativesInIncreasingOrder) {
  // The path on 3 vertices has two orbits, {0, 2} and {1} in some labelling;
  // the triangle has one. So n=3 gives 2 + 1 rooted graphs.
  RootedGraphEnumerator graphs(3);
  std::map<std::uint64_t, std::vector<Vertex>> roots;
  while (graphs.advance()) roots[graphs.graph_number()].push_back(graphs.root());
  ASSERT_EQ(roots.size(), 2u);
  std::vector<std::size_t> sizes;
  for (const auto& [number, list] : roots) {
    sizes.push_back(list.size());
    EXPECT_TRUE(std::is_sorted(list.begin(), list.end()));
  }
  EXPECT_EQ(sizes, (std::vector<std::size_t>{2, 1}));
}

// Every rooted connected graph on n vertices by brute force, as canonical
// codes, with the graph's edge count, bipartiteness and tree-ness.
struct BruteForceRootedGraph {
  std::size_t edges;
  bool bipartite;
};

std::map<std::uint64_t, BruteForceRootedGraph> all_rooted_graphs(std::size_t n) {
  std::vector<Edge> pairs;
  for (Vertex b = 1; b < n; ++b)
    for (Vertex a = 0; a < b; ++a) pairs.push_back(Edge{a, b});
  std::map<std::uint64_t, BruteForceRootedGraph> all;
  for (std::uint64_t mask = 0; mask < (std::uint64_t{1} << pairs.size()); ++mask) {
    std::vector<Edge> edges;
    for (std::size_t i = 0; i < pairs.size(); ++i)
      if ((mask >> i) & 1) edges.push_back(pairs[i]);
    if (!testing::connected_by_brute_force(n, edges)) continue;
    const bool bipartite = testing::bipartite_by_brute_force(n, edges);
    for (Vertex root = 0; root < n; ++root)
      all.emplace(testing::rooted_canonical_code(n, edges, root), BruteForceRootedGraph{edges.size(), bipartite});
  }
  return all;
}

// The canonical codes of what a spec streams; fails on a repeated instance.
std::set<std::uint64_t> streamed_codes(const std::string& spec) {
  std::set<std::uint64_t> codes;
  InstanceSource source = InstanceSource::parse({spec});
  for (Instance instance; source.next(instance);)
    EXPECT_TRUE(codes.insert(testing::rooted_canonical_code(instance.graph)).second) << spec << " " << instance.name;
  return codes;
}

TEST(RootedGraphs, FiltersAgreeWithBruteForceUpToFiveVertices) {
  for (std::size_t n = 1; n <= 5; ++n) {
    const auto all = all_rooted_graphs(n);
    ASSERT_EQ(all.size(), kRootedGraphs[n]) << "brute force itself, n=" << n;
    auto expect = [&](const std::string& flags, auto keep) {
      std::set<std::uint64_t> expected;
      for (const auto& [code, graph] : all)
        if (keep(graph)) expected.insert(code);
      const std::string spec = "graphs:n=" + std::to_string(n) + flags;
      EXPECT_EQ(streamed_codes(spec), expected) << spec;
      EXPECT_EQ(InstanceSource::parse({spec}).count(), expected.size()) << spec;
    };
    expect("", [](const auto&) { return true; });
    expect(",bipartite", [](const auto& g) { return g.bipartite; });
    expect(",nonbipartite", [](const auto& g) { return !g.bipartite; });
    expect(",nontree", [n](const auto& g) { return g.edges != n - 1; });
    expect(",nontree,bipartite", [n](const auto& g) { return g.edges != n - 1 && g.bipartite; });
    for (std::size_t m = 0; m <= n * (n - 1) / 2; ++m)
      expect(",edges=" + std::to_string(m), [m](const auto& g) { return g.edges == m; });
    expect(",edges=4..6", [](const auto& g) { return g.edges >= 4 && g.edges <= 6; });
  }
}

std::vector<std::string> streamed_names(const std::string& spec) {
  std::vector<std::string> names;
  InstanceSource source = InstanceSource::parse({spec});
  for (Instance instance; source.next(instance);) names.push_back(instance.name);
  return names;
}

TEST(RootedGraphs, AFilterOverARangeOfVerticesStreamsEachVertexCountInTurn) {
  // The filter's verdict is kept per connected graph; it must not leak from the
  // last graph of one n to the first of the next (both may be graph 0).
  for (const std::string filter : {",edges=1", ",edges=2..4", ",nontree", ",nonbipartite", ",bipartite"}) {
    std::vector<std::string> each;
    for (int n = 1; n <= 5; ++n)
      for (const std::string& name : streamed_names("graphs:n=" + std::to_string(n) + filter)) each.push_back(name);
    EXPECT_EQ(streamed_names("graphs:n=1..5" + filter), each) << filter;
  }
  EXPECT_EQ(streamed_names("graphs:n=2..3,edges=1"), (std::vector<std::string>{"graphs:n=2,index=0"}));
}

TEST(RootedGraphs, EdgeCountFiltersPartitionSixAndSevenVertices) {
  for (std::size_t n = 6; n <= 7; ++n) {
    std::uint64_t total = 0;
    for (std::size_t m = n - 1; m <= n * (n - 1) / 2; ++m) {
      const auto count = InstanceSource::parse({"graphs:n=" + std::to_string(n) + ",edges=" + std::to_string(m)}).count();
      ASSERT_TRUE(count.has_value());
      total += *count;
    }
    EXPECT_EQ(total, kRootedGraphs[n]);
  }
}

TEST(RootedGraphs, NontreeLeavesOutExactlyTheRootedTrees) {
  // Rooted trees on n vertices are rooted trees with n-1 edges: A000081(n).
  const std::vector<std::uint64_t> trees = {0, 1, 1, 2, 4, 9, 20, 48};
  for (std::size_t n = 1; n <= 7; ++n)
    EXPECT_EQ(InstanceSource::parse({"graphs:n=" + std::to_string(n) + ",nontree"}).count(),
              kRootedGraphs[n] - trees[n])
        << "n=" << n;
}

TEST(RootedGraphs, NamesGiveThePositionInTheUnfilteredOrder) {
  std::vector<std::string> names;
  InstanceSource all = InstanceSource::parse({"graphs:n=4"});
  for (Instance instance; all.next(instance);) names.push_back(instance.name);
  ASSERT_EQ(names.size(), 11u);
  for (std::size_t i = 0; i < names.size(); ++i) EXPECT_EQ(names[i], "graphs:n=4,index=" + std::to_string(i));
  InstanceSource filtered = InstanceSource::parse({"graphs:n=4,nontree"});
  for (Instance instance; filtered.next(instance);) {
    EXPECT_FALSE(instance.graph.is_tree());
    EXPECT_EQ(single_instance(instance.name), instance.graph) << instance.name;
  }
}

}  // namespace
}  // namespace mrdfs::generators
