// The pieces of mutation analysis (`mrdfs mutants`; docs/claims.md): the
// mutants, one per seeded fault of the model (mrdfs::mutations()) and the
// literal reading of Algorithm 1 line 2, each added to a reading's rules;
// the reference verdicts they are judged against; and what killed them. A
// mutant is killed when a claim fails on it where the claim holds under the
// reading's canonical rules, when its search does not terminate within the
// state limit, or when certification rejects one of its executions.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mrdfs/certify/trace.hpp"
#include "mrdfs/checker/property.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/rules.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs::properties {

// What killed a mutant in one column: on how many instances, and the first.
struct Kill {
  std::uint64_t instances = 0;
  std::string first;  // the first instance and the explanation
};

// A mutant: a seeded fault (or the literal reading of Algorithm 1 line 2,
// which the issue lists among the faults to kill), added to each reading.
struct Mutant {
  std::string name, summary, reading;  // reading: where the fault is meant to show
  Mutation mutation = Mutation::none;
  bool literal_bounce = false;

  Rules under(Rules reading_rules) const {
    reading_rules.mutation = mutation;
    reading_rules.literal_bounce = reading_rules.literal_bounce || literal_bounce;
    return reading_rules;
  }
};

// The reference verdicts of one search of the canonical rules of a reading:
// the claims that apply there, and whether the search could be made at all.
struct Reference {
  std::vector<const checker::Property*> chosen;
  std::vector<std::string_view> ids;
  checker::SearchResult result;
  bool usable = false;  // complete, and no model limit hit
};

// Returns the mutants: one per seeded fault, in mutations() order, then literal-bounce.
std::vector<Mutant> seeded_mutants();

// Returns one execution of `model` under `policy` as a trace (moves and
// choices), for certification against the canonical model.
Trace policy_trace(const Model& model, Policy& policy);

}  // namespace mrdfs::properties
