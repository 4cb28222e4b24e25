// Theorem 2 as the abstract simplifies it: "(for r > k, <= 2e/k + 2r^(k-1))".
//
// Reading encoded: on a tree whose radius exceeds the number of robots,
// every execution has t_c <= 2e/k + 2 r^(k-1) (exact rationals;
// mrdfs::theorem2_abstract_bound). Not applicable where r <= k.
// Holds: no execution exceeds the bound.
// The scaled reading (issue 25; claims.hpp, TimeReading), id "-scaled":
// under durations:D, t_c against D times the bound.
#include "claims.hpp"
#include "upper_bound_claim.hpp"

namespace mrdfs::properties {
namespace {

std::optional<Rational> bound_of(const Model& model) {
  if (!model.graph().is_tree() || model.graph().radius() <= model.robots()) return std::nullopt;
  return theorem2_abstract_bound(model.graph().edge_count(), model.graph().radius(), model.robots());
}

}  // namespace

const checker::Property& theorem2_abstract_property() {
  static const UpperBoundClaim property("theorem2-abstract", &bound_of, false, "2e/k + 2r^(k-1) =");
  return property;
}

const checker::Property& theorem2_abstract_scaled_property() {
  static const UpperBoundClaim property("theorem2-abstract-scaled", &bound_of, false, "2e/k + 2r^(k-1) =", TimeReading::scaled);
  return property;
}

}  // namespace mrdfs::properties
