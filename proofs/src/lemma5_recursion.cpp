// Lemma 5: the closed form of the excess-multiplicity recursion.
//
// Paper (Section IV-C): "The function f(k,r) defined by f(k,1) = C(k,2) and the
// recursion f(k,r) = C(k,2) + sum_{i=2..k} f(i,r-1) is f(k,r) = C(k+r,k-1) - k."
//
// Encoding, for a given k: induction on r, for all k' <= k at once (the step
// for k' uses the hypothesis for i = 2..k' at r-1). Base: f(k',1) = C(k',2)
// equals C(k'+1,k'-1) - k' (ground arithmetic). Step: with the hypothesis
// substituted, C(k',2) + sum_{i=2..k'} (C(i+r-1,i-1) - i) = C(k'+r,k'-1) - k'
// as an identity of real polynomials in r (polynomials.hpp), for r >= 2.
// The negation of base-and-step is asserted; unsat proves the closed form for
// every r >= 1 and every k' <= k.
#include <fmt/format.h>

#include "mrdfs/proofs/arithmetic.hpp"
#include "mrdfs/proofs/polynomials.hpp"

namespace mrdfs::proofs {

ProofResult check_lemma5(unsigned k, unsigned timeout_ms) {
  z3::context ctx;
  z3::solver solver(ctx);
  solver.set(timeout_params(ctx, timeout_ms));
  auto constant = [&](std::int64_t v) { return real_constant(ctx, v); };
  const z3::expr r = ctx.real_const("r");
  z3::expr all = ctx.bool_val(true);
  for (unsigned kk = 1; kk <= k; ++kk) {
    // Base case r = 1.
    const std::int64_t base_left = static_cast<std::int64_t>(binomial(kk, 2));
    const std::int64_t base_right = static_cast<std::int64_t>(binomial(kk + 1, kk - 1)) - kk;
    all = all && constant(base_left) == constant(base_right);
    // Inductive step r-1 -> r.
    z3::expr left = constant(static_cast<std::int64_t>(binomial(kk, 2)));
    for (unsigned i = 2; i <= kk; ++i)
      left = left + binomial_polynomial(r + constant(i - 1), i - 1) - constant(i);
    const z3::expr right = binomial_polynomial(r + constant(kk), kk - 1) - constant(kk);
    all = all && left == right;
  }
  solver.add(r >= 2);
  solver.add(!all);
  ProofResult result{"lemma5", fmt::format("k={}", k), Verdict::unknown, 0,
                     "induction on r: base r=1, step as a polynomial identity in real r >= 2, for all k' <= k"};
  check_negation(solver, result);
  return result;
}

}  // namespace mrdfs::proofs
