// RapidCheck generators of rooted trees and rooted connected graphs, for
// property tests beyond exhaustive reach (target mrdfs::generators_rc).
//
// After RapidCheck's own Gen<T> (include/rapidcheck/Gen.h): small composable
// values whose shrinking is built in. The size follows RapidCheck's size
// parameter (0..100 by default; scale it with rc::gen::scale or
// rc::gen::resize). A failing instance shrinks by construction and stays
// valid at every step: a tree loses a whole subtree (a leaf, at the smallest)
// or has an inner edge contracted; a graph loses a vertex or an edge whose
// removal keeps it connected, or has an edge contracted. Contraction is what
// lets a counterexample far from the root move up to it, since the root is
// never removed. The remaining vertices keep their order and the remaining
// edges theirs, so the ports of what is left keep their relative order.
#pragma once

#include <rapidcheck.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <ostream>
#include <vector>

#include "mrdfs/generators/families.hpp"
#include "mrdfs/generators/random.hpp"
#include "mrdfs/model/graph.hpp"

namespace mrdfs {

// Shows a graph in a RapidCheck counterexample as its root and edge list.
inline void showValue(const Graph& g, std::ostream& os) {
  os << "Graph{vertices " << g.vertex_count() << ", root " << g.root() << ", edges [";
  for (const Edge& e : g.edges()) os << ' ' << e.u << '-' << e.v;
  os << " ]}";
}

}  // namespace mrdfs

