// The tree and graph port conventions (see port_conventions.hpp): each builder
// orders the edge list and hands it to Graph::from_edges, which takes the ports
// from that order.
#include "mrdfs/generators/port_conventions.hpp"

#include <algorithm>
#include <utility>

#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {

Graph rooted_tree_from_parents(const std::vector<Vertex>& parent, Vertex root,
                               const std::string& source) {
  // The children of v, in increasing label, are child[first[v]] .. child[first[v+1]-1]:
  // a counting sort by parent, whose pass in increasing v keeps every list sorted.
  const std::size_t n = parent.size();
  MRDFS_INVARIANT(root < n, "root out of range");
  std::vector<std::size_t> first(n + 1, 0);
  for (Vertex v = 0; v < n; ++v) {
    if (v == root) continue;
    MRDFS_INVARIANT(parent[v] < n && parent[v] != v, "bad parent");
    ++first[parent[v] + 1];
  }
  for (std::size_t v = 0; v < n; ++v) first[v + 1] += first[v];
  std::vector<Vertex> child(n - 1);
  std::vector<std::size_t> filled(first.begin(), first.end() - 1);
  for (Vertex v = 0; v < n; ++v)
    if (v != root) child[filled[parent[v]]++] = v;
  // Breadth-first from root, listing (parent, child) as each child is found.
  std::vector<Edge> edges;
  edges.reserve(n - 1);
  std::vector<Vertex> queue{root};
  queue.reserve(n);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Vertex v = queue[head];
    for (std::size_t i = first[v]; i < first[v + 1]; ++i) {
      edges.push_back(Edge{v, child[i]});
      queue.push_back(child[i]);
    }
  }
  MRDFS_INVARIANT(queue.size() == n, "the parent relation is not a tree");
  return Graph::from_edges(n, std::move(edges), root, source);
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
