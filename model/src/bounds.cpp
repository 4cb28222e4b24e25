// The paper's bounds for one instance (see bounds.hpp).
#include "mrdfs/model/bounds.hpp"

#include <algorithm>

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

}  // namespace mrdfs
