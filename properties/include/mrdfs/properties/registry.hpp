// The table of the paper's claims that the checker can verify.
//
// One row per claim: its id, the paper's statement, its scope and when it is
// checked. The CLI's --claims names, its help text, the claims table of the
// report and docs/claims.md all come from this one table.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "mrdfs/checker/property.hpp"
#include "mrdfs/report/report.hpp"

namespace mrdfs::properties {

struct Claim {
  std::string_view id;         // e.g. "lemma1"
  std::string_view statement;  // the paper's words, or the reading encoded
  checker::Scope scope;        // trees or graphs
  std::string_view when;       // "per step", "at the end of each execution", "over all executions"
  const checker::Property& (*property)();
};

// Returns every claim, in the paper's order.
std::span<const Claim> claims();

// Returns the claim with that id, or nullptr.
const Claim* find_claim(std::string_view id);

// Parses "all" or a comma-separated list of claim ids; throws InputError
// naming the unknown id and listing the known ones.
std::vector<const Claim*> parse_claims(std::string_view list);

// Returns the properties of the given claims, in the same order.
std::vector<const checker::Property*> properties_of(std::span<const Claim* const> chosen);

// Returns the report labels (id, scope, statement) of the given claims, in the same order.
std::vector<checker::ClaimLabel> labels_of(std::span<const Claim* const> chosen);

}  // namespace mrdfs::properties
