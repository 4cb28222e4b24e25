// Reading what the JSON reports of `mrdfs verify` and `mrdfs prove` say
// (docs/report-format.md), for the pages written from them: the findings page
// (page.hpp) and the HTML report (html/). A report is a parsed JSON value and
// the file it came from, so that every message about a missing field names
// the file.
#pragma once

#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace mrdfs::findings {

// A parsed report and where it came from ("docs/findings/verify.json", or
// "the run" for a report that was never written to a file).
struct Report {
  nlohmann::json json;
  std::string file;
};

// Returns the value of `key` in `j`, or throws InputError naming the file and the key.
const nlohmann::json& field(const nlohmann::json& j, const char* key, const std::string& file);

// Throws InputError unless `report` is a report of `mrdfs verify --json` or
// `mrdfs sample --json` of the version this build writes.
void check_verify_report(const Report& report);

// Returns "1..8" or "2, 4" for a set of sizes or robot counts.
std::string ranges(const std::set<std::size_t>& values);

// Returns the report's specs as "`trees:e=1..8` `graphs:n=2..5`".
std::string specs_text(const Report& report);

// Returns, per family, where `claim` was decided under `variant`:
// "trees e = 1..8, k = 1..3; graphs n = 2..5, k = 1..3" ("nowhere" if nowhere).
std::string checked_on(const nlohmann::json& rows, const std::string& claim, const std::string& variant);

// Returns a counterexample's joint moves as "0:(0,1) 1:(0,-) ..." (time:(port of each robot)).
std::string moves_text(const nlohmann::json& joint_moves);

// Returns where a counterexample ends, in its reading's terms: "t = 12"
// under a clock, "22 events" under async, "9 steps" without a clock, "a lasso
// looping from step 5" (or "from event 3") for a run that never ends.
std::string breaks_at(const nlohmann::json& counterexample);

// Returns true iff a claim of a report is existential (erasure-nontermination:
// "some run never terminates"): its smallest counterexample is a witness that
// confirms it, not a refutation.
bool existential(const nlohmann::json& claim);

// Returns the command that writes the counterexample of `claim` as a trace.
std::string replay_command(const nlohmann::json& counterexample, const std::string& claim);

// How a claim fared under one rule variant over a report's rows.
struct VariantCell {
  std::size_t decided = 0;  // searches on which the claim applied and was decided
  std::size_t fails = 0;    // searches on which it failed
  std::size_t undecided = 0;  // searches on which it applied and a limit left it undecided
  // decided == 0: why the claim does not apply there (the reading's reason, as
  // the claim gives it, or that no instance of the sweep is in its scope).
  std::string not_applicable;
};

// Returns a decided or cut-short cell's text: `fails` (a format with the
// number of failing searches) if it fails anywhere, else "undecided (N
// searches cut short)" if a limit left it undecided on any search, else "holds".
std::string cell_text(const VariantCell& cell, std::string_view fails);

// The variant x claim matrix of a report: its variants in the order of its
// "variants" list (else of its rows), its claims in the order of its claims
// list, and per pair the cell.
struct VariantMatrix {
  std::vector<std::string> variants;
  std::vector<std::string> claims;
  std::map<std::string, std::map<std::string, VariantCell>> cells;  // claim -> variant -> cell
  // Per variant: the searches a limit stopped (--max-states), whose claims are undecided.
  std::map<std::string, std::size_t> incomplete;

  VariantCell cell(const std::string& claim, const std::string& variant) const;
};

// Returns the variant x claim matrix of the report's rows and claims.
VariantMatrix variant_matrix(const Report& report);

// Returns why `claim` is decided on no search under `variant`: the reason
// the claim gives on a probe instance of that reading (the single edge, with
// 2 robots, or f + 1 under crash:f), which names the reading where the
// reading is what excludes it; else that no instance is in its scope.
std::string not_applicable_reason(const std::string& claim, const std::string& variant);

// The worst t_c / OPT_k of the tightness table for one k: what Remark 3's
// 2 - 1/k is compared with.
struct Remark3Worst {
  double value = 0;
  std::string ratio;     // "5/3"
  std::string instance;  // where it is reached
};

// Returns whether a tightness row is one the pages show: canonical rules, a
// tree family (the rooted graphs that are trees are in rows by vertices).
bool shown_tightness_row(const nlohmann::json& row);

// Returns, per k, the worst t_c / OPT_k over the shown tightness rows
// (empty if the report has no tightness table or no "opt" measure).
std::map<std::size_t, Remark3Worst> remark3_worst(const Report& report);

}  // namespace mrdfs::findings
