// The claims evaluated on one execution: a genesis world and the joint moves
// that follow it, rather than every execution of an instance.
//
// Used where only one execution is at hand: a trace written by another
// implementation (certify), a random run (`mrdfs sample`), a property test's
// run with generated tie-breaks. Each property that applies is started on the
// genesis world, given each step (only if it observes steps, as the search
// does), and, if the execution ends with every robot terminated, evaluated at
// its end and then over all executions with the one-execution summary
// (executions = 1, states = steps, min = max = t_c). A claim over all
// executions that bounds the largest exploration time is meaningful there; a
// claim about the spread of exploration times holds trivially on one run.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "mrdfs/checker/property.hpp"
#include "mrdfs/model/events.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs::checker {

// One property's verdict on one execution.
struct ExecutionVerdict {
  std::string id;
  // holds, fails, not_applicable, or unknown (the execution did not end with
  // every robot terminated and the property did not fail before).
  Verdict verdict = Verdict::unknown;
  std::uint32_t time = 0;   // fails: the time of the violating world
  std::string explanation;  // fails: the property's sentence
};

// Evaluates properties on one execution, step by step, without storing it.
class ExecutionMonitor {
 public:
  // Starts every property that applies to `model` on the genesis world.
  // Requires model and properties to outlive the monitor.
  ExecutionMonitor(const Model& model, std::span<const Property* const> properties, const std::uint8_t* genesis);

  // Returns true iff step() does anything (some undecided property observes steps).
  bool observes_steps() const;

  // Evaluates one step: `before` and `after` are worlds of the model's layout,
  // joint_move[i] the port robot i announced (kNoPort: terminated).
  void step(const std::uint8_t* before, std::span<const Port> joint_move, const std::uint8_t* after);

  // The same for one event of an asynchronous execution.
  void event(const std::uint8_t* before, const Event& event, const std::uint8_t* after);

  // Ends the execution at `last` after `steps` steps and returns the verdicts,
  // in the order of the properties given. If `complete` (every robot has
  // terminated in `last`) each undecided property is evaluated at the end and
  // over the one-execution summary; otherwise it is unknown. Call once.
  std::vector<ExecutionVerdict> finish(const std::uint8_t* last, bool complete, std::uint64_t steps);

 private:
  struct Running {
    const Property* property;
    std::vector<std::uint8_t> bytes;   // shared part, then one part per robot
    std::vector<std::uint8_t> shadow;  // the same before the last step (properties that observe steps)
    std::size_t shared = 0;
    std::size_t per_robot = 0;
    Monitor monitor() { return Monitor{bytes.data(), bytes.data() + shared, per_robot, true}; }
    Monitor shadow_monitor() { return Monitor{shadow.data(), shadow.data() + shared, per_robot, true}; }
  };

  const Model& model_;
  std::vector<ExecutionVerdict> verdicts_;
  std::vector<Running> running_;        // parallel to verdicts_
};

// Evaluates each property on the execution that starts at `genesis` and takes
// joint_moves[s] to reach worlds[s]; `complete` iff the last world is final.
// Requires worlds.size() == joint_moves.size(). Returns one verdict per
// property, in the order given.
std::vector<ExecutionVerdict> check_execution(const Model& model, std::span<const Property* const> properties,
                                              const std::uint8_t* genesis, std::span<const World> worlds,
                                              std::span<const std::vector<Port>> joint_moves, bool complete);

}  // namespace mrdfs::checker
