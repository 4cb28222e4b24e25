// A run of `mrdfs prove` as a library call: the claims chosen by id, their
// parameters checked, every attempt made (or the run stopped between
// attempts), the combined verdict, and the JSON report. Interrupted runs
// prove nothing in all: their exit code is 3 unless a counterexample stands.
#pragma once

#include <atomic>
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mrdfs/proofs/claims.hpp"
#include "mrdfs/proofs/verdict.hpp"

namespace mrdfs::proofs {

// Returns the claims named by `ids` (all of them, in the table's order, if
// empty); throws InputError naming an unknown id.
std::vector<const Claim*> select_claims(const std::vector<std::string>& ids);

// Throws InputError naming the option of a parameter out of the range the
// encodings are measured on (--max-j 1..12, --max-k 1..19, ...).
void check_prove_options(const ProveOptions& options);

// What a run of claims found.
struct ProveRun {
  std::vector<ProofResult> results;  // every attempt made, in order
  std::size_t claims = 0, claims_done = 0;
  bool interrupted = false;          // a stop came before every attempt was made
  std::size_t counts[4] = {0, 0, 0, 0};  // by Verdict: proved, counterexample, unknown, timeout
  int exit_code = 0;  // 0 every attempt proved, 1 a counterexample, 3 unknown, timeout or interrupted
};

// Runs the claims with `options` (its on_result is called after every
// attempt, with the run so far); once `stop` is set, the claim in progress
// ends after the attempt that just ended and no other starts.
ProveRun prove_claims(const std::vector<const Claim*>& claims, ProveOptions options,
                      const std::function<void(const ProveRun&)>& after_attempt, const std::atomic<bool>* stop);

// Returns the run as `mrdfs prove --json` writes it.
nlohmann::json prove_json(const ProveRun& run, const ProveOptions& options);

}  // namespace mrdfs::proofs
