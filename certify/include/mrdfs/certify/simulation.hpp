// One execution of MR-DFS under any reading, simulated under a policy or
// replayed from a trace, and what it did: the one implementation behind
// `mrdfs simulate` and `mrdfs replay` and the Python module's simulate and
// replay, so that the command and the module give the same run, the same
// trace and the same numbers.
//
// Under the synchronous readings a run is steps (with crashes and erasures
// drawn before a step under crash:f and erase-finished:m by the random
// policy); under async it is events, one robot at a time (model/simulate.hpp).
// The trace is written as the run goes (docs/trace-format.md: version 1, or
// 2 with fault and event lines), its end line once every robot has
// terminated or crashed: the times under a clock, each robot's work without.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "mrdfs/certify/trace.hpp"
#include "mrdfs/model/simulate.hpp"
#include "mrdfs/model/world.hpp"

namespace mrdfs {

// What one run did.
struct RunRecord {
  std::string policy;       // who resolved the choices: the policy's name, or a replayed trace's header
  bool complete = false;    // every robot terminated or crashed
  bool lasso = false;       // replayed: a lasso whose loop returns to the world where it began
  std::uint64_t steps = 0;  // synchronous readings: steps of time taken (time 0's announcements are none)
  std::uint64_t events = 0;  // async: events; synchronous: crash and erase lines between steps
  std::uint64_t moves = 0;   // edge traversals by all robots together
  std::vector<std::uint64_t> work;          // by robot: its edge traversals (a bounce's way back is one)
  std::vector<std::uint32_t> multiplicity;  // by edge id: how many distinct robots traversed it
  std::vector<RobotStatus> status;          // by robot, at the end
  // Synchronous readings: the summary `mrdfs simulate` and `mrdfs replay`
  // print (summarize(): t_c and finishing times, which mean something only
  // under a clock, Rules::timed()).
  RunSummary summary;
  World last;  // the world at the end
};

struct SimulationOptions {
  // Synchronous readings: first, random or homogeneous (model/policy.hpp);
  // async: first (the lowest robot acts first, no faults) or random (every
  // possible event, faults included, equally likely).
  std::string policy = "first";
  std::uint64_t seed = 1;
  // At most this many steps (synchronous) or events (async); 0: 8e + 16
  // steps, or 16ek + 64 events.
  std::uint64_t max_steps = 0;
};

// Returns nullopt if the reading has a policy of that name, else what is
// expected instead ("expected first, random or homogeneous"), for a message
// that names the option as its caller spells it.
std::optional<std::string> policy_problem(const Rules& rules, const std::string& policy);

// Runs `model` once under the policy from genesis, writing the run to
// `trace` (if not null) as it goes and calling the observers after each step
// (synchronous) or event (async). Throws InputError naming the policy if the
// reading has no policy of that name.
RunRecord simulate_run(const Model& model, const SimulationOptions& options, std::ostream* trace,
                       const StepObserver& observe = {}, const EventObserver& observe_event = {});

// Replays `trace` through `model` (the model of its header) with the trace
// evaluator (replay_trace), calling the observers after each step line and
// each event line (async events, and faults between synchronous steps).
// Throws InputError naming `source`, the line, the robot and the rule at the
// first line that does not replay.
RunRecord replay_run(const Model& model, const Trace& trace, const std::string& source,
                     const StepObserver& observe = {}, const EventObserver& observe_event = {});

}  // namespace mrdfs
