// Lemma 3, first sentence (Section IV-C): "The edges used by several robots
// form a subtree."
//
// Reading encoded: on a tree, in every execution the set of edges used by at
// least two distinct robots is empty or a subtree containing the root: for
// every such edge parent(v)-v with parent(v) != root, the edge into parent(v)
// is used by at least two robots too (the set is closed towards the root,
// hence connected, and it contains the root since all robots start there).
// Holds: every execution's multiply used edges are closed towards the root.
#include <fmt/format.h>

#include "claims.hpp"
#include "tree_usage.hpp"

namespace mrdfs::properties {
namespace {

// Returns a vertex v whose edge is used by >= 2 robots while the edge into its
// parent is not, or root if there is none.
Vertex broken_at(const Model& model, const TreeUsage& usage) {
  const Graph& g = model.graph();
  for (Vertex v = 0; v < g.vertex_count(); ++v) {
    if (v == g.root() || usage.robots_at[v] < 2) continue;
    Vertex parent = g.target(v, g.parent_port(v)).neighbour;
    if (parent != g.root() && usage.robots_at[parent] < 2) return v;
  }
  return g.root();
}

class Lemma3Subtree final : public checker::Property {
 public:
  std::string_view id() const override { return "lemma3-subtree"; }
  bool applies(const Model& model) const override {
    return within(model, kFaultFree) && (model.graph().is_tree());
  }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, kFaultFree, "the claim speaks of trees");
  }

  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    return broken_at(model, tree_usage(model, world)) == model.graph().root();
  }
  std::string explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    TreeUsage usage = tree_usage(model, world);
    Vertex v = broken_at(model, usage);
    Vertex parent = model.graph().target(v, model.graph().parent_port(v)).neighbour;
    return fmt::format("edge {}-{} is used by {} robots but edge into {} by only {}", parent, v,
                       usage.robots_at[v], parent, usage.robots_at[parent]);
  }
};

}  // namespace

const checker::Property& lemma3_subtree_property() {
  static const Lemma3Subtree property;
  return property;
}

}  // namespace mrdfs::properties
