// The pieces of mutation analysis (see mutants.hpp).
#include "mrdfs/properties/mutants.hpp"

#include <optional>
#include <utility>

#include "mrdfs/model/simulate.hpp"

namespace mrdfs::properties {

std::vector<Mutant> seeded_mutants() {
  std::vector<Mutant> mutants;
  for (const MutationInfo& m : mutations())
    mutants.push_back({std::string(m.name), std::string(m.summary), std::string(m.reading), m.mutation, false});
  mutants.push_back({"literal-bounce", "the rule variant: a bounce sets \"last left\" (Algorithm 1 line 2, literally)",
                     "canonical", Mutation::none, true});
  return mutants;
}

Trace policy_trace(const Model& model, Policy& policy) {
  Trace trace;
  trace.header = TraceHeader{model.graph(), model.robots(), model.rules(), policy.name()};
  World world;
  run_policy(model, policy, 8 * model.graph().edge_count() + 16, world,
             [&](const StepRecord& record, const std::uint8_t* w) {
               TraceStep step{record.time, {}, std::nullopt};
               for (Port p : joint_move_of(model, record, w)) step.moves.push_back(p == kCrashed ? kNoPort : p);
               trace.steps.push_back(std::move(step));
             });
  return trace;
}

}  // namespace mrdfs::properties
