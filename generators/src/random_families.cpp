// The random families: the paper's "long" and "wide" trees (Section V, which
// names them but does not define them; the definitions here are ours, see
// docs/generators.md), uniform random labelled trees by Prüfer sequences
// (Prüfer 1918), and random connected graphs (a random tree plus uniform extra
// edges). All sample std::mt19937_64 through random.hpp only.
#include <algorithm>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "mrdfs/generators/families.hpp"
#include "mrdfs/generators/port_conventions.hpp"
#include "mrdfs/generators/random.hpp"
#include "mrdfs/model/errors.hpp"

namespace mrdfs::generators {

namespace {

Vertex vertex(std::size_t v) { return static_cast<Vertex>(v); }

template <typename T>
const T& uniform_element(RandomEngine& engine, const std::vector<T>& items) {
  return items[uniform_below(engine, items.size())];
}

// Decodes a uniform Prüfer sequence into the edges of a uniform labelled tree
// on n vertices (the linear-time decoding: the smallest leaf joins the next
// sequence entry).
std::vector<Edge> random_prufer_tree_edges(std::size_t n, RandomEngine& engine) {
  std::vector<Edge> edges;
  if (n < 2) return edges;
  std::vector<Vertex> sequence(n - 2);
  for (Vertex& x : sequence) x = vertex(uniform_below(engine, n));
  std::vector<std::size_t> degree(n, 1);
  for (Vertex x : sequence) ++degree[x];
  std::size_t pointer = 0;
  while (degree[pointer] != 1) ++pointer;
  std::size_t leaf = pointer;
  for (Vertex x : sequence) {
    edges.push_back(Edge{x, vertex(leaf)});
    --degree[leaf];
    if (--degree[x] == 1 && x < pointer) {
      leaf = x;
    } else {
      do ++pointer;
      while (degree[pointer] != 1);
      leaf = pointer;
    }
  }
  edges.push_back(Edge{vertex(n - 1), vertex(leaf)});
  return edges;
}

std::string seed_text(std::uint64_t seed) { return ",seed=" + std::to_string(seed); }

}  // namespace

Graph long_tree(std::size_t edges, std::size_t branches, std::uint64_t seed) {
  MRDFS_INVARIANT(branches >= 1 && branches <= edges && branches <= kMaxDegree,
                  "long tree needs 1 <= branches <= edges");
  RandomEngine engine(seed);
  std::vector<Vertex> parent(edges + 1, 0);
  std::vector<std::size_t> depth(edges + 1, 0), degree(edges + 1, 1);
  std::vector<std::vector<Vertex>> members(branches);
  std::vector<Vertex> tip(branches);
  degree[0] = branches;
  for (std::size_t b = 0; b < branches; ++b) {
    members[b] = {vertex(b + 1)};
    tip[b] = vertex(b + 1);
    depth[b + 1] = 1;
  }
  for (std::size_t v = branches + 1; v <= edges; ++v) {
    const std::size_t b = uniform_below(engine, branches);
    Vertex attach = tip[b];
    if (!bernoulli(engine, 7, 8)) {
      // A full vertex is drawn again; the tip is a leaf, so one is always free.
      do attach = uniform_element(engine, members[b]);
      while (degree[attach] >= kMaxDegree);
    }
    parent[v] = attach;
    depth[v] = depth[attach] + 1;
    ++degree[attach];
    members[b].push_back(vertex(v));
    if (depth[v] > depth[tip[b]]) tip[b] = vertex(v);
  }
  return rooted_tree_from_parents(parent, 0,
                                  "long:e=" + std::to_string(edges) + ",branches=" +
                                      std::to_string(branches) + seed_text(seed));
}

std::size_t wide_tree_capacity(std::size_t radius) {
  // The root has at most kMaxDegree children, every other vertex at most kMaxDegree - 1.
  constexpr std::size_t kLimit = std::numeric_limits<std::size_t>::max() / kMaxDegree;
  std::size_t total = 0, level = kMaxDegree;
  for (std::size_t d = 1; d <= radius && total < kLimit; ++d) {
    total += level;
    level = std::min(level * (kMaxDegree - 1), kLimit);
  }
  return std::min(total, kLimit);
}

Graph wide_tree(std::size_t edges, std::size_t radius, std::uint64_t seed) {
  MRDFS_INVARIANT(radius >= 1 && edges <= wide_tree_capacity(radius), "wide tree out of range");
  RandomEngine engine(seed);
  const std::size_t spine = std::min(radius, edges);
  std::vector<Vertex> parent(edges + 1, 0);
  std::vector<std::size_t> depth(edges + 1, 0), degree(edges + 1, 0);
  std::vector<Vertex> open;  // the vertices of depth < radius and degree < kMaxDegree
  for (std::size_t v = 1; v <= spine; ++v) {
    parent[v] = vertex(v - 1);
    depth[v] = v;
    ++degree[v - 1];
    ++degree[v];
  }
  for (std::size_t v = 0; v <= spine; ++v)
    if (depth[v] < radius) open.push_back(vertex(v));
  for (std::size_t v = spine + 1; v <= edges; ++v) {
    const std::size_t i = uniform_below(engine, open.size());
    const Vertex attach = open[i];
    parent[v] = attach;
    depth[v] = depth[attach] + 1;
    degree[v] = 1;
    if (++degree[attach] == kMaxDegree) {
      open[i] = open.back();
      open.pop_back();
    }
    if (depth[v] < radius) open.push_back(vertex(v));
  }
  return rooted_tree_from_parents(parent, 0,
                                  "wide:e=" + std::to_string(edges) + ",radius=" +
                                      std::to_string(radius) + seed_text(seed));
}

Graph random_labelled_tree(std::size_t edges, std::uint64_t seed) {
  RandomEngine engine(seed);
  return rooted_tree(edges + 1, random_prufer_tree_edges(edges + 1, engine), 0,
                     "random-tree:e=" + std::to_string(edges) + seed_text(seed));
}

Graph random_connected_graph(std::size_t vertices, std::size_t edges, std::uint64_t seed) {
  MRDFS_INVARIANT(vertices >= 1 && vertices <= kMaxDegree + 1 && edges + 1 >= vertices &&
                      edges <= vertices * (vertices - 1) / 2,
                  "random connected graph out of range");
  RandomEngine engine(seed);
  std::vector<Edge> chosen = random_prufer_tree_edges(vertices, engine);
  std::set<std::pair<Vertex, Vertex>> present;
  for (const Edge& e : chosen) present.insert(std::minmax(e.u, e.v));
  while (chosen.size() < edges) {
    // A uniform ordered pair of distinct vertices, so a uniform unordered pair.
    const Vertex u = vertex(uniform_below(engine, vertices));
    Vertex v = vertex(uniform_below(engine, vertices - 1));
    if (v >= u) ++v;
    if (present.insert(std::minmax(u, v)).second) chosen.push_back(Edge{u, v});
  }
  return graph_in_label_order(vertices, std::move(chosen), 0,
                              "random-graph:n=" + std::to_string(vertices) + ",edges=" +
                                  std::to_string(edges) + seed_text(seed));
}

}  // namespace mrdfs::generators
