// Lemma 5's tool, the binomial sum (4).
//
// Paper (Section IV-C, proof of Lemma 5): "C(a,a) + C(a+1,a) + ... + C(b,a) =
// C(b+1,a+1)."
//
// Encoding, for a given a: induction on b. Base b = a: C(a,a) = C(a+1,a+1)
// (ground). Step b-1 -> b: the hypothesis gives the sum up to b-1 as C(b,a+1),
// so the step is Pascal's rule C(b,a+1) + C(b,a) = C(b+1,a+1), asserted as an
// identity of real polynomials in b (polynomials.hpp) for b >= a+1. unsat of the
// negation proves (4) for every b >= a.
#include <fmt/format.h>

#include "mrdfs/proofs/arithmetic.hpp"
#include "mrdfs/proofs/polynomials.hpp"

namespace mrdfs::proofs {

ProofResult check_binomial_sum(unsigned a, unsigned timeout_ms) {
  z3::context ctx;
  z3::solver solver(ctx);
  solver.set(timeout_params(ctx, timeout_ms));
  const z3::expr b = ctx.real_const("b");
  const z3::expr one = real_constant(ctx, 1);
  const z3::expr base = real_constant(ctx, static_cast<std::int64_t>(binomial(a, a))) ==
                        real_constant(ctx, static_cast<std::int64_t>(binomial(a + 1, a + 1)));
  const z3::expr step =
      binomial_polynomial(b, a + 1) + binomial_polynomial(b, a) == binomial_polynomial(b + one, a + 1);
  solver.add(b >= real_constant(ctx, a + 1));
  solver.add(!(base && step));
  ProofResult result{"lemma5-binomial-sum", fmt::format("a={}", a), Verdict::unknown, 0,
                     "induction on b: base b=a, step (Pascal's rule) as a polynomial identity in real b >= a+1"};
  check_negation(solver, result);
  return result;
}

}  // namespace mrdfs::proofs
