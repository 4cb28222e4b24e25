// The deterministic families: path, star, spider, caterpillar, full N-ary
// tree, cycle, complete graph, grid (docs/generators.md, "Families"). Trees are
// built from a parent array, graphs from an edge set; the port conventions do
// the ordering.
#include <string>
#include <vector>

#include "mrdfs/generators/families.hpp"
#include "mrdfs/generators/port_conventions.hpp"

namespace mrdfs::generators {

namespace {

Vertex vertex(std::size_t v) { return static_cast<Vertex>(v); }

}  // namespace

Graph path(std::size_t edges) {
  std::vector<Vertex> parent(edges + 1, 0);
  for (std::size_t v = 1; v <= edges; ++v) parent[v] = vertex(v - 1);
  return rooted_tree_from_parents(parent, 0, "path:n=" + std::to_string(edges));
}

Graph star(std::size_t leaves) {
  return rooted_tree_from_parents(std::vector<Vertex>(leaves + 1, 0), 0,
                                  "star:n=" + std::to_string(leaves));
}

Graph spider(std::size_t legs, std::size_t length) {
  // Leg j holds the vertices 1 + j·length .. (j+1)·length, nearest the root first.
  std::vector<Vertex> parent(legs * length + 1, 0);
  for (std::size_t j = 0; j < legs; ++j)
    for (std::size_t d = 2; d <= length; ++d) {
      const std::size_t v = 1 + j * length + (d - 1);
      parent[v] = vertex(v - 1);
    }
  return rooted_tree_from_parents(
      parent, 0, "spider:legs=" + std::to_string(legs) + ",length=" + std::to_string(length));
}

Graph caterpillar(std::size_t spine, std::size_t legs) {
  // Spine vertices 0..spine; the legs of spine vertex s follow all spine vertices.
  std::vector<Vertex> parent(spine + 1 + (spine + 1) * legs, 0);
  for (std::size_t s = 1; s <= spine; ++s) parent[s] = vertex(s - 1);
  for (std::size_t s = 0; s <= spine; ++s)
    for (std::size_t j = 0; j < legs; ++j) parent[spine + 1 + s * legs + j] = vertex(s);
  return rooted_tree_from_parents(
      parent, 0, "caterpillar:spine=" + std::to_string(spine) + ",legs=" + std::to_string(legs));
}

Graph full_nary_tree(std::size_t children, std::size_t radius) {
  // Breadth-first labels: the children of v are children·v+1 .. children·v+children.
  std::size_t vertices = 1, level = 1;
  for (std::size_t d = 1; d <= radius; ++d) {
    level *= children;
    vertices += level;
  }
  std::vector<Vertex> parent(vertices, 0);
  for (std::size_t v = 1; v < vertices; ++v) parent[v] = vertex((v - 1) / children);
  return rooted_tree_from_parents(
      parent, 0, "nary:N=" + std::to_string(children) + ",r=" + std::to_string(radius));
}

Graph cycle(std::size_t vertices) {
  std::vector<Edge> edges;
  for (std::size_t v = 0; v < vertices; ++v) edges.push_back(Edge{vertex(v), vertex((v + 1) % vertices)});
  return graph_in_label_order(vertices, std::move(edges), 0, "cycle:n=" + std::to_string(vertices));
}

Graph complete_graph(std::size_t vertices) {
  std::vector<Edge> edges;
  for (std::size_t u = 0; u < vertices; ++u)
    for (std::size_t v = u + 1; v < vertices; ++v) edges.push_back(Edge{vertex(u), vertex(v)});
  return graph_in_label_order(vertices, std::move(edges), 0,
                              "complete:n=" + std::to_string(vertices));
}

Graph grid(std::size_t width, std::size_t height) {
  std::vector<Edge> edges;
  for (std::size_t y = 0; y < height; ++y)
    for (std::size_t x = 0; x < width; ++x) {
      const std::size_t v = y * width + x;
      if (x + 1 < width) edges.push_back(Edge{vertex(v), vertex(v + 1)});
      if (y + 1 < height) edges.push_back(Edge{vertex(v), vertex(v + width)});
    }
  return graph_in_label_order(width * height, std::move(edges), 0,
                              "grid:w=" + std::to_string(width) + ",h=" + std::to_string(height));
}

}  // namespace mrdfs::generators
