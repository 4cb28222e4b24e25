// The lower bound of Section IV-A: on a tree every edge must be traversed
// twice and the farthest vertex reached and left, so "the general lower bound
// of the exploration time of a tree" is max(2e/k, 2r); on a graph every edge
// must be traversed once, max(e/k, 2r).
//
// Reading encoded: every execution's t_c is at least mrdfs::lower_bound(e, r,
// k, tree), compared exactly as rationals.
// Holds: no execution is faster than the bound (a failure would mean the
// model lets robots skip work, i.e. a bug in the model or in the bound).
// The scaled reading (issue 25, id lower-bound-scaled): under durations:D,
// t_c >= D max(...), as if every traversal took D; traversals of 1 time unit
// are allowed too, so this reading is expected to fail.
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
  explicit LowerBound(TimeReading reading) : reading_(reading) {}
  std::string_view id() const override {
    return reading_ == TimeReading::scaled ? "lower-bound-scaled" : "lower-bound";
  }
  bool applies(const Model& model) const override { return within(model, reading_needs(kTimeAndFaultFree, reading_)); }
  std::string not_applicable_reason(const Model& model) const override {
    return not_applicable(model, reading_needs(kTimeAndFaultFree, reading_), "outside the claim's scope");
  }

  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    return scaled(model) <= Rational{model.exploration_time(world), 1};
  }
  std::string explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    Rational b = scaled(model);
    return fmt::format("t_c = {} < {}lower bound = {}/{}", model.exploration_time(world),
                       scale_words(model, reading_), b.p, b.q);
  }

 private:
  Rational scaled(const Model& model) const {
    const Rational b = bound_of(model);
    return Rational{b.p * time_scale(model, reading_), b.q};
  }
  TimeReading reading_;
};

}  // namespace

const checker::Property& lower_bound_property() {
  static const LowerBound property(TimeReading::literal);
  return property;
}

const checker::Property& lower_bound_scaled_property() {
  static const LowerBound property(TimeReading::scaled);
  return property;
}

}  // namespace mrdfs::properties
