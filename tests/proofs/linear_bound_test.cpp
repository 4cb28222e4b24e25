// Section V's linear bound: Z3's optimizer on hand-made worst cases, whose
// tightest bounds are worked out by hand.
#include <gtest/gtest.h>

#include "mrdfs/proofs/linear_bound.hpp"

namespace mrdfs::proofs {
namespace {

constexpr unsigned kTimeout = 30000;

// k = 2: the path of one edge (t = 2), the root with two leaves (t = 2) and
// the path of two edges (t = 4). Every bound valid on all trees has a >= 2 and
// a/2 + b >= 2; with a = 2 and b = 1 the constant must make up
// max(t - e - r) = 0, and Theorem 3's e + r is the lexicographically least.
const std::vector<WorstCase> kSmall{{"path:n=2", 1, 1, 2}, {"star:n=3", 2, 1, 2}, {"path:n=3", 2, 2, 4}};

TEST(LinearBound, LexicographicallyLeastIsTheorem3OnThreeSmallTrees) {
  const LinearBoundResult r = fit_linear_bound(kSmall, 2, kTimeout);
  ASSERT_TRUE(r.lexicographic.bound) << r.lexicographic.certificate;
  EXPECT_EQ(r.lexicographic.verdict, Verdict::proved) << r.lexicographic.certificate;
  EXPECT_EQ(r.lexicographic.bound->a, Fraction(2));
  EXPECT_EQ(r.lexicographic.bound->b, Fraction(1));
  EXPECT_EQ(r.lexicographic.bound->c, Fraction(0));
  EXPECT_EQ(r.lexicographic.tight, (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(r.lexicographic.total_slack, Fraction(1));
  EXPECT_NE(r.without_necessary_conditions.find("unbounded"), std::string::npos) << r.without_necessary_conditions;
}

TEST(LinearBound, LeastSlackIsOptimalAndNoWorseThanTheLexicographic) {
  const LinearBoundResult r = fit_linear_bound(kSmall, 2, kTimeout);
  ASSERT_TRUE(r.least_slack.bound) << r.least_slack.certificate;
  EXPECT_EQ(r.least_slack.verdict, Verdict::proved) << r.least_slack.certificate;
  EXPECT_LE(r.least_slack.total_slack, r.lexicographic.total_slack);
  for (const WorstCase& w : kSmall)
    EXPECT_GE(r.least_slack.bound->at(w.edges, w.radius, 2), Fraction(static_cast<std::int64_t>(w.time)));
  EXPECT_EQ(check_dominates_lower_bound(*r.least_slack.bound, 2, kTimeout).verdict, Verdict::proved);
}

TEST(LinearBound, FirstViolationAndTheLowerBoundCheck) {
  const LinearCoefficients theorem3{2, 1, 0};
  const std::vector<WorstCase> worse{{"a", 3, 1, 4}, {"b", 3, 2, 6}};
  EXPECT_EQ(first_violation(theorem3, worse, 2), std::optional<std::size_t>(1));
  EXPECT_EQ(first_violation(theorem3, kSmall, 2), std::nullopt);
  // 1 e/k + 2 r falls below 2e/k for long stars: the lower-bound check finds it.
  const ProofResult below = check_dominates_lower_bound(LinearCoefficients{1, 2, 0}, 2, kTimeout);
  EXPECT_EQ(below.verdict, Verdict::counterexample) << below.detail;
}

}  // namespace
}  // namespace mrdfs::proofs
