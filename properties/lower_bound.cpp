// The lower bound of Section IV-A: on a tree every edge must be traversed
// twice and the farthest vertex reached and left, so "the general lower bound
// of the exploration time of a tree" is max(2e/k, 2r); on a graph every edge
// must be traversed once, max(e/k, 2r).
//
// Reading encoded: every execution's t_c is at least mrdfs::lower_bound(e, r,
// k, tree), compared exactly as rationals.
// Holds: no execution is faster than the bound (a failure would mean the
// model lets robots skip work, i.e. a bug in the model or in the bound).
#include <fmt/format.h>

#include "claims.hpp"
#include "mrdfs/model/bounds.hpp"

namespace mrdfs::properties {
namespace {

Rational bound_of(const Model& model) {
  const Graph& g = model.graph();
  return lower_bound(g.edge_count(), g.radius(), model.robots(), g.is_tree());
}

class LowerBound final : public checker::Property {
 public:
  std::string_view id() const override { return "lower-bound"; }
  bool applies(const Model& model) const override { return within(model, kTimeAndFaultFree); }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, kTimeAndFaultFree, "outside the claim's scope");
  }

  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    return bound_of(model) <= Rational{model.exploration_time(world), 1};
  }
  std::string explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    Rational b = bound_of(model);
    return fmt::format("t_c = {} < lower bound {}/{}", model.exploration_time(world), b.p, b.q);
  }
};

}  // namespace

const checker::Property& lower_bound_property() {
  static const LowerBound property;
  return property;
}

}  // namespace mrdfs::properties
