// Theorem 3's arithmetic: the 3/2 competitive ratio for two robots.
//
// Paper (proof of Theorem 3): "the general lower bound of the exploration time
// of a tree using two robots is max(2e/2, 2r) = max(e, 2r), and
// e + r <= 3/2 max(e, 2r)".
//
// Encoding: e, r >= 0 and the negation e + r > 3/2 max(e, 2r) (max as an
// if-then-else; linear arithmetic, a decision procedure), once over the
// integers and once over the reals. unsat in both = proved.
#include "mrdfs/proofs/arithmetic.hpp"
#include "mrdfs/proofs/polynomials.hpp"

namespace mrdfs::proofs {

ProofResult check_theorem3_arithmetic(unsigned timeout_ms) {
  ProofResult result{"theorem3-arithmetic", "e,r >= 0", Verdict::unknown, 0, ""};
  std::vector<Verdict> verdicts;
  for (bool integers : {true, false}) {
    z3::context ctx;
    z3::solver solver(ctx);
    solver.set(timeout_params(ctx, timeout_ms));
    const z3::expr e = integers ? z3::to_real(ctx.int_const("e")) : ctx.real_const("e");
    const z3::expr r = integers ? z3::to_real(ctx.int_const("r")) : ctx.real_const("r");
    const z3::expr zero = real_constant(ctx, 0), two = real_constant(ctx, 2);
    const z3::expr lower = z3::ite(e >= two * r, e, two * r);
    solver.add(e >= zero && r >= zero);
    solver.add(two * (e + r) > real_constant(ctx, 3) * lower);
    ProofResult part{"", "", Verdict::unknown, 0, ""};
    verdicts.push_back(check_negation(solver, part));
    result.seconds += part.seconds;
    if (!result.detail.empty()) result.detail += "; ";
    result.detail += std::string(integers ? "integers: " : "reals: ") + std::string(verdict_name(verdicts.back()));
    if (verdicts.back() != Verdict::proved) result.detail += " " + part.detail;
  }
  result.verdict = combine(verdicts);
  return result;
}

}  // namespace mrdfs::proofs
