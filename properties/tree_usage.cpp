// Edge usage on trees (see tree_usage.hpp).
#include "tree_usage.hpp"

namespace mrdfs::properties {

TreeUsage tree_usage(const Model& model, const std::uint8_t* world) {
  const Graph& g = model.graph();
  const WorldLayout& L = model.layout();
  const std::size_t n = g.vertex_count();
  TreeUsage usage;
  usage.robots_at.assign(n, 0);
  usage.children.assign(n, {});
  for (Vertex v = 0; v < n; ++v) {
    for (std::size_t i = 0; i < model.robots(); ++i)
      if (L.entrance(world, i, v) != kNotVisited) ++usage.robots_at[v];
    if (v != g.root()) usage.children[g.target(v, g.parent_port(v)).neighbour].push_back(v);
  }
  return usage;
}

std::uint64_t total_excess_multiplicity(const Model& model, const TreeUsage& usage) {
  std::uint64_t sum = 0;
  for (Vertex v = 0; v < model.graph().vertex_count(); ++v)
    if (v != model.graph().root()) sum += excess_multiplicity(usage, v);
  return sum;
}

}  // namespace mrdfs::properties
