// The claim objects, one per file of properties/; registry.cpp tables them.
#pragma once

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

}  // namespace mrdfs::properties
