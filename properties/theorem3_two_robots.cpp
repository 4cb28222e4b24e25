// Theorem 3 (Section IV-C): "The MR-DFS algorithm with two robots explores a
// tree with e edges and radius r in time at most e + r."
//
// Reading encoded: on a tree with k = 2, every execution's t_c <= e + r
// (mrdfs::theorem3_bound). The theorem's competitive half is the claim
// theorem3-competitive (theorem3_competitive.cpp).
// Holds: no execution exceeds e + r. Not applicable for k != 2 or a non-tree.
// The scaled reading (issue 25; claims.hpp, TimeReading), id "-scaled":
// under durations:D, t_c against D times the bound.
#include "claims.hpp"
#include "upper_bound_claim.hpp"

namespace mrdfs::properties {
namespace {

std::optional<Rational> bound_of(const Model& model) {
  if (!model.graph().is_tree() || model.robots() != 2) return std::nullopt;
  return Rational{theorem3_bound(model.graph().edge_count(), model.graph().radius()), 1};
}

}  // namespace

const checker::Property& theorem3_property() {
  static const UpperBoundClaim property("theorem3", &bound_of, false, "e + r =");
  return property;
}

const checker::Property& theorem3_scaled_property() {
  static const UpperBoundClaim property("theorem3-scaled", &bound_of, false, "e + r =", TimeReading::scaled);
  return property;
}

}  // namespace mrdfs::properties
