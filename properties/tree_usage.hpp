// Which robots used which edge of a tree, read off a final world.
//
// On a tree the only way into a vertex v other than the root is the edge from
// v's parent, so robot i has used the edge parent(v)-v exactly when it has
// been at v, which the world records (i's original entrance to v is set).
// This holds under every rule variant, so the tree claims need no monitor.
#pragma once

#include <cstdint>
#include <vector>

#include "mrdfs/model/world.hpp"

namespace mrdfs::properties {

struct TreeUsage {
  // Per vertex: the number of distinct robots ever at v (the root: all k).
  // For v != root this is also the number of robots that used the edge
  // parent(v)-v, the edge's multiplicity.
  std::vector<std::uint32_t> robots_at;
  // Per vertex: its children (the other ends of its outgoing edges).
  std::vector<std::vector<Vertex>> children;
};

// Requires a tree. Returns the usage recorded in `world`.
TreeUsage tree_usage(const Model& model, const std::uint8_t* world);

// Returns the excess multiplicity mu of the edge into v != root: the robots
// that used it minus one (0 for an edge no robot used).
inline std::uint32_t excess_multiplicity(const TreeUsage& usage, Vertex v) {
  return usage.robots_at[v] == 0 ? 0 : usage.robots_at[v] - 1;
}

// Returns the sum of mu over all edges.
std::uint64_t total_excess_multiplicity(const Model& model, const TreeUsage& usage);

}  // namespace mrdfs::properties
