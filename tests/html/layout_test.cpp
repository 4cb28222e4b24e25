// The Graphviz layout of an instance (html/layout.hpp): the root on top,
// every vertex inside the view box, edge paths from centre to centre.
#include <gtest/gtest.h>

#include "mrdfs/html/layout.hpp"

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

}  // namespace
}  // namespace mrdfs::html
