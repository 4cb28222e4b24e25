// Every rooted connected graph on n vertices, once each, streamed: the pairs
// (graph, root) up to isomorphisms that fix the root (OEIS A126100).
//
// The connected graphs come from geng (connected_graphs.hpp), one per
// isomorphism class; two roots of one graph give isomorphic rooted graphs iff
// an automorphism maps one to the other, so one root per orbit of nauty's
// automorphism group gives every rooted graph once.
//
// Order: geng's order of the connected graphs (fixed for a nauty version);
// within a graph, the roots in increasing label, each the smallest vertex of its
// orbit. Labels are geng's; ports follow the graph convention (neighbours in
// increasing label, port_conventions.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "mrdfs/generators/connected_graphs.hpp"
#include "mrdfs/generators/graph_io.hpp"
#include "mrdfs/model/graph.hpp"

namespace mrdfs::generators {

// Conditions on the graph (not the root) of a rooted graph.
struct GraphFilter {
  enum class Bipartiteness { any, bipartite, nonbipartite };
  std::uint64_t min_edges = 0;
  std::uint64_t max_edges = std::numeric_limits<std::uint64_t>::max();
  Bipartiteness bipartiteness = Bipartiteness::any;
  bool not_tree = false;

  // Returns whether the connected graph meets every condition.
  bool accepts(const Graph6& graph) const;
};

class RootedGraphEnumerator {
 public:
  // Prepares the rooted connected graphs on `vertices` vertices (geng starts
  // at the first advance()).
  explicit RootedGraphEnumerator(std::size_t vertices) : connected_(vertices) {}

  // Moves to the next rooted graph (the first, on the first call); false at the
  // end. Throws std::runtime_error if geng cannot run.
  bool advance();
  // The current connected graph, as geng gave it.
  const Graph6& connected_graph() const { return graph_; }
  // The position of the current connected graph in geng's order, from 0.
  std::uint64_t graph_number() const { return graph_number_; }
  Vertex root() const { return roots_[root_index_]; }
  // Returns the current rooted graph, graph port convention.
  Graph rooted_graph() const;

 private:
  ConnectedGraphStream connected_;
  Graph6 graph_;
  std::vector<Vertex> roots_;
  std::size_t root_index_ = 0;
  std::uint64_t graph_number_ = 0;
  bool started_ = false;
};

// Returns the number of rooted connected graphs on `vertices` vertices whose
// graph passes `filter`, by enumerating them (without building Graph objects).
std::uint64_t rooted_graph_count(std::size_t vertices, const GraphFilter& filter);

}  // namespace mrdfs::generators
