// What a proof attempt answers, and how a Z3 answer becomes one.
//
// Every claim is proved by asserting its negation (Z3's examples/c++/example.cpp):
// `unsat` means no counterexample exists, so the claim is proved; `sat` means a
// counterexample exists, and its model is printed; `unknown` means Z3 gave up,
// and is reported as unknown or, if the solver's timeout expired, as timeout.
// Neither unknown nor timeout is ever counted as proved.
#pragma once

#include <chrono>
#include <string>
#include <string_view>
#include <vector>

#include <z3++.h>

namespace mrdfs::proofs {

enum class Verdict { proved, counterexample, unknown, timeout };

// Returns "proved", "counterexample", "unknown" or "timeout".
std::string_view verdict_name(Verdict verdict);

// One proof attempt: which claim, for which parameters, what came out.
struct ProofResult {
  std::string claim;       // a claim id, e.g. "lemma3-proof"
  std::string parameters;  // e.g. "j=3 d=2"
  Verdict verdict = Verdict::unknown;
  double seconds = 0;
  std::string detail;      // the counterexample, or what was assumed, or why unknown
};

// Returns the combined verdict of several attempts: counterexample if any is
// one, else timeout if any timed out, else unknown if any is unknown, else proved.
Verdict combine(const std::vector<Verdict>& verdicts);

// Returns Z3 parameters with the given timeout (milliseconds; 0 = none).
z3::params timeout_params(z3::context& context, unsigned timeout_ms);

// Turns a check result into a verdict for a negated claim: unsat -> proved,
// sat -> counterexample, unknown -> timeout if reason says so, else unknown.
Verdict verdict_of(z3::check_result answer, const std::string& reason_unknown);

// Measures wall-clock seconds since construction.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};

// Checks `solver` (which holds a negated claim) and fills verdict, seconds and,
// for sat, the model text (for unknown, Z3's reason). Returns the verdict.
Verdict check_negation(z3::solver& solver, ProofResult& result);

}  // namespace mrdfs::proofs
