// Lemma 3, second sentence (Section IV-C), the "decreasing branching
// property": "If a vertex is visited by j robots, then among the outgoing
// edges there is at most one edge that is taken by all j robots, and at most
// i+1 edges that are taken by at least j-i robots, for i = 0, ..., j-1."
//
// Reading encoded, on trees, in the final world of every execution, at every
// vertex v: j = the number of distinct robots ever at v; the outgoing edges are
// the edges to v's children (away from the root); an edge is "taken" by the
// distinct robots that used it. For every i = 0..j-1, at most i+1 outgoing
// edges are taken by at least j-i robots, read literally (so i = j-1 says at
// most j outgoing edges are used at all). The proof's own list is the claim
// lemma3-proof (lemma3_proof.cpp).
// Holds: the inequality holds at every vertex of every execution.
#include "claims.hpp"
#include "lemma3_counts.hpp"

namespace mrdfs::properties {
namespace {

class Lemma3Statement final : public checker::Property {
 public:
  std::string_view id() const override { return "lemma3-statement"; }
  bool applies(const Model& model) const override {
    return within(model, kFaultFree) && (model.graph().is_tree());
  }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, kFaultFree, "the claim speaks of trees");
  }

  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    TreeUsage usage = tree_usage(model, world);
    for (Vertex v = 0; v < model.graph().vertex_count(); ++v)
      if (statement_violation(usage.robots_at[v], outgoing_counts(usage, v)) >= 0) return false;
    return true;
  }
  std::string explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    TreeUsage usage = tree_usage(model, world);
    for (Vertex v = 0; v < model.graph().vertex_count(); ++v) {
      const std::uint32_t j = usage.robots_at[v];
      std::vector<std::uint32_t> c = outgoing_counts(usage, v);
      long i = statement_violation(j, c);
      if (i >= 0)
        return fmt::format("vertex {} is visited by j = {} robots, its outgoing edges by {} robots; for i = {} more than "
                           "i+1 = {} edges are taken by at least j-i = {} robots",
                           v, j, counts_text(c), i, i + 1, static_cast<long>(j) - i);
    }
    return "no violation";
  }
};

}  // namespace

const checker::Property& lemma3_statement_property() {
  static const Lemma3Statement property;
  return property;
}

}  // namespace mrdfs::properties
