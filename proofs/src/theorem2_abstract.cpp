// Theorem 2's bound for r >= k, as quoted in the abstract.
//
// Paper (proof of Theorem 2): "(1/k) C(k+r,k-1) < (1+k/r)^(k-1) (1/k!) r^(k-1).
// For r >= k this is less than 2^(k-1)/k! r^(k-1) <= r^(k-1)", so the
// exploration time 2e/k + (2/k)C(k+r,k-1) is below 2e/k + 2 r^(k-1).
//
// Encoding, for a given k: the claim is (1/k) C(k+r,k-1) <= r^(k-1) for every
// real r >= k (hence for r > k and for integers); its negation is asserted,
// unsat = proved. The detail also checks the paper's intermediate, strict step
// (1/k) C(k+r,k-1) < 2^(k-1)/k! r^(k-1) for r >= k, and prints where it fails.
#include <fmt/format.h>

#include "mrdfs/proofs/arithmetic.hpp"
#include "mrdfs/proofs/polynomials.hpp"

namespace mrdfs::proofs {

namespace {


// Solves "r >= k and not (left OP right)"; appends to result.
Verdict check_one(unsigned k, unsigned timeout_ms, bool strict, bool paper_intermediate, ProofResult& result,
                  const std::string& label) {
  z3::context ctx;
  z3::solver solver(ctx);
  solver.set(timeout_params(ctx, timeout_ms));
  const z3::expr r = ctx.real_const("r");
  const z3::expr kk = real_constant(ctx, k);
  const z3::expr left = binomial_polynomial(r + kk, k - 1) / kk;
  z3::expr right = power(r, k - 1);
  if (paper_intermediate)
    right = real_constant(ctx, std::int64_t{1} << (k - 1)) * right /
            real_constant(ctx, static_cast<std::int64_t>(factorial(k)));
  solver.add(r >= kk);
  solver.add(strict ? left >= right : left > right);
  ProofResult part{"", "", Verdict::unknown, 0, ""};
  const Verdict v = check_negation(solver, part);
  result.seconds += part.seconds;
  if (!result.detail.empty()) result.detail += "; ";
  result.detail += label + ": " + std::string(verdict_name(v));
  if (v == Verdict::counterexample) {
    const z3::model m = solver.get_model();
    result.detail += fmt::format(" at r = {} (left {}, right {})", m.eval(r, true).to_string(),
                                 m.eval(left, true).to_string(), m.eval(right, true).to_string());
  } else if (v != Verdict::proved) {
    result.detail += " (" + part.detail + ")";
  }
  return v;
}

}  // namespace

ProofResult check_theorem2_abstract(unsigned k, unsigned timeout_ms) {
  ProofResult result{"theorem2-abstract", fmt::format("k={}", k), Verdict::unknown, 0, ""};
  result.verdict = check_one(k, timeout_ms, false, false, result, "(1/k)C(k+r,k-1) <= r^(k-1) for real r >= k");
  check_one(k, timeout_ms, true, true, result, "paper's step (1/k)C(k+r,k-1) < 2^(k-1)/k! r^(k-1) for r >= k");
  return result;
}

}  // namespace mrdfs::proofs
