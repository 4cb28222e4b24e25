// The rooted, ported graph: construction, ports, and rejected input.
#include "mrdfs/model/graph.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "mrdfs/model/errors.hpp"

namespace mrdfs {
namespace {

using ::testing::HasSubstr;

TEST(Graph, PortsFollowTheOrderOfTheEdgeList) {
  // Vertex 0's edges are listed as (0,2), (1,0), (0,3): ports 0, 1, 2.
  Graph g = Graph::from_edges(4, {{0, 2}, {1, 0}, {0, 3}});
  EXPECT_EQ(g.degree(0), 3u);
  EXPECT_EQ(g.target(0, 0).neighbour, 2u);
  EXPECT_EQ(g.target(0, 1).neighbour, 1u);
  EXPECT_EQ(g.target(0, 2).neighbour, 3u);
  EXPECT_EQ(g.target(0, 1).edge, 1u);
  EXPECT_EQ(g.target(0, 1).back, 0u);  // (1,0) is vertex 1's only edge
  EXPECT_EQ(g.port_of(2, 3), 0u);
  EXPECT_EQ(g.port_of(2, 0), 2u);
  for (Vertex v = 0; v < 4; ++v)
    for (Port p = 0; p < g.degree(v); ++p) {
      const PortTarget& t = g.target(v, p);
      EXPECT_EQ(g.target(t.neighbour, t.back).neighbour, v);
    }
}

TEST(Graph, RadiusDepthAndTreeShape) {
  Graph g = Graph::from_edges(5, {{0, 1}, {1, 2}, {2, 3}, {0, 4}});
  EXPECT_TRUE(g.is_tree());
  EXPECT_EQ(g.radius(), 3u);
  EXPECT_EQ(g.depth(3), 3u);
  EXPECT_EQ(g.parent_port(2), g.port_of(1, 2));
  EXPECT_EQ(g.parent_port(0), kNoPort);
  Graph rerooted = g.with_root(3);
  EXPECT_EQ(rerooted.radius(), 4u);
}

TEST(Graph, BipartiteDetectsOddCycles) {
  EXPECT_TRUE(Graph::from_edges(4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}).is_bipartite());
  EXPECT_FALSE(Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}}).is_bipartite());
}

TEST(Graph, RejectsSelfLoopsWithTheEdgeNamed) {
  try {
    Graph::from_edges(3, {{0, 1}, {2, 2}}, 0, "g.txt");
    FAIL() << "a self-loop was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("g.txt: edge 2 (2 2): self-loop"));
  }
}

TEST(Graph, RejectsMultiEdges) {
  EXPECT_THROW(Graph::from_edges(2, {{0, 1}, {1, 0}}), InputError);
  try {
    Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 1}});
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("edge 3 (2 1): repeated edge"));
  }
}

TEST(Graph, RejectsDisconnectedGraphsNamingAnUnreachableVertex) {
  try {
    Graph::from_edges(4, {{0, 1}, {2, 3}});
    FAIL() << "a disconnected graph was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("disconnected: vertex 2 cannot be reached from root 0"));
  }
}

TEST(Graph, RejectsBadRootsAndEndpoints) {
  EXPECT_THROW(Graph::from_edges(2, {{0, 1}}, 2), InputError);
  EXPECT_THROW(Graph::from_edges(2, {{0, 5}}), InputError);
  EXPECT_THROW(Graph::from_edges(0, {}), InputError);
}

TEST(Graph, RejectsDegreeAboveTheModelLimit) {
  std::vector<Edge> star;
  for (Vertex v = 1; v <= 254; ++v) star.push_back({0, v});
  EXPECT_THROW(Graph::from_edges(255, star), ModelLimit);
  star.pop_back();
  EXPECT_EQ(Graph::from_edges(254, star).degree(0), 253u);
}

}  // namespace
}  // namespace mrdfs
