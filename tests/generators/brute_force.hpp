// Independent checks for the exhaustive generators: canonical forms of rooted
// graphs by trying every relabelling that sends the root to 0, and a brute
// force 2-colouring. Slow and obvious on purpose; only for small graphs. They
// share no code with nauty, geng or the level sequences they check.
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

#include "mrdfs/model/graph.hpp"

namespace mrdfs::generators::testing {

// The bit of the unordered pair {a, b}, a != b, in an adjacency code.
inline std::uint64_t pair_bit(Vertex a, Vertex b) {
  if (a > b) std::swap(a, b);
  return std::uint64_t{1} << (b * (b - 1) / 2 + a);
}

// Returns a code equal for two rooted graphs iff they are isomorphic by a map
// that sends root to root: the least adjacency code over all relabellings that
// send the root to 0, with the vertex count in the high bits. Needs n <= 9.
inline std::uint64_t rooted_canonical_code(std::size_t n, const std::vector<Edge>& edges, Vertex root) {
  std::vector<Vertex> others;
  for (Vertex v = 0; v < n; ++v)
    if (v != root) others.push_back(v);
  std::vector<Vertex> image(n);  // the permutation: vertex -> new label
  std::vector<Vertex> labels(others.size());
  std::iota(labels.begin(), labels.end(), 1);
  std::uint64_t best = ~std::uint64_t{0};
  do {
    image[root] = 0;
    for (std::size_t i = 0; i < others.size(); ++i) image[others[i]] = labels[i];
    std::uint64_t code = 0;
    for (const Edge& e : edges) code |= pair_bit(image[e.u], image[e.v]);
    best = std::min(best, code);
  } while (std::next_permutation(labels.begin(), labels.end()));
  return best | (std::uint64_t{n} << 56);
}

inline std::uint64_t rooted_canonical_code(const Graph& g) {
  return rooted_canonical_code(g.vertex_count(), {g.edges().begin(), g.edges().end()}, g.root());
}

// Returns whether some 2-colouring of all n vertices is proper, trying all 2^n.
inline bool bipartite_by_brute_force(std::size_t n, const std::vector<Edge>& edges) {
  for (std::uint64_t colouring = 0; colouring < (std::uint64_t{1} << n); ++colouring) {
    bool proper = true;
    for (const Edge& e : edges)
      if (((colouring >> e.u) & 1) == ((colouring >> e.v) & 1)) proper = false;
    if (proper) return true;
  }
  return false;
}

// Returns whether every vertex is reachable from vertex 0 (repeated relaxation).
inline bool connected_by_brute_force(std::size_t n, const std::vector<Edge>& edges) {
  std::vector<bool> reached(n, false);
  reached[0] = true;
  for (std::size_t round = 0; round < n; ++round)
    for (const Edge& e : edges)
      if (reached[e.u] || reached[e.v]) reached[e.u] = reached[e.v] = true;
  return std::all_of(reached.begin(), reached.end(), [](bool r) { return r; });
}

}  // namespace mrdfs::generators::testing
