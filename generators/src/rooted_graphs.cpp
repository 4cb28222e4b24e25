// Rooted connected graphs: geng's connected graphs, one root per automorphism
// orbit (see rooted_graphs.hpp), and the graph filters of the instance language.
#include "mrdfs/generators/rooted_graphs.hpp"

#include <string>

#include "automorphism_orbits.hpp"
#include "mrdfs/generators/port_conventions.hpp"

namespace mrdfs::generators {

namespace {

// A connected graph is bipartite iff a breadth-first 2-colouring is proper.
bool is_bipartite(const Graph6& graph) {
  std::vector<std::vector<Vertex>> neighbours(graph.vertex_count);
  for (const Edge& e : graph.edges) {
    neighbours[e.u].push_back(e.v);
    neighbours[e.v].push_back(e.u);
  }
  std::vector<int> colour(graph.vertex_count, -1);
  std::vector<Vertex> queue{0};
  colour[0] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head)
    for (Vertex w : neighbours[queue[head]]) {
      if (colour[w] == colour[queue[head]]) return false;
      if (colour[w] < 0) {
        colour[w] = 1 - colour[queue[head]];
        queue.push_back(w);
      }
    }
  return true;
}

}  // namespace

bool GraphFilter::accepts(const Graph6& graph) const {
  const std::size_t edges = graph.edges.size();
  if (edges < min_edges || edges > max_edges) return false;
  if (not_tree && edges + 1 == graph.vertex_count) return false;
  if (bipartiteness != Bipartiteness::any &&
      is_bipartite(graph) != (bipartiteness == Bipartiteness::bipartite))
    return false;
  return true;
}

bool RootedGraphEnumerator::advance() {
  if (started_ && root_index_ + 1 < roots_.size()) {
    ++root_index_;
    return true;
  }
  if (!connected_.next(graph_)) return false;
  if (started_) ++graph_number_;
  started_ = true;
  roots_ = orbit_representatives(graph_.vertex_count, graph_.edges);
  root_index_ = 0;
  return true;
}

Graph RootedGraphEnumerator::rooted_graph() const {
  return graph_in_label_order(graph_.vertex_count, graph_.edges, root(),
                              "graphs:n=" + std::to_string(graph_.vertex_count));
}

std::uint64_t rooted_graph_count(std::size_t vertices, const GraphFilter& filter) {
  ConnectedGraphStream connected(vertices);
  Graph6 graph;
  std::uint64_t count = 0;
  while (connected.next(graph))
    if (filter.accepts(graph)) count += orbit_representatives(graph.vertex_count, graph.edges).size();
  return count;
}

}  // namespace mrdfs::generators
