// The layout of an instance (html/layout.hpp): the root on top, every vertex
// inside the view box, edge paths from centre to centre; planar graphs
// without a crossing, the others by Graphviz.
#include <gtest/gtest.h>

#include "mrdfs/html/layout.hpp"

#include <cmath>

namespace mrdfs::html {
namespace {

TEST(Layout, EdgesRunAwayFromTheRootAndLevelEdgesDoNotRank) {
  // A triangle rooted at 0 with a pendant vertex 3 at 2: edge 1-2 joins two vertices at depth 1.
  const Graph g = Graph::from_edges(4, {{1, 0}, {1, 2}, {0, 2}, {3, 2}});
  const std::string dot = layout_dot(g);
  EXPECT_NE(dot.find("  0 -- 1;"), std::string::npos) << dot;
  EXPECT_NE(dot.find("  1 -- 2 [constraint=false];"), std::string::npos) << dot;
  EXPECT_NE(dot.find("  2 -- 3;"), std::string::npos) << dot;
}

TEST(Layout, ATreeIsDrawnRootFirstWithEveryVertexInside) {
  // Root 0 with children 1, 2; 3 below 1.
  const Graph g = Graph::from_edges(4, {{0, 1}, {0, 2}, {1, 3}});
  const GraphLayout layout = layout_graph(g);
  ASSERT_EQ(layout.vertices.size(), 4u);
  ASSERT_EQ(layout.edges.size(), 3u);
  EXPECT_LT(layout.vertices[0].y, layout.vertices[1].y);
  EXPECT_DOUBLE_EQ(layout.vertices[1].y, layout.vertices[2].y);
  EXPECT_LT(layout.vertices[1].y, layout.vertices[3].y);
  for (const Point& p : layout.vertices) {
    EXPECT_GE(p.x - layout.vertex_radius, 0);
    EXPECT_GE(p.y - layout.vertex_radius, 0);
    EXPECT_LE(p.x + layout.vertex_radius, layout.width);
    EXPECT_LE(p.y + layout.vertex_radius, layout.height);
  }
  // Edge 2 (1-3) runs from the centre of 1 to the centre of 3.
  EXPECT_EQ(layout.edges[2].tail, 1u);
  EXPECT_EQ(layout.edges[2].head, 3u);
  const std::string& path = layout.edges[2].path;
  char start[64], end[64];
  std::snprintf(start, sizeof start, "M%.1f,%.1f ", layout.vertices[1].x, layout.vertices[1].y);
  std::snprintf(end, sizeof end, " L%.1f,%.1f", layout.vertices[3].x, layout.vertices[3].y);
  EXPECT_EQ(path.rfind(start, 0), 0u) << path;
  EXPECT_EQ(path.substr(path.size() - std::string(end).size()), end) << path;
  EXPECT_NE(path.find(" C"), std::string::npos) << "a B-spline in between";
}

TEST(Layout, AGraphWithCyclesIsLaidOutWithoutOverlaps) {
  const Graph k4 = Graph::from_edges(4, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}});
  const GraphLayout layout = layout_graph(k4);
  ASSERT_EQ(layout.edges.size(), 6u);
  for (std::size_t a = 0; a < 4; ++a)
    for (std::size_t b = a + 1; b < 4; ++b) {
      const double dx = layout.vertices[a].x - layout.vertices[b].x, dy = layout.vertices[a].y - layout.vertices[b].y;
      EXPECT_GT(dx * dx + dy * dy, 4 * layout.vertex_radius * layout.vertex_radius) << a << " and " << b << " overlap";
    }
}

// Returns true iff the segments ab and cd cross at a point inside both.
bool cross(Point a, Point b, Point c, Point d) {
  auto side = [](Point p, Point q, Point r) { return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x); };
  const double d1 = side(c, d, a), d2 = side(c, d, b), d3 = side(a, b, c), d4 = side(a, b, d);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// Returns the number of pairs of edges without a common end that cross.
std::size_t crossings(const Graph& g, const GraphLayout& layout) {
  std::size_t n = 0;
  for (EdgeId x = 0; x < g.edge_count(); ++x)
    for (EdgeId y = x + 1; y < g.edge_count(); ++y) {
      const Edge a = g.edge(x), b = g.edge(y);
      if (a.u == b.u || a.u == b.v || a.v == b.u || a.v == b.v) continue;
      n += cross(layout.vertices[a.u], layout.vertices[a.v], layout.vertices[b.u], layout.vertices[b.v]);
    }
  return n;
}

TEST(Layout, APlanarGraphIsDrawnWithoutCrossingsAndTheRootOnTop) {
  // Lemma 2's instance, graphs:n=5,index=46: K4 on 0, 2, 3, 4 and the pendant edge 4-1, rooted at 4.
  const Graph g = Graph::from_edges(5, {{0, 2}, {0, 3}, {0, 4}, {1, 4}, {2, 3}, {2, 4}, {3, 4}}, 4);
  const GraphLayout layout = layout_graph(g);
  EXPECT_EQ(layout.engine, "chrobak-payne");
  EXPECT_EQ(crossings(g, layout), 0u);
  for (Vertex v = 0; v < 5; ++v) {
    EXPECT_LE(layout.vertices[4].y, layout.vertices[v].y) << "the root is at the top";
    for (Vertex w = v + 1; w < 5; ++w)
      EXPECT_GE(std::hypot(layout.vertices[v].x - layout.vertices[w].x, layout.vertices[v].y - layout.vertices[w].y),
                3 * layout.vertex_radius) << v << " and " << w << " are too close";
    EXPECT_GE(layout.vertices[v].x - layout.vertex_radius, 0);
    EXPECT_LE(layout.vertices[v].x + layout.vertex_radius, layout.width);
    EXPECT_LE(layout.vertices[v].y + layout.vertex_radius, layout.height);
  }
  // Straight edges from the endpoint nearer the root.
  EXPECT_EQ(layout.edges[3].tail, 4u);
  EXPECT_EQ(layout.edges[3].path.find(" C"), std::string::npos) << layout.edges[3].path;
  // The 3 x 3 grid and the wheel are planar too.
  for (const Graph& planar : {Graph::from_edges(9, {{0, 1}, {1, 2}, {3, 4}, {4, 5}, {6, 7}, {7, 8}, {0, 3}, {3, 6},
                                                    {1, 4}, {4, 7}, {2, 5}, {5, 8}}),
                              Graph::from_edges(6, {{0, 1}, {0, 2}, {0, 3}, {0, 4}, {0, 5}, {1, 2}, {2, 3}, {3, 4},
                                                    {4, 5}, {5, 1}}, 1)}) {
    const GraphLayout l = layout_graph(planar);
    EXPECT_EQ(l.engine, "chrobak-payne");
    EXPECT_EQ(crossings(planar, l), 0u);
  }
}

TEST(Layout, TreesGoToDotAndGraphsThatAreNotPlanarToNeato) {
  EXPECT_EQ(layout_graph(Graph::from_edges(3, {{0, 1}, {0, 2}})).engine, "dot");
  std::vector<Edge> k5;
  for (Vertex u = 0; u < 5; ++u)
    for (Vertex v = u + 1; v < 5; ++v) k5.push_back({u, v});
  const GraphLayout layout = layout_graph(Graph::from_edges(5, k5));
  EXPECT_EQ(layout.engine, "neato");
  EXPECT_EQ(layout.edges.size(), 10u);
}

}  // namespace
}  // namespace mrdfs::html
