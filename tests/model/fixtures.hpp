// Small hand-built instances and helpers shared by the model tests.
#pragma once

#include <map>
#include <set>
#include <vector>

#include "mrdfs/model/graph.hpp"
#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/simulate.hpp"
#include "mrdfs/model/successors.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs::test {

// A path of `length` edges from root 0: 0-1-2-...
inline Graph path(std::size_t length) {
  std::vector<Edge> e;
  for (Vertex v = 0; v < length; ++v) e.push_back({v, v + 1});
  return Graph::from_edges(length + 1, e);
}

// A tree from a parent array: parent[v-1] is the parent of v (v = 1..n-1).
inline Graph tree_from_parents(const std::vector<Vertex>& parent) {
  std::vector<Edge> e;
  for (std::size_t v = 1; v <= parent.size(); ++v) e.push_back({parent[v - 1], static_cast<Vertex>(v)});
  return Graph::from_edges(parent.size() + 1, e);
}

// Every labelled tree on n vertices (from Pruefer sequences), rooted at 0.
inline std::vector<Graph> all_labelled_trees(std::size_t n) {
  std::vector<Graph> out;
  if (n == 1) return {Graph::from_edges(1, {})};
  if (n == 2) return {Graph::from_edges(2, {{0, 1}})};
  std::vector<Vertex> code(n - 2, 0);
  while (true) {
    std::vector<int> degree(n, 1);
    for (Vertex c : code) ++degree[c];
    std::vector<Edge> edges;
    std::vector<Vertex> seq = code;
    for (Vertex c : seq) {
      for (Vertex leaf = 0; leaf < n; ++leaf)
        if (degree[leaf] == 1) {
          edges.push_back({c, leaf});
          --degree[leaf];
          --degree[c];
          break;
        }
    }
    std::vector<Vertex> last;
    for (Vertex v = 0; v < n; ++v)
      if (degree[v] == 1) last.push_back(v);
    edges.push_back({last[0], last[1]});
    out.push_back(Graph::from_edges(n, edges));
    std::size_t i = 0;
    for (; i < code.size(); ++i) {
      if (++code[i] < n) break;
      code[i] = 0;
    }
    if (i == code.size()) break;
  }
  return out;
}

// Runs one execution with the named policy and returns its summary.
inline RunSummary run(const Model& model, const char* policy = "first", std::uint64_t seed = 1) {
  auto p = make_policy(policy, seed);
  World w;
  return run_policy(model, *p, 100000, w);
}

// Every execution from genesis, by plain recursion over the enumerator:
// returns the multiset of exploration times (execution count = size).
inline void all_times(SuccessorEnumerator& en, const World& w, std::vector<std::uint32_t>& out) {
  if (en.model().is_final(w.data())) {
    out.push_back(en.model().exploration_time(w.data()));
    return;
  }
  std::vector<World> next;
  en.for_each(w.data(), [&](std::span<const Port>, std::span<const std::uint8_t> s) {
    next.emplace_back(s.begin(), s.end());
  });
  for (const World& n : next) all_times(en, n, out);
}

}  // namespace mrdfs::test
