// The arithmetic of Lemma 5, Theorem 2 and Theorem 3, one claim per source file:
//   src/lemma5_recursion.cpp     f(k,r) = C(k+r,k-1) - k        (Lemma 5, (3))
//   src/lemma5_binomial_sum.cpp  C(a,a)+...+C(b,a) = C(b+1,a+1)   (Lemma 5, (4))
//   src/theorem2_strict.cpp      the strict inequality of (6)
//   src/theorem2_abstract.cpp    the bound for r >= k quoted in the abstract
//   src/theorem3_arithmetic.cpp  e + r <= 3/2 max(e, 2r)
// Each asserts the negation of its claim for one parameter and returns the verdict.
#pragma once

#include "mrdfs/proofs/verdict.hpp"

namespace mrdfs::proofs {

// Proves f(k',r) = C(k'+r,k'-1) - k' for all k' <= k and all r >= 1: the base
// case r = 1 and the inductive step as a polynomial identity in real r. Requires k >= 1.
ProofResult check_lemma5(unsigned k, unsigned timeout_ms);

// Proves sum_{n=a..b} C(n,a) = C(b+1,a+1) for all b >= a, by induction on b
// (base b = a, step as a polynomial identity in real b).
ProofResult check_binomial_sum(unsigned a, unsigned timeout_ms);

// Checks (2/k) C(k+r,k-1) < (1+k/r)^(k-1) (2/k!) r^(k-1) for all real r >= 1;
// the detail also checks (6) with its min(2e, .) for integers e >= r >= 1 when k <= 2.
ProofResult check_theorem2_strict(unsigned k, unsigned timeout_ms);

// Checks (1/k) C(k+r,k-1) <= r^(k-1) for all real r >= k (so for r > k); the
// detail also checks the paper's intermediate "< 2^(k-1)/k! r^(k-1)" for r >= k.
ProofResult check_theorem2_abstract(unsigned k, unsigned timeout_ms);

// Checks e + r <= 3/2 max(e, 2r) for all e, r >= 0, over the integers and over the reals.
ProofResult check_theorem3_arithmetic(unsigned timeout_ms);

}  // namespace mrdfs::proofs
