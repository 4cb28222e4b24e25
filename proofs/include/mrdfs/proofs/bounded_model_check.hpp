// Bounded model checking of MR-DFS on a symbolic tree (src/bounded_model_check.cpp).
#pragma once

#include "mrdfs/proofs/verdict.hpp"

namespace mrdfs::proofs {

// Which property is checked on every tree with n vertices and every execution.
enum class BoundedProperty {
  theorem1,  // every robot has terminated by step 2e (Theorem 1)
  theorem3,  // every robot terminates by step e + r (Theorem 3; meant for k = 2)
  // every robot terminates before step 2e: false for k = 1 (DFS takes exactly 2e),
  // a check that the encoding can produce counterexamples
  faster_than_dfs,
};

// Unrolls 2e+1 steps of MR-DFS (Algorithm 2) with k robots on a symbolic tree
// with n vertices (parent(v) < v, every rooted shape) and asserts the negation of
// the property. unsat = it holds on every such tree in every execution. Requires n >= 2, k >= 1.
ProofResult check_bounded(BoundedProperty property, unsigned vertices, unsigned robots, unsigned timeout_ms);

}  // namespace mrdfs::proofs
