// The tree and graph port conventions (see port_conventions.hpp): each builder
// orders the edge list and hands it to Graph::from_edges, which takes the ports
// from that order.
#include "mrdfs/generators/port_conventions.hpp"

#include <algorithm>
#include <utility>

#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {

namespace {

// Lists the edges (parent, child) in breadth-first order from root, visiting
// the children of each vertex in increasing label; `children[v]` is sorted.
std::vector<Edge> breadth_first_edges(const std::vector<std::vector<Vertex>>& children,
                                      Vertex root) {
  std::vector<Edge> edges;
  edges.reserve(children.size() - 1);
  std::vector<Vertex> queue{root};
  queue.reserve(children.size());
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Vertex v = queue[head];
    for (Vertex child : children[v]) {
      edges.push_back(Edge{v, child});
      queue.push_back(child);
    }
  }
  MRDFS_INVARIANT(queue.size() == children.size(), "the parent relation is not a tree");
  return edges;
}

}  // namespace

Graph rooted_tree_from_parents(const std::vector<Vertex>& parent, Vertex root,
                               const std::string& source) {
  MRDFS_INVARIANT(root < parent.size(), "root out of range");
  std::vector<std::vector<Vertex>> children(parent.size());
  for (Vertex v = 0; v < parent.size(); ++v) {
    if (v == root) continue;
    MRDFS_INVARIANT(parent[v] < parent.size() && parent[v] != v, "bad parent");
    children[parent[v]].push_back(v);  // v increases, so every list is sorted
  }
  return Graph::from_edges(parent.size(), breadth_first_edges(children, root), root, source);
}

Graph rooted_tree(std::size_t vertex_count, const std::vector<Edge>& edges, Vertex root,
                  const std::string& source) {
  MRDFS_INVARIANT(edges.size() + 1 == vertex_count, "a tree has one edge fewer than vertices");
  std::vector<std::vector<Vertex>> neighbours(vertex_count);
  for (const Edge& e : edges) {
    neighbours[e.u].push_back(e.v);
    neighbours[e.v].push_back(e.u);
  }
  // Orient every edge away from root by a search, then order as the parents say.
  constexpr Vertex kUnseen = static_cast<Vertex>(-1);
  std::vector<Vertex> parent(vertex_count, kUnseen);
  parent[root] = root;
  std::vector<Vertex> stack{root};
  while (!stack.empty()) {
    const Vertex v = stack.back();
    stack.pop_back();
    for (Vertex w : neighbours[v]) {
      if (parent[w] != kUnseen) continue;
      parent[w] = v;
      stack.push_back(w);
    }
  }
  return rooted_tree_from_parents(parent, root, source);
}

Graph graph_in_label_order(std::size_t vertex_count, std::vector<Edge> edges, Vertex root,
                           const std::string& source) {
  for (Edge& e : edges)
    if (e.u > e.v) std::swap(e.u, e.v);
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) {
    return std::pair(a.u, a.v) < std::pair(b.u, b.v);
  });
  return Graph::from_edges(vertex_count, std::move(edges), root, source);
}

}  // namespace mrdfs::generators
