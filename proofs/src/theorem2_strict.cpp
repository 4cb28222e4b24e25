// Theorem 2's strict inequality (6).
//
// Paper (Section IV-C): the exploration time is at most
//   min(2e, 2e/k + (2/k) C(k+r,k-1)) < 2e/k + (1 + k/r)^(k-1) (2/k!) r^(k-1),
// and the proof's growth estimate is (1/k) C(k+r,k-1) = (k+r)(k-1+r)...(2+r)/(k (k-1)!)
// < (k+r)^(k-1)/k!.
//
// Encoding, for a given k: the claim is the middle inequality
// (2/k) C(k+r,k-1) < (1+k/r)^(k-1) (2/k!) r^(k-1) for every real r >= 1, with
// (1+k/r)^(k-1) r^(k-1) multiplied out to (r+k)^(k-1) (r > 0), C(k+r,k-1) a real
// polynomial in r (polynomials.hpp). Its negation is asserted; unsat = proved
// for all real (hence integer) r >= 1; sat = a radius where it fails.
// For k <= 2 both sides are linear in r, and the detail also checks the whole
// of (6), min(2e, 2e/k + (2/k)C(k+r,k-1)) < right side, over integers e >= r >= 1
// (a tree of radius r has e >= r edges); for k >= 3 (6) follows from the middle
// inequality, the min being at most its second argument.
#include <fmt/format.h>

#include "mrdfs/proofs/arithmetic.hpp"
#include "mrdfs/proofs/polynomials.hpp"

namespace mrdfs::proofs {

ProofResult check_theorem2_strict(unsigned k, unsigned timeout_ms) {
  ProofResult result{"theorem2-strict", fmt::format("k={}", k), Verdict::unknown, 0, ""};
  {
    z3::context ctx;
    z3::solver solver(ctx);
    solver.set(timeout_params(ctx, timeout_ms));
    const z3::expr r = ctx.real_const("r");
    const z3::expr kk = real_constant(ctx, k);
    const z3::expr left = real_constant(ctx, 2) * binomial_polynomial(r + kk, k - 1) / kk;
    const z3::expr right = real_constant(ctx, 2) * power(r + kk, k - 1) /
                           real_constant(ctx, static_cast<std::int64_t>(factorial(k)));
    solver.add(r >= 1);
    solver.add(left >= right);
    result.detail = "(2/k)C(k+r,k-1) < (2/k!)(r+k)^(k-1) for all real r >= 1";
    check_negation(solver, result);
    if (result.verdict == Verdict::counterexample) {
      const z3::model m = solver.get_model();
      result.detail += fmt::format("; fails at r = {}: left = {}, right = {}", m.eval(r, true).to_string(),
                                   m.eval(left, true).to_string(), m.eval(right, true).to_string());
      // Are the two sides the same polynomial? Then "<" fails at every r.
      z3::solver differ(ctx);
      differ.set(timeout_params(ctx, timeout_ms));
      differ.add(r >= 1);
      differ.add(left != right);
      if (differ.check() == z3::unsat) result.detail += "; the two sides are equal for every real r >= 1";
    }
  }
  if (k <= 2) {
    // The whole of (6), with the min and e, over the integers.
    z3::context ctx;
    z3::solver solver(ctx);
    solver.set(timeout_params(ctx, timeout_ms));
    const z3::expr e = ctx.int_const("e"), r = ctx.int_const("r");
    const z3::expr er = z3::to_real(e), rr = z3::to_real(r), kk = real_constant(ctx, k);
    const z3::expr two = real_constant(ctx, 2);
    const z3::expr bound = two * er / kk + two * binomial_polynomial(rr + kk, k - 1) / kk;
    const z3::expr smaller = z3::ite(two * er < bound, two * er, bound);
    const z3::expr right =
        two * er / kk + two * power(rr + kk, k - 1) / real_constant(ctx, static_cast<std::int64_t>(factorial(k)));
    solver.add(r >= 1 && e >= r);
    solver.add(smaller >= right);
    ProofResult whole{"theorem2-strict", "", Verdict::unknown, 0, ""};
    const Verdict v = check_negation(solver, whole);
    result.seconds += whole.seconds;
    if (v == Verdict::counterexample) {
      const z3::model m = solver.get_model();
      result.detail += fmt::format("; (6) with min(2e,.) over integers e >= r >= 1: fails, e.g. e = {}, r = {}: {} < {} is false",
                                   m.eval(e, true).to_string(), m.eval(r, true).to_string(),
                                   m.eval(smaller, true).to_string(), m.eval(right, true).to_string());
    } else {
      result.detail += fmt::format("; (6) with min(2e,.) over integers e >= r >= 1: {}", verdict_name(v));
    }
  }
  return result;
}

}  // namespace mrdfs::proofs
