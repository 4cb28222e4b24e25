// Section III: "On trees, the algorithm becomes simpler since all robots
// enter a vertex by the same edge for the first time, coming from the root,
// and it cannot happen that a robot reenters a vertex by a different edge than
// that by which he left it" (Algorithm 2, the tree version of Algorithm 1).
//
// Reading encoded: on a tree, the model under Algorithm 1 and under
// Algorithm 2 (every other rule the same) has the same executions: the same
// sequences of joint moves (execution_equivalence.hpp). Checked under whichever
// algorithm the sweep runs, against the other one.
// Holds: at every reachable pair of worlds both offer the same joint moves.
// Not applicable on graphs that are not trees.
#include "claims.hpp"
#include "execution_equivalence.hpp"

namespace mrdfs::properties {
namespace {

std::optional<Rules> other_algorithm(const Model& model) {
  if (!model.graph().is_tree()) return std::nullopt;
  Rules other = model.rules();
  other.algorithm = other.algorithm == Algorithm::graph ? Algorithm::tree : Algorithm::graph;
  return other;
}

}  // namespace

const checker::Property& alg1_equals_alg2_property() {
  static const ExecutionEquivalence property("alg1-equals-alg2", &other_algorithm);
  return property;
}

}  // namespace mrdfs::properties
