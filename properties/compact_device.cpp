// Section III: "we need to store for each exit only if a robot has entered
// the vertex through that exit (so it is either finished or original entry
// edge), or, if not, the number of robots that have left through that edge.
// This information is sufficient for the algorithm and its analysis."
// SEMANTICS.md's compact-device variant is that device (each robot remembers
// its own entrance and last-left edges), which "must be execution-equivalent
// to canonical (a claim)".
//
// Reading encoded: on every graph, the model with the compact device and with
// the canonical device (every other rule the same) has the same executions
// (execution_equivalence.hpp), checked under whichever device the sweep runs,
// against the other one.
// Holds: at every reachable pair of worlds both offer the same joint moves.
#include "claims.hpp"
#include "execution_equivalence.hpp"

namespace mrdfs::properties {
namespace {

std::optional<Rules> other_device(const Model& model) {
  Rules other = model.rules();
  other.compact_device = !other.compact_device;
  return other;
}

}  // namespace

const checker::Property& compact_device_property() {
  static const ExecutionEquivalence property("compact-device", &other_device);
  return property;
}

}  // namespace mrdfs::properties
