// What `mrdfs sample` says (checker/sample.hpp): the seed line, the claims
// table with its "not exhaustive" line, the JSON report with the seed, and the
// command that reproduces a claim's smallest failing run.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mrdfs/checker/sweep.hpp"
#include "mrdfs/report/report.hpp"

namespace mrdfs::checker {

// Returns the line printed before the runs are drawn: the seed (so that a
// killed run can be drawn again) and the runs per combination, with its newline.
std::string sample_seed_line(std::uint64_t seed, std::uint64_t runs);

// Prints the claims table (print_claims_table) and the line that says the
// verdicts cover the `report.searches` runs drawn, not every execution.
void print_sample_table(std::ostream& out, const SweepReport& report, const std::vector<ClaimLabel>& labels);

// Returns the JSON report of a sample (report_json, mode "sampled") with
// "seed" and "runs_per_combination".
nlohmann::json sample_json(const SweepReport& report, const std::vector<ClaimLabel>& labels,
                           const std::vector<std::string>& specs, std::uint64_t seed, std::uint64_t runs);

// Returns the line that tells how to draw a failing claim's smallest run again
// (`mrdfs simulate --policy random --seed S`, S its run seed), with its newline.
// Requires totals.smallest.
std::string sample_reproduce_line(const ClaimTotals& totals, std::uint64_t seed);

}  // namespace mrdfs::checker
