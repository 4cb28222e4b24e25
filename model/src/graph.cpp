// Construction and queries of the rooted, ported graph (see graph.hpp).
#include "mrdfs/model/graph.hpp"

#include <algorithm>
#include <deque>
#include <set>
#include <string>

#include "mrdfs/model/errors.hpp"

namespace mrdfs {

namespace {

std::string edge_text(const Edge& e) {
  return std::to_string(e.u) + " " + std::to_string(e.v);
}

}  // namespace

Graph Graph::from_edges(std::size_t vertex_count, std::vector<Edge> edges, Vertex root,
                        const std::string& source) {
  if (vertex_count == 0) throw InputError(source + ": a graph needs at least one vertex");
  if (vertex_count > 0xFFFFFFFEu) throw ModelLimit(source + ": too many vertices");
  if (root >= vertex_count)
    throw InputError(source + ": root " + std::to_string(root) + " is not a vertex (the graph has " +
                     std::to_string(vertex_count) + " vertices, 0.." +
                     std::to_string(vertex_count - 1) + ")");
  std::set<std::pair<Vertex, Vertex>> seen;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const Edge& e = edges[i];
    const std::string where = source + ": edge " + std::to_string(i + 1) + " (" + edge_text(e) + ")";
    if (e.u >= vertex_count || e.v >= vertex_count)
      throw InputError(where + ": endpoint is not a vertex (expected 0.." +
                       std::to_string(vertex_count - 1) + ")");
    if (e.u == e.v) throw InputError(where + ": self-loop; the model needs a simple graph");
    auto key = std::minmax(e.u, e.v);
    if (!seen.insert({key.first, key.second}).second)
      throw InputError(where + ": repeated edge (multi-edge); the model needs a simple graph");
  }

  Graph g;
  g.root_ = root;
  g.edges_ = std::move(edges);
  g.boost_ = BoostGraph(vertex_count);
  for (std::size_t i = 0; i < g.edges_.size(); ++i)
    boost::add_edge(g.edges_[i].u, g.edges_[i].v, static_cast<EdgeId>(i), g.boost_);

  // Ports: the order of boost's out-edge list, which is the order of insertion.
  g.first_slot_.assign(vertex_count + 1, 0);
  for (Vertex v = 0; v < vertex_count; ++v) {
    std::size_t d = boost::out_degree(v, g.boost_);
    if (d > kMaxDegree)
      throw ModelLimit(source + ": vertex " + std::to_string(v) + " has degree " + std::to_string(d) +
                       "; the model supports degree at most " + std::to_string(kMaxDegree));
    g.first_slot_[v + 1] = g.first_slot_[v] + d;
  }
  g.port_at_u_.assign(g.edges_.size(), kNoPort);
  g.port_at_v_.assign(g.edges_.size(), kNoPort);
  auto index = boost::get(boost::edge_index, g.boost_);
  for (Vertex v = 0; v < vertex_count; ++v) {
    Port p = 0;
    for (auto [it, end] = boost::out_edges(v, g.boost_); it != end; ++it, ++p) {
      EdgeId id = index[*it];
      (g.edges_[id].u == v ? g.port_at_u_ : g.port_at_v_)[id] = p;
    }
  }
  g.targets_.resize(g.first_slot_[vertex_count]);
  for (EdgeId id = 0; id < g.edges_.size(); ++id) {
    const Edge& e = g.edges_[id];
    Port pu = g.port_at_u_[id], pv = g.port_at_v_[id];
    g.targets_[g.first_slot_[e.u] + pu] = PortTarget{e.v, id, pv};
    g.targets_[g.first_slot_[e.v] + pv] = PortTarget{e.u, id, pu};
  }

  // Breadth-first search from root: depths, radius, connectivity, parent ports.
  constexpr std::size_t kUnseen = static_cast<std::size_t>(-1);
  g.depth_.assign(vertex_count, kUnseen);
  g.parent_port_.assign(vertex_count, kNoPort);
  std::deque<Vertex> queue{root};
  g.depth_[root] = 0;
  while (!queue.empty()) {
    Vertex v = queue.front();
    queue.pop_front();
    for (Port p = 0; p < g.degree(v); ++p) {
      const PortTarget& t = g.target(v, p);
      if (g.depth_[t.neighbour] != kUnseen) continue;
      g.depth_[t.neighbour] = g.depth_[v] + 1;
      g.parent_port_[t.neighbour] = t.back;
      g.radius_ = std::max(g.radius_, g.depth_[t.neighbour]);
      queue.push_back(t.neighbour);
    }
  }
  for (Vertex v = 0; v < vertex_count; ++v)
    if (g.depth_[v] == kUnseen)
      throw InputError(source + ": the graph is disconnected: vertex " + std::to_string(v) +
                       " cannot be reached from root " + std::to_string(root));
  if (!g.is_tree()) std::fill(g.parent_port_.begin(), g.parent_port_.end(), kNoPort);
  return g;
}

Port Graph::port_of(EdgeId id, Vertex v) const {
  MRDFS_INVARIANT(id < edges_.size(), "edge id out of range");
  if (edges_[id].u == v) return port_at_u_[id];
  MRDFS_INVARIANT(edges_[id].v == v, "vertex is not an endpoint of the edge");
  return port_at_v_[id];
}

bool Graph::is_bipartite() const {
  // A BFS layering is a proper 2-colouring iff no edge joins two vertices of equal depth.
  for (const Edge& e : edges_)
    if (depth_[e.u] == depth_[e.v]) return false;
  return true;
}

Graph Graph::with_root(Vertex root) const {
  return from_edges(vertex_count(), edges_, root);
}

bool Graph::same_edges(const Graph& other) const {
  if (edges_.size() != other.edges_.size()) return false;
  for (std::size_t i = 0; i < edges_.size(); ++i)
    if (edges_[i].u != other.edges_[i].u || edges_[i].v != other.edges_[i].v) return false;
  return true;
}

}  // namespace mrdfs
