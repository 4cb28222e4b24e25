// The table of claims that `mrdfs prove` can prove, one entry per claim id.
// The CLI's help, its table and its JSON report all come from this table.
#pragma once

#include <functional>
#include <span>
#include <string_view>
#include <vector>

#include "mrdfs/proofs/lemma3.hpp"
#include "mrdfs/proofs/verdict.hpp"

namespace mrdfs::proofs {

struct ProveOptions {
  unsigned max_j = 6;              // Lemma 3: robots reaching v
  unsigned max_d = 6;              // Lemma 3: outgoing edges of v
  unsigned max_k = 12;             // Lemma 5, Theorem 2: robots (for the binomial sum: a)
  unsigned max_edges = 5;          // offline optimum: tree size
  unsigned max_robots = 3;         // offline optimum: robots
  unsigned max_vertices = 6;       // bounded model checking: tree size n
  unsigned timeout_seconds = 60;   // per Z3 query
  // Called after every result, as soon as it is known (for live output).
  std::function<void(const ProofResult&)> on_result;
};

struct Claim {
  std::string_view id;
  std::string_view summary;     // one line, the paper's words
  std::string_view parameters;  // which options it reads
  std::vector<ProofResult> (*run)(const ProveOptions&);
};

// Returns the table of claims, in the order the paper states them.
std::span<const Claim> claims();

// Returns the claim with this id, or nullptr.
const Claim* find_claim(std::string_view id);

// Settles one Lemma 3 query: free durations first; if sat, synchronised
// returns; if still sat, a schedule with a common arrival is sought and replayed
// on a spider through the model. Verdict: proved (under the abstraction named
// in the detail), counterexample only if the model realised it, else unknown
// or timeout. The rule, reading and timeout come from `query`.
Lemma3Outcome settle_lemma3(Lemma3Query query, std::string claim);

}  // namespace mrdfs::proofs
