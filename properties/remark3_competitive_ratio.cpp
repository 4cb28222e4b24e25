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
// The scaled reading (issue 25, id remark3-scaled): under durations:D,
// min t_c >= D OPT_k, as if every traversal took D; traversals of one time
// unit are allowed too, so this reading is expected to fail.
#include <fmt/format.h>

#include "claims.hpp"
#include "mrdfs/model/optimum.hpp"

namespace mrdfs::properties {
namespace {

class Remark3 final : public checker::Property {
 public:
  explicit Remark3(TimeReading reading) : reading_(reading) {}
  std::string_view id() const override { return reading_ == TimeReading::scaled ? "remark3-scaled" : "remark3"; }
  bool applies(const Model& model) const override {
    return within(model, needs()) && (model.graph().is_tree() && model.graph().edge_count() <= kMaxOptimumEdges);
  }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(
        model, needs(),
        fmt::format("the claim speaks of trees with at most {} edges (the exact offline optimum)", kMaxOptimumEdges));
  }

  Witness over_all_witness() const override { return Witness::least_time; }
  bool over_all_executions(const Model& model, const checker::InstanceSummary& summary) const override {
    return summary.min_exploration_time >= time_scale(model, reading_) * offline_optimum(model.graph(), model.robots()).steps;
  }
  std::string explain_over_all(const Model& model, const checker::InstanceSummary& summary) const override {
    return fmt::format("an execution ends at t_c = {}, before {}the offline optimum OPT_{} = {}",
                       summary.min_exploration_time, scale_words(model, reading_), model.robots(),
                       offline_optimum(model.graph(), model.robots()).steps);
  }

 private:
  unsigned needs() const { return reading_needs(kTimeAndFaultFree, reading_); }
  TimeReading reading_;
};

}  // namespace

const checker::Property& remark3_property() {
  static const Remark3 property(TimeReading::literal);
  return property;
}

const checker::Property& remark3_scaled_property() {
  static const Remark3 property(TimeReading::scaled);
  return property;
}

}  // namespace mrdfs::properties
