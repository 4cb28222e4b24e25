// Lemma 3's proof (Section IV-C), its conclusion: "So if j >= d, then the d
// outgoing edges are used by at most j, j-1, ..., j-d+1 robots. If j < d, then
// the outgoing edges are used by at most j, j-1, ..., 1, 1, ..., 1, 1, 1
// robots."
//
// Reading encoded, on trees, in the final world of every execution, at every
// vertex v: j = the number of distinct robots ever at v, d = the number of
// outgoing edges (to v's children), c_1 >= ... >= c_d the numbers of distinct
// robots that used them, sorted descending. Then c_a <= max(j-a+1, 1) for
// a = 1..d, which is the proof's list in both cases.
// Holds: the inequality holds at every vertex of every execution.
#include "claims.hpp"
#include "lemma3_counts.hpp"

namespace mrdfs::properties {
namespace {

class Lemma3Proof final : public checker::Property {
 public:
  std::string_view id() const override { return "lemma3-proof"; }
  bool applies(const Model& model) const override {
    return within(model, kFaultFree) && (model.graph().is_tree());
  }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, kFaultFree, "the claim speaks of trees");
  }

  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    TreeUsage usage = tree_usage(model, world);
    for (Vertex v = 0; v < model.graph().vertex_count(); ++v)
      if (proof_violation(usage.robots_at[v], outgoing_counts(usage, v)) != 0) return false;
    return true;
  }
  std::string explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    TreeUsage usage = tree_usage(model, world);
    for (Vertex v = 0; v < model.graph().vertex_count(); ++v) {
      const std::uint32_t j = usage.robots_at[v];
      std::vector<std::uint32_t> c = outgoing_counts(usage, v);
      std::size_t a = proof_violation(j, c);
      if (a != 0)
        return fmt::format("vertex {} is visited by j = {} robots and has d = {} outgoing edges used by {} robots; "
                           "the {}-th most used exceeds the proof's bound max(j-{}+1, 1)",
                           v, j, c.size(), counts_text(c), a, a);
    }
    return "no violation";
  }
};

}  // namespace

const checker::Property& lemma3_proof_property() {
  static const Lemma3Proof property;
  return property;
}

}  // namespace mrdfs::properties
