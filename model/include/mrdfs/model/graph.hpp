// The world's graph: an undirected, connected, simple graph with a root and
// with ports (SEMANTICS.md, "World").
//
// The graph is held in a Boost.Graph adjacency_list; the ports of a vertex are
// the order of its incident edges, which is the order in which the edges were
// given. For the model's inner loop the port table is also flattened: the
// ports of vertex v occupy the slots first_slot(v) .. first_slot(v)+degree(v)-1,
// and each slot knows the neighbour, the edge id and the port back.
#pragma once

#include <boost/graph/adjacency_list.hpp>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace mrdfs {

using Vertex = std::uint32_t;
using EdgeId = std::uint32_t;
using Port = std::uint8_t;
using RobotId = std::uint8_t;

// A port value that names no edge: "none", e.g. the original entrance at root.
inline constexpr Port kNoPort = 0xFF;
// The largest degree the compact state can represent (ports 0..252; 0xFD..0xFF
// are marks: kCrashed, kNoEntrance, kNoPort).
inline constexpr std::size_t kMaxDegree = 253;

struct Edge {
  Vertex u;
  Vertex v;
};

// Where port p of vertex v leads.
struct PortTarget {
  Vertex neighbour;
  EdgeId edge;
  Port back;  // the port of `edge` at `neighbour`
};

class Graph {
 public:
  using BoostGraph =
      boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                            boost::property<boost::edge_index_t, EdgeId>>;

  // Builds the graph on vertices 0..vertex_count-1 with the given edges, in
  // order (edge i has id i; ports follow this order). Throws InputError naming
  // `source` for a self-loop, a repeated edge, an endpoint out of range, a root
  // out of range, a disconnected graph, zero vertices, or a degree above 253.
  static Graph from_edges(std::size_t vertex_count, std::vector<Edge> edges, Vertex root = 0,
                          const std::string& source = "graph");

  std::size_t vertex_count() const { return first_slot_.size() - 1; }
  std::size_t edge_count() const { return edges_.size(); }
  Vertex root() const { return root_; }
  // The largest distance from root to any vertex (the paper's "radius" r).
  std::size_t radius() const { return radius_; }
  // Distance from root to v, in edges.
  std::size_t depth(Vertex v) const { return depth_[v]; }
  bool is_tree() const { return edges_.size() + 1 == vertex_count(); }
  bool is_bipartite() const;

  std::size_t degree(Vertex v) const { return first_slot_[v + 1] - first_slot_[v]; }
  // Index of port 0 of v in the flat port table (2e slots in all).
  std::size_t first_slot(Vertex v) const { return first_slot_[v]; }
  std::size_t slot_count() const { return targets_.size(); }
  const PortTarget& target(Vertex v, Port p) const { return targets_[first_slot_[v] + p]; }
  // The endpoints of edge id in the order they were given.
  const Edge& edge(EdgeId id) const { return edges_[id]; }
  std::span<const Edge> edges() const { return edges_; }
  // The port of edge id at its endpoint v.
  Port port_of(EdgeId id, Vertex v) const;

  // On a tree: the port of v that leads towards root (kNoPort at root).
  Port parent_port(Vertex v) const { return parent_port_[v]; }

  const BoostGraph& boost_graph() const { return boost_; }

  // The same graph with a different root (same ports).
  Graph with_root(Vertex root) const;

  friend bool operator==(const Graph& a, const Graph& b) {
    return a.root_ == b.root_ && a.vertex_count() == b.vertex_count() && a.same_edges(b);
  }

 private:
  bool same_edges(const Graph& other) const;
  BoostGraph boost_;
  std::vector<Edge> edges_;
  std::vector<std::size_t> first_slot_;
  std::vector<PortTarget> targets_;
  std::vector<std::size_t> depth_;
  std::vector<Port> parent_port_;
  std::vector<Port> port_at_u_, port_at_v_;
  Vertex root_ = 0;
  std::size_t radius_ = 0;
};

}  // namespace mrdfs
