// The claim objects, one per file of properties/; registry.cpp tables them.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "mrdfs/checker/property.hpp"

namespace mrdfs::properties {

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

// Lemma 5's recursion f(k, r) (mrdfs::lemma5_recursion); the tests pass a
// broken one to see the claim fail.
using Lemma5Recursion = std::optional<std::uint64_t> (*)(std::uint64_t robots, std::uint64_t radius);
std::unique_ptr<checker::Property> make_lemma5_property(Lemma5Recursion recursion);

}  // namespace mrdfs::properties
