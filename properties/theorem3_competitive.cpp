// Theorem 3 (Section IV-C): "[e + r] is at most 3/2 of the optimum
// exploration time".
//
// Reading encoded: on a tree with k = 2, every execution's t_c is at most
// 3/2 OPT_2, with OPT_2 the exact offline optimum (mrdfs::offline_optimum:
// two closed walks from the root covering every edge, the longer as short as
// possible). Checked once per instance on the largest t_c over all executions;
// a failure's counterexample is an execution of that largest t_c.
// Holds: 2 max t_c <= 3 OPT_2. Not applicable for k != 2, a non-tree, or a
// tree with more than kMaxOptimumEdges edges (the exact optimum's cost).
// The scaled reading (issue 25, id theorem3-competitive-scaled): under
// durations:D, the largest t_c against D times 3/2 OPT_2 (OPT with unit
// traversals, every traversal taking D).
#include <fmt/format.h>

#include "claims.hpp"
#include "mrdfs/model/optimum.hpp"

namespace mrdfs::properties {
namespace {

class Theorem3Competitive final : public checker::Property {
 public:
  explicit Theorem3Competitive(TimeReading reading) : reading_(reading) {}
  std::string_view id() const override {
    return reading_ == TimeReading::scaled ? "theorem3-competitive-scaled" : "theorem3-competitive";
  }
  bool applies(const Model& model) const override {
    return within(model, needs()) &&
           (model.graph().is_tree() && model.robots() == 2 && model.graph().edge_count() <= kMaxOptimumEdges);
  }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, needs(),
                          fmt::format("the claim speaks of trees with at most {} edges and k = 2", kMaxOptimumEdges));
  }

  bool over_all_executions(const Model& model, const checker::InstanceSummary& summary) const override {
    return 2 * std::uint64_t{summary.max_exploration_time} <=
           3 * time_scale(model, reading_) * std::uint64_t{offline_optimum(model.graph(), 2).steps};
  }
  std::string explain_over_all(const Model& model, const checker::InstanceSummary& summary) const override {
    const std::uint32_t opt = offline_optimum(model.graph(), 2).steps;
    return fmt::format("the largest t_c = {} > {}3/2 OPT_2 = {}3/2 * {} = {}", summary.max_exploration_time,
                       scale_words(model, reading_), scale_words(model, reading_), opt,
                       1.5 * static_cast<double>(opt * time_scale(model, reading_)));
  }

 private:
  unsigned needs() const { return reading_needs(kTimeAndFaultFree, reading_); }
  TimeReading reading_;
};

}  // namespace

const checker::Property& theorem3_competitive_property() {
  static const Theorem3Competitive property(TimeReading::literal);
  return property;
}

const checker::Property& theorem3_competitive_scaled_property() {
  static const Theorem3Competitive property(TimeReading::scaled);
  return property;
}

}  // namespace mrdfs::properties
