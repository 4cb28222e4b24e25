// Binomial coefficients as real polynomials (see polynomials.hpp).
#include "mrdfs/proofs/polynomials.hpp"

#include <string>

#include "mrdfs/model/errors.hpp"

namespace mrdfs::proofs {

std::uint64_t factorial(unsigned n) {
  MRDFS_INVARIANT(n <= 20, "n! above 20! does not fit in 64 bits");
  std::uint64_t f = 1;
  for (unsigned i = 2; i <= n; ++i) f *= i;
  return f;
}

std::uint64_t binomial(std::uint64_t n, std::uint64_t m) {
  if (m > n) return 0;
  if (m > n - m) m = n - m;
  std::uint64_t c = 1;
  for (std::uint64_t i = 1; i <= m; ++i) c = c * (n - m + i) / i;  // exact at every step
  return c;
}

z3::expr real_constant(z3::context& context, std::int64_t value) {
  return context.real_val(std::to_string(value).c_str());
}

z3::expr binomial_polynomial(const z3::expr& x, unsigned m) {
  z3::context& context = x.ctx();
  z3::expr product = real_constant(context, 1);
  for (unsigned i = 0; i < m; ++i) product = product * (x - real_constant(context, i));
  return product / real_constant(context, static_cast<std::int64_t>(factorial(m)));
}

z3::expr power(const z3::expr& x, unsigned exponent) {
  z3::expr p = real_constant(x.ctx(), 1);
  for (unsigned i = 0; i < exponent; ++i) p = p * x;
  return p;
}

}  // namespace mrdfs::proofs
