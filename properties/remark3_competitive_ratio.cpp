// Remark 3 (Section IV-C): "with k robots, no strategy can guarantee a
// competitive factor better than 2 - 1/k."
//
// The remark is about every online strategy on all trees, so the instances a
// sweep checks cannot confirm or refute it; what they can show is how close
// MR-DFS comes: the tightness table of `mrdfs verify --tightness` reports, per
// (e, k), the worst t_c / OPT_k reached, against 2 - 1/k.
// Reading encoded (the part a sweep can check): no execution beats the offline
// optimum, min t_c >= OPT_k (mrdfs::offline_optimum) on every tree — a ratio
// below 1 would mean the model explores less than a tree. A failure means a
// model bug; its counterexample is an execution of the least t_c.
// Holds: every execution takes at least OPT_k. Not applicable on non-trees
// and on trees with more than kMaxOptimumEdges edges (the exact optimum's cost).
#include <fmt/format.h>

#include "claims.hpp"
#include "mrdfs/model/optimum.hpp"

namespace mrdfs::properties {
namespace {

class Remark3 final : public checker::Property {
 public:
  std::string_view id() const override { return "remark3"; }
  bool applies(const Model& model) const override {
    return within(model, kTimeAndFaultFree) && (model.graph().is_tree() && model.graph().edge_count() <= kMaxOptimumEdges);
  }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, kTimeAndFaultFree, fmt::format("the claim speaks of trees with at most {} edges (the exact offline optimum)", kMaxOptimumEdges));
  }

  Witness over_all_witness() const override { return Witness::least_time; }

  bool over_all_executions(const Model& model, const checker::InstanceSummary& summary) const override {
    return summary.min_exploration_time >= offline_optimum(model.graph(), model.robots()).steps;
  }
  std::string explain_over_all(const Model& model, const checker::InstanceSummary& summary) const override {
    return fmt::format("an execution ends at t_c = {}, before the offline optimum OPT_{} = {}",
                       summary.min_exploration_time, model.robots(),
                       offline_optimum(model.graph(), model.robots()).steps);
  }
};

}  // namespace

const checker::Property& remark3_property() {
  static const Remark3 property;
  return property;
}

}  // namespace mrdfs::properties
