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
// The scaled reading (issue 25; claims.hpp, TimeReading), id "-scaled":
// under durations:D, t_c against D times the bound.
#include "claims.hpp"
#include "upper_bound_claim.hpp"

namespace mrdfs::properties {
namespace {

std::optional<Rational> bound_of(const Model& model) {
  if (!model.graph().is_tree()) return std::nullopt;
  return theorem2_bound(model.graph().edge_count(), model.graph().radius(), model.robots());
}

}  // namespace

const checker::Property& theorem2_property() {
  static const UpperBoundClaim property("theorem2", &bound_of, false, "Theorem 2's bound");
  return property;
}

const checker::Property& theorem2_scaled_property() {
  static const UpperBoundClaim property("theorem2-scaled", &bound_of, false, "Theorem 2's bound", TimeReading::scaled);
  return property;
}

}  // namespace mrdfs::properties