namespace mrdfs::generators::gen {

namespace detail {

// Returns g without the marked vertices and edges, the rest relabelled in
// order, or nullopt if that is disconnected. Requires the root to stay.
inline std::optional<Graph> without(const Graph& g, const std::vector<bool>& removed_vertex,
                                    std::optional<EdgeId> removed_edge) {
  std::vector<Vertex> label(g.vertex_count());
  Vertex next = 0;
  for (Vertex v = 0; v < g.vertex_count(); ++v)
    if (!removed_vertex[v]) label[v] = next++;
  std::vector<Edge> edges;
  std::vector<std::vector<Vertex>> neighbours(next);
  for (EdgeId id = 0; id < g.edge_count(); ++id) {
    const Edge& e = g.edge(id);
    if (id == removed_edge || removed_vertex[e.u] || removed_vertex[e.v]) continue;
    edges.push_back(Edge{label[e.u], label[e.v]});
    neighbours[label[e.u]].push_back(label[e.v]);
    neighbours[label[e.v]].push_back(label[e.u]);
  }
  const Vertex root = label[g.root()];
  std::vector<bool> reached(next, false);
  std::vector<Vertex> stack{root};
  reached[root] = true;
  std::size_t count = 1;
  while (!stack.empty()) {
    const Vertex v = stack.back();
    stack.pop_back();
    for (Vertex w : neighbours[v])
      if (!reached[w]) {
        reached[w] = true;
        ++count;
        stack.push_back(w);
      }
  }
  if (count != next) return std::nullopt;
  return Graph::from_edges(next, std::move(edges), root, "shrunk graph");
}

// Returns g with edge `id` contracted: its endpoint farther from the root
// (the later one on a tie) merges into the other, which keeps its edges and
// then takes over the merged vertex's, dropping the loops and repeats this makes.
inline Graph contracted(const Graph& g, EdgeId id) {
  Vertex kept = g.edge(id).u, merged = g.edge(id).v;
  if (g.depth(merged) < g.depth(kept) || (g.depth(merged) == g.depth(kept) && merged < kept))
    std::swap(kept, merged);
  auto label = [&](Vertex v) {
    if (v == merged) v = kept;
    return v > merged ? v - 1 : v;
  };
  std::vector<Edge> edges;
  std::vector<std::vector<bool>> present(g.vertex_count() - 1, std::vector<bool>(g.vertex_count() - 1, false));
  for (const Edge& e : g.edges()) {
    const Vertex u = label(e.u), v = label(e.v);
    if (u == v || present[u][v]) continue;
    present[u][v] = present[v][u] = true;
    edges.push_back(Edge{u, v});
  }
  return Graph::from_edges(g.vertex_count() - 1, std::move(edges), label(g.root()), "contracted graph");
}

// The non-root vertices, nearest the root first (their removal shrinks most).
inline std::vector<Vertex> non_root_vertices_by_depth(const Graph& g) {
  std::vector<Vertex> vertices;
  for (Vertex v = 0; v < g.vertex_count(); ++v)
    if (v != g.root()) vertices.push_back(v);
  std::stable_sort(vertices.begin(), vertices.end(),
                   [&g](Vertex a, Vertex b) { return g.depth(a) < g.depth(b); });
  return vertices;
}

}  // namespace detail

// Returns the trees that `tree` shrinks to: for each non-root vertex, nearest
// the root first, the tree without that vertex's subtree; then, for each
// non-root vertex that is not a leaf, the tree with its parent edge contracted.
inline rc::Seq<Graph> tree_shrinks(const Graph& tree) {
  const std::vector<Vertex> non_root = detail::non_root_vertices_by_depth(tree);
  auto without_subtree = rc::seq::map(rc::seq::fromContainer(non_root),
                      [tree](Vertex top) {
                        std::vector<bool> removed(tree.vertex_count(), false);
                        // In a tree a vertex is in top's subtree iff its path to the root meets top.
                        for (Vertex v = 0; v < tree.vertex_count(); ++v) {
                          Vertex w = v;
                          while (w != top && w != tree.root())
                            w = tree.target(w, tree.parent_port(w)).neighbour;
                          removed[v] = (w == top);
                        }
                        return *detail::without(tree, removed, std::nullopt);
                      });
  std::vector<Vertex> inner;
  for (Vertex v : non_root)
    if (tree.degree(v) > 1) inner.push_back(v);
  auto contract = rc::seq::map(rc::seq::fromContainer(std::move(inner)), [tree](Vertex v) {
    return detail::contracted(tree, tree.target(v, tree.parent_port(v)).edge);
  });
  return rc::seq::concat(std::move(without_subtree), std::move(contract));
}

// Returns the connected graphs that `g` shrinks to: without one non-root
// vertex (nearest the root first), then without one edge, whenever the rest
// stays connected; then with one edge contracted.
inline rc::Seq<Graph> graph_shrinks(const Graph& g) {
  auto without_vertex = rc::seq::mapMaybe(
      rc::seq::fromContainer(detail::non_root_vertices_by_depth(g)), [g](Vertex v) {
        std::vector<bool> removed(g.vertex_count(), false);
        removed[v] = true;
        const std::optional<Graph> smaller = detail::without(g, removed, std::nullopt);
        return smaller ? rc::Maybe<Graph>(*smaller) : rc::Maybe<Graph>();
      });
  auto without_edge = rc::seq::mapMaybe(
      rc::seq::range<EdgeId>(0, static_cast<EdgeId>(g.edge_count())), [g](EdgeId id) {
        const std::optional<Graph> smaller =
            detail::without(g, std::vector<bool>(g.vertex_count(), false), id);
        return smaller ? rc::Maybe<Graph>(*smaller) : rc::Maybe<Graph>();
      });
  auto contract = rc::seq::map(rc::seq::range<EdgeId>(0, static_cast<EdgeId>(g.edge_count())),
                               [g](EdgeId id) { return detail::contracted(g, id); });
  return rc::seq::concat(std::move(without_vertex), std::move(without_edge), std::move(contract));
}

// Returns a generator of uniformly random labelled trees rooted at 0 with
// 0..size edges (tree port convention), shrinking by tree_shrinks.
inline rc::Gen<Graph> rooted_tree() {
  return rc::Gen<Graph>([](const rc::Random& random, int size) {
    RandomEngine engine(rc::Random(random).next());
    const std::size_t edges = uniform_below(engine, static_cast<std::uint64_t>(std::max(size, 0)) + 1);
    return rc::shrinkable::shrinkRecur(random_labelled_tree(edges, engine()), &tree_shrinks);
  });
}

// Returns a generator of random connected graphs with 1..max(1, size) vertices
// (at most 255), a random tree plus 0..size extra edges, and a uniform root;
// shrinking by graph_shrinks.
inline rc::Gen<Graph> rooted_connected_graph() {
  return rc::Gen<Graph>([](const rc::Random& random, int size) {
    RandomEngine engine(rc::Random(random).next());
    const std::size_t most = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(size, 1)), 1, 255);
    const std::size_t vertices = 1 + uniform_below(engine, most);
    const std::size_t room = vertices * (vertices - 1) / 2 - (vertices - 1);
    const std::size_t extra =
        uniform_below(engine, std::min<std::size_t>(room, static_cast<std::size_t>(std::max(size, 0))) + 1);
    const Graph g = random_connected_graph(vertices, vertices - 1 + extra, engine());
    const Vertex root = static_cast<Vertex>(uniform_below(engine, vertices));
    return rc::shrinkable::shrinkRecur(g.with_root(root), &graph_shrinks);
  });
}

}  // namespace mrdfs::generators::gen
