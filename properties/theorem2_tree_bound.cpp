// Theorem 2 (Section IV-C): "The MR-DFS algorithm explores a tree with e
// edges and radius r using k robots in time is at most
//   min(2e, 2e/k + (2/k) C(k+r, k-1))."
//
// Reading encoded: on a tree, every execution's t_c is at most
// mrdfs::theorem2_bound(e, r, k), compared exactly as rationals. (The strict
// "<" the proof derives in (7) is not what the theorem states; the theorem's
// "at most" is checked.)
// Holds: no execution exceeds the bound. Not applicable if C(k+r, k-1)
// overflows 64 bits (never for the instances the checker can search).
#include <fmt/format.h>

#include "claims.hpp"
#include "mrdfs/model/bounds.hpp"

namespace mrdfs::properties {
namespace {

std::optional<Rational> bound_of(const Model& model) {
  return theorem2_bound(model.graph().edge_count(), model.graph().radius(), model.robots());
}

class Theorem2 final : public checker::Property {
 public:
  std::string_view id() const override { return "theorem2"; }
  bool applies(const Model& model) const override { return model.graph().is_tree() && bound_of(model); }

  bool at_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    return Rational{model.exploration_time(world), 1} <= *bound_of(model);
  }
  std::string explain_end(const Model& model, const std::uint8_t* world, checker::ConstMonitor) const override {
    Rational b = *bound_of(model);
    return fmt::format("t_c = {} > Theorem 2's bound {}/{}", model.exploration_time(world), b.p, b.q);
  }
};

}  // namespace

const checker::Property& theorem2_property() {
  static const Theorem2 property;
  return property;
}

}  // namespace mrdfs::properties
