// Theorem 2 as the abstract and (6) state it: "For trees with e edges and
// radius r, the exploration time is less than
//   2e/k + (1 + k/r)^(k-1) (2/k!) r^(k-1)."
//
// Reading encoded: on a tree with r >= 1, every execution has t_c strictly
// less than 2e/k + 2 (r+k)^(k-1) / k! (the product multiplied out, exact
// rationals; mrdfs::theorem2_strict_bound). The Z3 proofs show the paper's
// step (2/k) C(k+r, k-1) < that bound fails at k = 1 and 2 (equality), so this
// strict bound is not implied by Theorem 2 there; the executions may still
// meet it, and this claim checks whether they do.
// Holds: no execution reaches the bound.
// The scaled reading (issue 25; claims.hpp, TimeReading), id "-scaled":
// under durations:D, t_c against D times the bound.
#include "claims.hpp"
#include "upper_bound_claim.hpp"

namespace mrdfs::properties {
namespace {

std::optional<Rational> bound_of(const Model& model) {
  if (!model.graph().is_tree() || model.graph().radius() == 0) return std::nullopt;
  return theorem2_strict_bound(model.graph().edge_count(), model.graph().radius(), model.robots());
}

}  // namespace

const checker::Property& theorem2_strict_property() {
  static const UpperBoundClaim property("theorem2-strict", &bound_of, true,
                                        "2e/k + (1+k/r)^(k-1) (2/k!) r^(k-1) =");
  return property;
}

const checker::Property& theorem2_strict_scaled_property() {
  static const UpperBoundClaim property("theorem2-strict-scaled", &bound_of, true,
                                        "2e/k + (1+k/r)^(k-1) (2/k!) r^(k-1) =", TimeReading::scaled);
  return property;
}

}  // namespace mrdfs::properties
