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
};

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

// Lemma 5's recursion f(k, r) (mrdfs::lemma5_recursion); the tests pass a
// broken one to see the claim fail.
using Lemma5Recursion = std::optional<std::uint64_t> (*)(std::uint64_t robots, std::uint64_t radius);
std::unique_ptr<checker::Property> make_lemma5_property(Lemma5Recursion recursion);

// Remark 2's equal distribution at the first return alone, without its bound on
// the multiplicities (the tests show that this half holds synchronously).
std::unique_ptr<checker::Property> make_remark2_split_property();

}  // namespace mrdfs::properties
