// The paper's bounds for one instance (see bounds.hpp).
#include "mrdfs/model/bounds.hpp"

#include <algorithm>
#include <vector>

namespace mrdfs {

std::optional<std::uint64_t> binomial(std::uint64_t n, std::uint64_t m) {
  if (m > n) return 0;
  m = std::min(m, n - m);
  Uint128 c = 1;
  for (std::uint64_t i = 1; i <= m; ++i) {
    c = c * (n - m + i) / i;  // exact: c * (n-m+i) is divisible by i at every step
    if (c > ~std::uint64_t{0}) return std::nullopt;
  }
  return static_cast<std::uint64_t>(c);
}

Rational lower_bound(std::uint64_t edges, std::uint64_t radius, std::uint64_t robots, bool tree) {
  Rational work{(tree ? 2 : 1) * edges, robots};
  Rational depth{2 * radius, 1};
  return work < depth ? depth : work;
}

std::optional<Rational> theorem2_bound(std::uint64_t edges, std::uint64_t radius,
                                       std::uint64_t robots) {
  auto c = binomial(robots + radius, robots - 1);
  if (!c) return std::nullopt;
  Rational with_radius{2 * edges + 2 * *c, robots};
  Rational single{2 * edges, 1};
  return with_radius < single ? with_radius : single;
}

namespace {

// Returns x as a 64-bit number, or nullopt if it does not fit.
std::optional<std::uint64_t> narrow(Uint128 x) {
  if (x > ~std::uint64_t{0}) return std::nullopt;
  return static_cast<std::uint64_t>(x);
}

// Returns base^exponent, or nullopt on overflow of 64 bits.
std::optional<std::uint64_t> power(std::uint64_t base, std::uint64_t exponent) {
  Uint128 x = 1;
  for (std::uint64_t i = 0; i < exponent; ++i) {
    x *= base;
    if (x > ~std::uint64_t{0}) return std::nullopt;
  }
  return static_cast<std::uint64_t>(x);
}

}  // namespace

std::optional<Rational> theorem2_strict_bound(std::uint64_t edges, std::uint64_t radius, std::uint64_t robots) {
  // 2e/k + 2 (r+k)^(k-1) / k! = (2e (k-1)! + 2 (r+k)^(k-1)) / k!.
  std::optional<std::uint64_t> factorial = 1, lower = 1;  // k!, (k-1)!
  for (std::uint64_t i = 1; i <= robots && factorial; ++i) {
    lower = factorial;
    factorial = narrow(static_cast<Uint128>(*factorial) * i);
  }
  std::optional<std::uint64_t> grown = power(radius + robots, robots - 1);
  if (!factorial || !grown) return std::nullopt;
  std::optional<std::uint64_t> p = narrow(static_cast<Uint128>(2 * edges) * *lower + static_cast<Uint128>(2) * *grown);
  if (!p) return std::nullopt;
  return Rational{*p, *factorial};
}

std::optional<Rational> theorem2_abstract_bound(std::uint64_t edges, std::uint64_t radius, std::uint64_t robots) {
  std::optional<std::uint64_t> grown = power(radius, robots - 1);
  if (!grown) return std::nullopt;
  std::optional<std::uint64_t> p = narrow(static_cast<Uint128>(2 * edges) + static_cast<Uint128>(2 * robots) * *grown);
  if (!p) return std::nullopt;
  return Rational{*p, robots};
}

void lemma5_recursion_levels(
    std::uint64_t robots, std::uint64_t radius,
    const std::function<void(std::uint64_t, std::span<const std::optional<std::uint64_t>>)>& visit) {
  // f[i] = f(i, level) for i = 0..k, one radius level at a time.
  std::vector<std::optional<std::uint64_t>> f(robots + 1);
  for (std::uint64_t i = 0; i <= robots; ++i) f[i] = binomial(i, 2);
  if (radius >= 1) visit(1, f);
  for (std::uint64_t level = 2; level <= radius; ++level) {
    std::vector<std::optional<std::uint64_t>> next(robots + 1);
    for (std::uint64_t i = 1; i <= robots; ++i) {
      Uint128 sum = *binomial(i, 2);
      bool ok = true;
      for (std::uint64_t j = 2; j <= i && ok; ++j) {
        ok = f[j].has_value();
        if (ok) sum += *f[j];
        ok = ok && sum <= ~std::uint64_t{0};
      }
      next[i] = ok ? std::optional<std::uint64_t>(static_cast<std::uint64_t>(sum)) : std::nullopt;
    }
    f.swap(next);
    visit(level, f);
  }
}

std::optional<std::uint64_t> lemma5_recursion(std::uint64_t robots, std::uint64_t radius) {
  std::optional<std::uint64_t> last;
  lemma5_recursion_levels(robots, radius,
                          [&](std::uint64_t, std::span<const std::optional<std::uint64_t>> f) { last = f[robots]; });
  return last;
}

}  // namespace mrdfs
