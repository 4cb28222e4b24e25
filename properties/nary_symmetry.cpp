// Section V: "For N-ary trees, only one simulation per tree configuration was
// run since, due to the symmetry of the tree, the algorithm will make the
// robots explore the tree in the same way all the time."
//
// Reading encoded: on a full N-ary tree (N >= 1: every vertex at depth < r has
// exactly N children, every vertex at depth r is a leaf), every execution
// (every announcement order and tie) has the same exploration time:
// over all executions, min t_c = max t_c. "The same way" is read as "the same
// exploration time", the quantity the paper's figures plot.
// Holds: the least and the largest t_c agree. Not applicable on other graphs.
// A failure's counterexample is an execution of the largest t_c.
// The scaled reading (issue 25, id nary-symmetry-scaled): "the same
// exploration time" is a difference below one step; under durations:D a step
// stretches to D time units, so the times must differ by less than D.
#include <fmt/format.h>

#include "claims.hpp"

namespace mrdfs::properties {
namespace {

// Returns true iff g is a full N-ary tree of its radius, for some N >= 1.
bool is_full_nary(const Graph& g) {
  if (!g.is_tree() || g.edge_count() == 0) return false;
  const std::size_t n = g.degree(g.root());
  for (Vertex v = 0; v < g.vertex_count(); ++v) {
    const std::size_t children = g.degree(v) - (v == g.root() ? 0 : 1);
    const bool inner = g.depth(v) < g.radius();
    if (children != (inner ? n : 0)) return false;
  }
  return true;
}

class NarySymmetry final : public checker::Property {
 public:
  explicit NarySymmetry(TimeReading reading) : reading_(reading) {}
  std::string_view id() const override {
    return reading_ == TimeReading::scaled ? "nary-symmetry-scaled" : "nary-symmetry";
  }
  bool applies(const Model& model) const override {
    return within(model, needs()) && (is_full_nary(model.graph()));
  }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, needs(), "the claim speaks of full N-ary trees");
  }

  bool over_all_executions(const Model& model, const checker::InstanceSummary& summary) const override {
    return summary.max_exploration_time - summary.min_exploration_time < time_scale(model, reading_);
  }
  std::string explain_over_all(const Model& model, const checker::InstanceSummary& summary) const override {
    if (reading_ == TimeReading::scaled)
      return fmt::format("exploration times differ by D = {} or more: the least t_c is {}, the largest {}",
                         model.rules().longest_traversal(), summary.min_exploration_time,
                         summary.max_exploration_time);
    return fmt::format("exploration times differ between tie-break orders: the least t_c is {}, the largest {}",
                       summary.min_exploration_time, summary.max_exploration_time);
  }

 private:
  unsigned needs() const { return reading_needs(kTimeAndFaultFree, reading_); }
  TimeReading reading_;
};

}  // namespace

const checker::Property& nary_symmetry_property() {
  static const NarySymmetry property(TimeReading::literal);
  return property;
}

const checker::Property& nary_symmetry_scaled_property() {
  static const NarySymmetry property(TimeReading::scaled);
  return property;
}

}  // namespace mrdfs::properties
