// Every rooted unlabelled tree with e edges, once each, streamed.
//
// A rooted tree is written as its canonical level sequence (Beyer and
// Hedetniemi, "Constant time generation of rooted trees", SIAM J. Comput. 9,
// 1980): the depths of its vertices in preorder, children ordered so that the
// sequence is lexicographically largest. Two rooted trees are isomorphic iff
// their canonical level sequences are equal, so listing every canonical
// sequence once lists every tree once; no isomorphism test is needed.
//
// Order: Beyer and Hedetniemi's successor function walks the canonical level
// sequences in decreasing lexicographic order, from the path 0,1,...,e to the
// star 0,1,1,...,1. Vertex i of the tree is the i-th vertex in preorder (the
// root is 0); ports follow the tree convention (port_conventions.hpp).
// The number of trees is OEIS A000081(e+1).
#pragma once

#include <boost/multiprecision/cpp_int.hpp>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "mrdfs/model/graph.hpp"

namespace mrdfs::generators {

class RootedTreeEnumerator {
 public:
  // Starts at the first tree with `edges` edges: the path.
  explicit RootedTreeEnumerator(std::size_t edges);

  std::size_t edges() const { return level_.size() - 1; }
  // The current tree's canonical level sequence: entry i is the depth of vertex i.
  const std::vector<std::uint32_t>& level_sequence() const { return level_; }
  // Moves to the next tree in decreasing lexicographic order; returns false,
  // and stays at the star, when the current tree is the last one.
  bool advance();
  // Returns the current tree: root 0, vertices in preorder, tree port convention.
  Graph tree() const;

 private:
  std::vector<std::uint32_t> level_;
};

// Returns the number of rooted unlabelled trees with `edges` edges,
// OEIS A000081(edges+1), exactly (for e = 253, the most the language allows,
// a number of 116 digits).
boost::multiprecision::cpp_int exact_rooted_tree_count(std::size_t edges);

// Returns the same, or nullopt if it exceeds 2^64-1.
std::optional<std::uint64_t> rooted_tree_count(std::size_t edges);

}  // namespace mrdfs::generators
