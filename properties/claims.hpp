// The claim objects, one per file of properties/; registry.cpp tables them.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include <string>

#include "mrdfs/checker/property.hpp"

namespace mrdfs::properties {

// What a claim of the paper needs of the reading it is checked under
// (SEMANTICS.md, "Beyond the synchronous model"): the paper's analysis is of
// synchronous, fault-free robots, and a claim is evaluated under a new reading
// only where it still makes sense.
enum Needs : unsigned {
  kAnyReading = 0,
  kClock = 1,      // speaks of the exploration time t_c or of time steps
  kNoCrash = 2,    // speaks of every robot finishing
  kNoErasure = 4,  // speaks of the fault-free marks
  kFaultFree = kNoCrash | kNoErasure,
  kTimeAndFaultFree = kClock | kNoCrash | kNoErasure,
  kDurations = 8,  // the scaled reading of a time claim: durations:D only
};

// The two readings of a time claim under durations:D (issue 25): with the
// paper's bound as it stands (the claim's own id), and with the bound
// multiplied by D (the id with "-scaled"): every traversal taking D time units
// would stretch every synchronous execution by exactly D.
enum class TimeReading : std::uint8_t { literal, scaled };

// Returns the factor the reading multiplies a bound by: D under durations:D
// for the scaled reading, else 1.
inline std::uint64_t time_scale(const Model& model, TimeReading reading) {
  return reading == TimeReading::scaled ? model.rules().longest_traversal() : 1;
}

// Returns the needs of a time claim with `needs` in `reading`.
inline unsigned reading_needs(unsigned needs, TimeReading reading) {
  return reading == TimeReading::scaled ? needs | kDurations : needs;
}

// Returns "D * " for the scaled reading (for explanations), else "".
std::string scale_words(const Model& model, TimeReading reading);

// Returns why the model's reading lies outside what a claim needs, or "" if it
// does not.
std::string outside_reading(const Model& model, unsigned needs);

// Returns true iff the reading gives the claim what it needs.
inline bool within(const Model& model, unsigned needs) { return outside_reading(model, needs).empty(); }

// Returns outside_reading(model, needs), or `scope` if that is empty: the
// reason a claim with these needs and that scope does not apply.
std::string not_applicable(const Model& model, unsigned needs, const std::string& scope);

const checker::Property& lemma1_property();
const checker::Property& lemma2_property();
const checker::Property& theorem1_property();
const checker::Property& remark1_property();
const checker::Property& lower_bound_property();
const checker::Property& lemma3_subtree_property();
const checker::Property& lemma3_statement_property();
const checker::Property& lemma3_proof_property();
const checker::Property& lemma4_property();
const checker::Property& theorem2_property();
const checker::Property& theorem2_excess_property();
const checker::Property& theorem3_property();
const checker::Property& lemma5_property();
const checker::Property& theorem2_strict_property();
const checker::Property& theorem2_abstract_property();
const checker::Property& theorem3_competitive_property();
const checker::Property& remark3_property();
const checker::Property& nary_symmetry_property();
const checker::Property& alg1_equals_alg2_property();
const checker::Property& compact_device_property();
const checker::Property& termination_property();
const checker::Property& success_property();
const checker::Property& crash_tolerance_property();
const checker::Property& erasure_nontermination_property();
const checker::Property& sync_in_async_property();
const checker::Property& remark1_work_property();
const checker::Property& theorem3_work_property();
const checker::Property& remark2_property();
const checker::Property& lemma2_scaled_property();
const checker::Property& theorem1_scaled_property();
const checker::Property& remark1_scaled_property();
const checker::Property& lower_bound_scaled_property();
const checker::Property& lemma4_scaled_property();
const checker::Property& theorem2_scaled_property();
const checker::Property& theorem2_strict_scaled_property();
const checker::Property& theorem2_abstract_scaled_property();
const checker::Property& theorem3_scaled_property();
const checker::Property& theorem3_competitive_scaled_property();
const checker::Property& remark3_scaled_property();
const checker::Property& nary_symmetry_scaled_property();
const checker::Property& linear_bound_slack_property();
const checker::Property& linear_bound_lex_property();
const checker::Property& linear_bound_slack_scaled_property();
const checker::Property& linear_bound_lex_scaled_property();

// Section V's linear bounds as recorded (section5_linear_bound.cpp): t_c <=
// (a_p/a_q) e/k + (b_p/b_q) r + c_p/c_q, the fits of `mrdfs prove
// linear-bound` on every tree with 1..12 edges.
struct LinearBoundCoefficients {
  std::uint64_t a_p, a_q, b_p, b_q, c_p, c_q;
};
enum class LinearBoundObjective { least_slack, lexicographic };
// Returns the recorded bound for k robots (k = 2..4), or nullopt.
std::optional<LinearBoundCoefficients> recorded_linear_bound(std::size_t robots, LinearBoundObjective objective);

// Lemma 5's recursion f(k, r) (mrdfs::lemma5_recursion); the tests pass a
// broken one to see the claim fail.
using Lemma5Recursion = std::optional<std::uint64_t> (*)(std::uint64_t robots, std::uint64_t radius);
std::unique_ptr<checker::Property> make_lemma5_property(Lemma5Recursion recursion);

// Remark 2's equal distribution at the first return alone, without its bound on
// the multiplicities (the tests show that this half holds synchronously).
std::unique_ptr<checker::Property> make_remark2_split_property();

}  // namespace mrdfs::properties
