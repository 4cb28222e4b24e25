// Binomial coefficients as polynomials, for the arithmetic of Lemma 5 and
// Theorem 2.
//
// For a fixed integer m, C(x, m) = x(x-1)...(x-m+1)/m! is a polynomial of
// degree m in x, and agrees with the binomial coefficient at every integer
// x >= 0 (it is 0 for 0 <= x < m). Stating an identity of binomials with one
// symbolic argument as an identity of these polynomials over the reals lets Z3's
// nonlinear real arithmetic (nlsat, a decision procedure) prove it for every
// real x, hence for every integer.
#pragma once

#include <cstdint>

#include <z3++.h>

namespace mrdfs::proofs {

// Returns n! exactly; requires n <= 20.
std::uint64_t factorial(unsigned n);

// Returns C(n, m) exactly (0 if m > n); requires the result to fit in 64 bits.
std::uint64_t binomial(std::uint64_t n, std::uint64_t m);

// Returns the real polynomial C(x, m) = x(x-1)...(x-m+1)/m! (1 for m = 0).
z3::expr binomial_polynomial(const z3::expr& x, unsigned m);

// Returns the real constant with value `value`.
z3::expr real_constant(z3::context& context, std::int64_t value);

// Returns the real power x^exponent (1 for exponent 0).
z3::expr power(const z3::expr& x, unsigned exponent);

}  // namespace mrdfs::proofs
