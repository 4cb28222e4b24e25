// The paper's arithmetic on an instance: the lower bound of Section IV-A, the
// bound of Theorem 2 and that of Theorem 3. Exact rational arithmetic where
// the paper divides (values are returned as numerator/denominator pairs or as
// doubles for display only).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>

#include "mrdfs/model/uint128.hpp"

namespace mrdfs {

// Returns the binomial coefficient C(n, m) (0 if m > n); nullopt on overflow.
std::optional<std::uint64_t> binomial(std::uint64_t n, std::uint64_t m);

// A non-negative rational number p / q with q > 0, compared exactly.
struct Rational {
  std::uint64_t p = 0;
  std::uint64_t q = 1;
  double value() const { return static_cast<double>(p) / static_cast<double>(q); }
  friend bool operator<(const Rational& a, const Rational& b) {
    return static_cast<Uint128>(a.p) * b.q < static_cast<Uint128>(b.p) * a.q;
  }
  friend bool operator<=(const Rational& a, const Rational& b) { return !(b < a); }
};

// Lower bound on t_c (Section IV-A): max(2e/k, 2r) on trees, max(e/k, 2r) on graphs.
Rational lower_bound(std::uint64_t edges, std::uint64_t radius, std::uint64_t robots, bool tree);

// Theorem 2: min(2e, 2e/k + (2/k) C(k+r, k-1)); nullopt if C overflows.
std::optional<Rational> theorem2_bound(std::uint64_t edges, std::uint64_t radius, std::uint64_t robots);

// The abstract's and (6)'s strict form of Theorem 2:
//   2e/k + (1 + k/r)^(k-1) (2/k!) r^(k-1) = 2e/k + 2 (r+k)^(k-1) / k!
// (multiplied out, r >= 1). nullopt on overflow of 64 bits.
std::optional<Rational> theorem2_strict_bound(std::uint64_t edges, std::uint64_t radius, std::uint64_t robots);

// The abstract's "for r > k": 2e/k + 2 r^(k-1). nullopt on overflow.
std::optional<Rational> theorem2_abstract_bound(std::uint64_t edges, std::uint64_t radius, std::uint64_t robots);

// Lemma 5's f(k, r) computed by its recursion (2): f(k, 1) = C(k, 2),
// f(k, r) = C(k, 2) + sum_{i=2..k} f(i, r-1). Requires k >= 1, r >= 1;
// nullopt on overflow. (The lemma says it equals C(k+r, k-1) - k.)
std::optional<std::uint64_t> lemma5_recursion(std::uint64_t robots, std::uint64_t radius);

// The same recursion level by level: calls visit(r', f) for r' = 1..radius,
// with f[i] = f(i, r') for i = 0..robots (nullopt on overflow), in
// O(robots^2 radius) in all (lemma5_recursion(k, r) is the last f[k]).
void lemma5_recursion_levels(
    std::uint64_t robots, std::uint64_t radius,
    const std::function<void(std::uint64_t radius, std::span<const std::optional<std::uint64_t>> f)>& visit);

// Theorem 3 (k = 2): e + r.
inline std::uint64_t theorem3_bound(std::uint64_t edges, std::uint64_t radius) { return edges + radius; }

}  // namespace mrdfs
