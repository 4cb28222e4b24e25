// Small instances for the checker tests, built by hand or by brute force so
// that the tests do not depend on the generators library.
#pragma once

#include <algorithm>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "../model/fixtures.hpp"
#include "mrdfs/model/graph.hpp"
#include "mrdfs/model/rules.hpp"

namespace mrdfs::test {

// Every connected labelled graph on n vertices (edges in lexicographic order),
// rooted at 0, found by trying every subset of the possible edges.
inline std::vector<Graph> all_connected_graphs(std::size_t n) {
  std::vector<Edge> possible;
  for (Vertex u = 0; u < n; ++u)
    for (Vertex v = u + 1; v < n; ++v) possible.push_back({u, v});
  std::vector<Graph> out;
  for (std::size_t mask = 0; mask < (std::size_t{1} << possible.size()); ++mask) {
    std::vector<Edge> edges;
    for (std::size_t i = 0; i < possible.size(); ++i)
      if (mask >> i & 1) edges.push_back(possible[i]);
    // Connected iff a union-find joins everything.
    std::vector<Vertex> leader(n);
    for (Vertex v = 0; v < n; ++v) leader[v] = v;
    std::function<Vertex(Vertex)> find = [&](Vertex v) { return leader[v] == v ? v : leader[v] = find(leader[v]); };
    for (const Edge& e : edges) leader[find(e.u)] = find(e.v);
    bool connected = true;
    for (Vertex v = 0; v < n; ++v) connected &= find(v) == find(0);
    if (connected) out.push_back(Graph::from_edges(n, edges));
  }
  return out;
}

// Returns the AHU string of the subtree of v in a parent array (parent[w-1]
// is the parent of w; children's strings sorted).
inline std::string rooted_shape(const std::vector<std::vector<Vertex>>& children, Vertex v) {
  std::vector<std::string> parts;
  for (Vertex w : children[v]) parts.push_back(rooted_shape(children, w));
  std::sort(parts.begin(), parts.end());
  std::string s = "(";
  for (const std::string& part : parts) s += part;
  return s + ")";
}

// One tree per isomorphism class of trees with `edges` edges rooted at 0:
// every rooted tree has a labelling with parent(v) < v, so trying all such
// parent arrays ((edges)! of them) and keeping one per shape finds them all.
inline std::vector<Graph> rooted_trees(std::size_t edges) {
  std::set<std::string> seen;
  std::vector<Graph> out;
  std::vector<Vertex> parent(edges, 0);
  while (true) {
    std::vector<std::vector<Vertex>> children(edges + 1);
    for (std::size_t w = 1; w <= edges; ++w) children[parent[w - 1]].push_back(static_cast<Vertex>(w));
    if (seen.insert(rooted_shape(children, 0)).second) out.push_back(tree_from_parents(parent));
    std::size_t i = 0;
    for (; i < edges; ++i) {
      if (++parent[i] <= i) break;  // parent of vertex i+1 ranges over 0..i
      parent[i] = 0;
    }
    if (i == edges) break;
  }
  return out;
}

// Names an instance in a failure message: "k=2 canonical edges: 0-1 0-2".
inline std::string describe(const Graph& g, std::size_t k, const Rules& rules) {
  std::string s = "k=" + std::to_string(k) + " " + rules.variant_name() + " edges:";
  for (const Edge& e : g.edges()) s += " " + std::to_string(e.u) + "-" + std::to_string(e.v);
  return s;
}

}  // namespace mrdfs::test
