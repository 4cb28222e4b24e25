// Section V: "it suggests the existence of a linear function of k, r and e
// that actually defines the exploration time or that at least upperbounds it
// more tightly."
//
// The tightest such bounds on the trees checked are found by `mrdfs prove
// linear-bound --robots K` (proofs/linear_bound.hpp): Z3's optimizer fits
// t_c <= a e/k + b r + c to the worst case of every rooted tree with 1..12
// edges, certified optimal, once with the least total slack over those trees
// and once lexicographically least (a, then b, then c). The coefficients found
// (docs/proofs.md, "Section V's linear bound") are recorded below, for
// k = 2, 3, 4, and these claims check them where they were not fitted: on
// larger trees (`mrdfs verify trees:e=13..15`) and on random executions of
// large random trees (`mrdfs sample random-tree:...`).
//
// Reading encoded: on a tree with k = 2, 3 or 4, every execution has
// t_c <= a e/k + b r + c, exact rationals. Not applicable for other k or on
// graphs. The scaled readings (issue 25, ids "-scaled"): under durations:D,
// t_c <= D (a e/k + b r + c).
// Holds: no execution exceeds the bound.
#include <array>

#include "claims.hpp"
#include "upper_bound_claim.hpp"

namespace mrdfs::properties {
namespace {

// The fits of `mrdfs prove linear-bound --robots K --max-edges 12` (k = 2..4).
constexpr std::array<LinearBoundCoefficients, 3> kLeastSlack{{
    {2, 1, 1, 1, 0, 1},  // k = 2: e + r (Theorem 3's bound)
    {3, 1, 1, 1, 0, 1},  // k = 3: e + r
    {8, 3, 4, 3, 0, 1},  // k = 4: 2e/3 + 4r/3
}};
constexpr std::array<LinearBoundCoefficients, 3> kLexicographic{{
    {2, 1, 1, 1, 0, 1},  // k = 2: e + r
    {2, 1, 4, 3, 8, 3},  // k = 3: 2e/3 + 4r/3 + 8/3
    {2, 1, 3, 2, 3, 2},  // k = 4: e/2 + 3r/2 + 3/2
}};

std::optional<Rational> bound_with(const Model& model, LinearBoundObjective objective) {
  if (!model.graph().is_tree()) return std::nullopt;
  const std::optional<LinearBoundCoefficients> c = recorded_linear_bound(model.robots(), objective);
  if (!c) return std::nullopt;
  // a e/k + b r + c over the common denominator a_q b_q c_q k.
  const std::uint64_t e = model.graph().edge_count(), r = model.graph().radius(), k = model.robots();
  return Rational{c->a_p * e * c->b_q * c->c_q + c->b_p * r * c->a_q * k * c->c_q + c->c_p * c->a_q * c->b_q * k,
                  c->a_q * c->b_q * c->c_q * k};
}

std::optional<Rational> least_slack(const Model& model) { return bound_with(model, LinearBoundObjective::least_slack); }
std::optional<Rational> lexicographic(const Model& model) {
  return bound_with(model, LinearBoundObjective::lexicographic);
}

}  // namespace

std::optional<LinearBoundCoefficients> recorded_linear_bound(std::size_t robots, LinearBoundObjective objective) {
  if (robots < 2 || robots > 4) return std::nullopt;
  return (objective == LinearBoundObjective::least_slack ? kLeastSlack : kLexicographic)[robots - 2];
}

const checker::Property& linear_bound_slack_property() {
  static const UpperBoundClaim property("linear-bound-slack", &least_slack, false,
                                        "the least-slack linear bound a e/k + b r + c =");
  return property;
}

const checker::Property& linear_bound_lex_property() {
  static const UpperBoundClaim property("linear-bound-lex", &lexicographic, false,
                                        "the lexicographically least linear bound a e/k + b r + c =");
  return property;
}

const checker::Property& linear_bound_slack_scaled_property() {
  static const UpperBoundClaim property("linear-bound-slack-scaled", &least_slack, false,
                                        "the least-slack linear bound a e/k + b r + c =", TimeReading::scaled);
  return property;
}

const checker::Property& linear_bound_lex_scaled_property() {
  static const UpperBoundClaim property("linear-bound-lex-scaled", &lexicographic, false,
                                        "the lexicographically least linear bound a e/k + b r + c =",
                                        TimeReading::scaled);
  return property;
}

}  // namespace mrdfs::properties
