// The three answers of Z3, turned into verdicts (see verdict.hpp).
#include "mrdfs/proofs/verdict.hpp"

#include <algorithm>
#include <sstream>

namespace mrdfs::proofs {

std::string_view verdict_name(Verdict verdict) {
  switch (verdict) {
    case Verdict::proved: return "proved";
    case Verdict::counterexample: return "counterexample";
    case Verdict::unknown: return "unknown";
    case Verdict::timeout: return "timeout";
  }
  return "unknown";
}

Verdict combine(const std::vector<Verdict>& verdicts) {
  auto any = [&](Verdict v) { return std::find(verdicts.begin(), verdicts.end(), v) != verdicts.end(); };
  if (any(Verdict::counterexample)) return Verdict::counterexample;
  if (any(Verdict::timeout)) return Verdict::timeout;
  if (any(Verdict::unknown)) return Verdict::unknown;
  return Verdict::proved;
}

z3::params timeout_params(z3::context& context, unsigned timeout_ms) {
  z3::params p(context);
  if (timeout_ms > 0) p.set("timeout", timeout_ms);
  return p;
}

Verdict verdict_of(z3::check_result answer, const std::string& reason_unknown) {
  switch (answer) {
    case z3::unsat: return Verdict::proved;
    case z3::sat: return Verdict::counterexample;
    case z3::unknown: break;
  }
  if (reason_unknown.find("timeout") != std::string::npos ||
      reason_unknown.find("canceled") != std::string::npos ||
      reason_unknown.find("resource") != std::string::npos)
    return Verdict::timeout;
  return Verdict::unknown;
}

Verdict check_negation(z3::solver& solver, ProofResult& result) {
  Stopwatch watch;
  const z3::check_result answer = solver.check();
  result.seconds = watch.seconds();
  std::string reason = answer == z3::unknown ? solver.reason_unknown() : std::string();
  result.verdict = verdict_of(answer, reason);
  if (answer == z3::sat) {
    std::ostringstream out;
    out << solver.get_model();
    if (!result.detail.empty()) result.detail += "\n";
    result.detail += out.str();
  } else if (answer == z3::unknown) {
    if (!result.detail.empty()) result.detail += "; ";
    result.detail += "Z3: " + reason;
  }
  return result.verdict;
}

}  // namespace mrdfs::proofs
