// Crash tolerance (Section VI): "The exploration algorithm will even succeed
// if some robots are lost or destroyed. As long as there are edges that are
// not marked as finished, some other robot will follow up that edge."
//
// Reading encoded: `success` (success.hpp) under crash:f, with any f <= k - 1
// robots crashing anywhere at any time (the reading enumerates every crash
// within its budget, so crash:f covers every f' <= f). It applies only to the
// readings with crashes; without them it is `success` itself.
// Holds: every execution under crash:f succeeds for the robots that survive.
#include "claims.hpp"
#include "success.hpp"

namespace mrdfs::properties {

const checker::Property& crash_tolerance_property() {
  static const Success property("crash-tolerance", true);
  return property;
}

}  // namespace mrdfs::properties
