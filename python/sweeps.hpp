// The module's sweeps, in C++: verify (the exhaustive sweep of `mrdfs
// verify`), mutants (the mutation analysis of `mrdfs mutants`) and the
// claims catalogue (`mrdfs claims`), each calling the same library functions
// as the command and returning a plain struct that module.cpp exposes. A
// verdict is the report's word for it ("holds", "fails", "unknown", "not
// applicable"...): never more than was checked.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mrdfs/checker/sweep_settings.hpp"

namespace mrdfs::python {

// What a verify sweep found: the claims' verdicts, as the JSON report of
// `mrdfs verify --json` gives them (the same report, in `json`).
struct SweepVerdicts {
  std::vector<std::string> specs;
  bool complete = false;   // every instance searched to the end
  std::string stopped_by;  // why not, if not
  int exit_code = 0;       // `mrdfs verify`'s: 0 every claim holds, 1 a counterexample, 3 incomplete
  std::map<std::string, std::string> claims;  // claim id -> the sweep's verdict on it
  std::uint64_t instances = 0;                // instances searched
  std::string table;                          // the claims table the command prints
  std::string json;                           // the JSON report (docs/report-format.md)
};

// Runs the sweep `mrdfs verify SPEC... --claims C --robots R --variant V ...`
// runs (settings spelt as its options; the deadline counted from now), and
// writes each failing claim's smallest counterexample into `counterexamples`
// (a directory, made if missing) unless empty. Throws InputError with the
// command's words for what it refuses.
SweepVerdicts verify(const std::vector<std::string>& specs, const std::string& claims,
                     const checker::SweepSettings& settings, bool tightness, const std::string& counterexamples);

// One mutant of the kill matrix.
struct MutantVerdict {
  std::string name, summary, meant_for;
  std::vector<std::string> killed_under;  // the readings that killed it
  std::map<std::string, std::uint64_t> killed_by;  // column (claim id, no-termination, certify) -> instances
  std::map<std::string, std::string> examples;     // reading -> what killed it there, first
  bool survives = false;  // no reading killed it (on what was checked: see complete)
};

// The kill matrix of `mrdfs mutants`.
struct MutationVerdicts {
  std::vector<std::string> specs, variants;
  std::vector<MutantVerdict> mutants;
  std::size_t killed = 0, survivors = 0;
  bool complete = true;  // false: stopped, a survivor may still be killed by the rest
  int exit_code = 0;     // the command's: 0 every mutant killed, 1 a survivor, 3 incomplete
  std::string json;      // the command's --json
};

// Runs the mutation analysis `mrdfs mutants SPEC... --robots R --variants V
// --max-states N` runs. Throws InputError with the command's words.
MutationVerdicts mutants(const std::vector<std::string>& specs, const std::string& robots,
                         const std::string& variants, std::uint64_t max_states);

// One claim of the catalogue (`mrdfs claims`).
struct ClaimInfo {
  std::string id, scope, when, statement;
};

// Returns the claims `verify` checks, in the paper's order.
std::vector<ClaimInfo> claim_catalogue();

}  // namespace mrdfs::python
