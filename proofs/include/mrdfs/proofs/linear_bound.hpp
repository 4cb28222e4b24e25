// Section V's conjecture: "a linear function of k, r and e that actually
// defines the exploration time or that at least upperbounds it more tightly".
//
// Given the worst exploration time of every rooted tree checked (the largest
// t_c over every execution, every announcement order and tie), the tightest
// linear bound t <= a e/k + b r + c for one k is a linear program in a, b, c
// over the reals: one constraint per tree. Z3's optimizer (nuZ) solves it
// exactly, for two objectives: the least total slack over the trees checked,
// and the lexicographically least (a, then b, then c). Its answer is then
// certified by the solver: asserting that a better bound exists must be unsat.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <boost/rational.hpp>

#include "mrdfs/proofs/verdict.hpp"

namespace mrdfs::proofs {

// An exact rational of either sign.
using Fraction = boost::rational<std::int64_t>;

// Returns "p/q", or "p" when q = 1.
std::string fraction_text(const Fraction& x);

// One tree's worst case: its name (an instance spec), e, r and the largest t_c
// over every execution with `robots` robots.
struct WorstCase {
  std::string instance;
  std::uint64_t edges = 0;
  std::uint64_t radius = 0;
  std::uint64_t time = 0;
};

// The bound t <= a e/k + b r + c.
struct LinearCoefficients {
  Fraction a, b, c;
  // Returns a e/k + b r + c.
  Fraction at(std::uint64_t edges, std::uint64_t radius, std::uint64_t robots) const;
  // Returns e.g. "2e/k + 1r + 0" in the paper's letters.
  std::string text() const;
};

enum class Objective { least_slack, lexicographic };

// Returns "least total slack" or "lexicographically least (a, b, c)".
std::string_view objective_name(Objective objective);

// One fitted bound and what Z3 said about it.
struct LinearFit {
  Objective objective = Objective::least_slack;
  // proved: the optimizer found the bound and "a better bound exists" is
  // unsat; counterexample: that query is sat (the optimizer's answer is not
  // optimal), or no bound fits; unknown / timeout: Z3 gave up on either query.
  Verdict verdict = Verdict::unknown;
  std::optional<LinearCoefficients> bound;  // set unless the optimizer gave up or found no bound
  Fraction total_slack = 0;                 // sum over the trees of bound - t
  std::vector<std::size_t> tight;           // the trees (indices into the data) where bound = t
  std::string certificate;                  // Z3's answers, in words
  double seconds = 0;
};

// The tightest linear bounds for one k.
struct LinearBoundResult {
  std::uint64_t robots = 0;
  std::size_t trees = 0;      // the number of worst cases fitted
  LinearFit least_slack, lexicographic;
  // Without the conditions every bound valid on all trees must meet (see
  // fit_linear_bound), what the optimizer says of the least a: on finitely
  // many trees any slope fits (c makes up for it), so Z3 answers "unbounded".
  std::string without_necessary_conditions;
};

// Fits the tightest linear bounds to `worst` (requires every entry to have
// 1 <= radius <= edges) for k = robots, with Z3's optimizer over linear real
// arithmetic. Besides one constraint per tree, the fit asserts what every
// bound valid on all trees must meet, because every tree's t_c is at least
// max(2e/k, 2r) (Section IV-A) and trees exist for every e >= r >= 1:
// a e/k + b r + c >= max(2e/k, 2r) for all integers e >= r >= 1, which is
// exactly (a-2)/k >= 0, (a-2)/k + b >= 0, (a-2)/k + b + c >= 0, a/k >= 0,
// a/k + b >= 2 and a/k + b + c >= 2. `timeout_ms` is per Z3 query (0: none).
LinearBoundResult fit_linear_bound(std::span<const WorstCase> worst, std::uint64_t robots, unsigned timeout_ms);

// Returns the first entry of `worst` whose time exceeds the bound, if any.
std::optional<std::size_t> first_violation(const LinearCoefficients& bound, std::span<const WorstCase> worst,
                                           std::uint64_t robots);

// Proves with Z3 that the bound is at least max(2e/k, 2r) for all reals
// e >= r >= 1 (the necessary conditions hold): unsat of the negation = proved.
ProofResult check_dominates_lower_bound(const LinearCoefficients& bound, std::uint64_t robots, unsigned timeout_ms);

// The trees of one (edges, radius) among some worst cases: how many, and the
// largest exploration time among them (prove linear-bound's comparison table).
struct WorstOfClass {
  std::size_t trees = 0;
  std::uint64_t worst = 0;
};

// Returns the cases grouped by (edges, radius), in that order.
std::map<std::pair<std::uint64_t, std::uint64_t>, WorstOfClass> worst_by_class(std::span<const WorstCase> cases);

}  // namespace mrdfs::proofs
