// Reading a graph's ports in the tests: the neighbours of a vertex in port order.
#pragma once

#include <algorithm>
#include <vector>

#include "mrdfs/model/graph.hpp"

namespace mrdfs::generators::testing {

inline std::vector<Vertex> neighbours_in_port_order(const Graph& g, Vertex v) {
  std::vector<Vertex> neighbours;
  for (std::size_t p = 0; p < g.degree(v); ++p) neighbours.push_back(g.target(v, static_cast<Port>(p)).neighbour);
  return neighbours;
}

// Whether the ports of every vertex lead to its neighbours in increasing label.
inline bool ports_in_label_order(const Graph& g) {
  for (Vertex v = 0; v < g.vertex_count(); ++v) {
    const std::vector<Vertex> n = neighbours_in_port_order(g, v);
    if (!std::is_sorted(n.begin(), n.end())) return false;
  }
  return true;
}

// Whether every vertex but the root has its parent at port 0 and its children
// after it in increasing label, and the root its children in increasing label.
inline bool ports_in_tree_order(const Graph& g) {
  for (Vertex v = 0; v < g.vertex_count(); ++v) {
    std::vector<Vertex> n = neighbours_in_port_order(g, v);
    if (v != g.root()) {
      if (n.empty() || g.depth(n.front()) + 1 != g.depth(v)) return false;
      n.erase(n.begin());
    }
    if (!std::is_sorted(n.begin(), n.end())) return false;
  }
  return true;
}

}  // namespace mrdfs::generators::testing
