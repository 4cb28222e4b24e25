// Lemma 5, the binomial sum, Theorem 2's inequalities and Theorem 3's
// arithmetic for k <= 6, with the two places where the paper's strict
// inequalities are equalities.
#include <gtest/gtest.h>

#include "mrdfs/proofs/arithmetic.hpp"
#include "mrdfs/proofs/polynomials.hpp"

namespace mrdfs::proofs {
namespace {

constexpr unsigned kTimeout = 30000;

TEST(Polynomials, BinomialPolynomialAgreesWithBinomial) {
  EXPECT_EQ(binomial(10, 3), 120u);
  EXPECT_EQ(binomial(3, 5), 0u);
  EXPECT_EQ(factorial(5), 120u);
  z3::context ctx;
  for (unsigned n = 0; n <= 9; ++n)
    for (unsigned m = 0; m <= 5; ++m) {
      z3::expr v = binomial_polynomial(real_constant(ctx, n), m).simplify();
      EXPECT_EQ(v.get_numeral_int64(), static_cast<std::int64_t>(binomial(n, m))) << n << " " << m;
    }
}

TEST(Lemma5, ClosedFormProvedForKUpToSix) {
  for (unsigned k = 1; k <= 6; ++k) EXPECT_EQ(check_lemma5(k, kTimeout).verdict, Verdict::proved) << k;
}

TEST(Lemma5, BinomialSumProvedForAUpToSix) {
  for (unsigned a = 0; a <= 6; ++a) EXPECT_EQ(check_binomial_sum(a, kTimeout).verdict, Verdict::proved) << a;
}

TEST(Theorem2, StrictInequalityFailsExactlyForKOneAndTwo) {
  for (unsigned k = 1; k <= 6; ++k) {
    const ProofResult r = check_theorem2_strict(k, kTimeout);
    EXPECT_EQ(r.verdict, k <= 2 ? Verdict::counterexample : Verdict::proved) << k << ": " << r.detail;
  }
  // k = 1: 2 < 2; the whole of (6) still holds because min(2e, 2e + 2) = 2e.
  EXPECT_NE(check_theorem2_strict(1, kTimeout).detail.find("over integers e >= r >= 1: proved"), std::string::npos);
  // k = 2: r + 2 < r + 2; with the min, (6) fails whenever e >= r + 2.
  EXPECT_NE(check_theorem2_strict(2, kTimeout).detail.find("over integers e >= r >= 1: fails"), std::string::npos);
}

TEST(Theorem2, AbstractBoundHoldsForRAtLeastK) {
  for (unsigned k = 1; k <= 6; ++k) {
    const ProofResult r = check_theorem2_abstract(k, kTimeout);
    EXPECT_EQ(r.verdict, Verdict::proved) << k;
    // The paper's intermediate "<" is an equality at k = 1 (any r) and at k = r = 2.
    const bool intermediate_fails = r.detail.find("r >= k: counterexample") != std::string::npos;
    EXPECT_EQ(intermediate_fails, k <= 2) << k << ": " << r.detail;
  }
}

TEST(Theorem3, ArithmeticProved) {
  const ProofResult r = check_theorem3_arithmetic(kTimeout);
  EXPECT_EQ(r.verdict, Verdict::proved) << r.detail;
  EXPECT_EQ(r.detail, "integers: proved; reals: proved");
}

TEST(Verdicts, CombineAndNames) {
  EXPECT_EQ(combine({Verdict::proved, Verdict::timeout, Verdict::counterexample}), Verdict::counterexample);
  EXPECT_EQ(combine({Verdict::proved, Verdict::unknown, Verdict::timeout}), Verdict::timeout);
  EXPECT_EQ(combine({Verdict::proved, Verdict::unknown}), Verdict::unknown);
  EXPECT_EQ(combine({Verdict::proved}), Verdict::proved);
  EXPECT_EQ(verdict_of(z3::unknown, "timeout"), Verdict::timeout);
  EXPECT_EQ(verdict_of(z3::unknown, "incomplete"), Verdict::unknown);
  EXPECT_EQ(verdict_name(Verdict::counterexample), "counterexample");
}

}  // namespace
}  // namespace mrdfs::proofs
