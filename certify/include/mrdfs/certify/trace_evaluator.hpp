// The one evaluator of a trace's lines, shared by `mrdfs certify` (traces)
// and `mrdfs replay`, so that the two can never disagree about a trace.
//
// Every field a line carries is checked against the model:
//  - a step line's recorded announcements (`choices`) are refereed in the
//    recorded order, and the joint move they give must be its `moves`;
//    without `choices`, `moves` must be a joint move that some announcement
//    order allows (decided in place, linear in the trace: see docs/certify.md);
//  - the end line's `exploration_time` and `finish_times` must be what the
//    model's execution ended with, and it may only come once every robot has
//    terminated.
// Any inconsistency is a departure (trace certification: exit 1; replay: a
// trace that does not replay, exit 2); the reader has already turned
// anything malformed into a read error.
//
// Each kind of line is one method that brings the one Referee (referee.hpp)
// forward; the checks of a robot's decision (Referee::take: the rule broken,
// the culprit, the device it saw) live there, not here. Trace format v2 adds
// event lines: under async every line is one Referee::event (the model's
// check_event and apply_event), under the synchronous readings with faults a
// crash or erasure line between steps is one Referee::fault. A lasso's loop
// marker makes the evaluator remember the world there; at the last line the
// world must be that one again (the loop repeats forever).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "mrdfs/checker/execution.hpp"
#include "mrdfs/certify/referee.hpp"
#include "mrdfs/certify/trace.hpp"
#include "mrdfs/model/successors.hpp"

namespace mrdfs {

class TraceEvaluator {
 public:
  // Starts at the genesis world; `properties` are evaluated on the execution
  // as it goes (checker::ExecutionMonitor). Requires model and properties to
  // outlive the evaluator.
  explicit TraceEvaluator(const Model& model, std::span<const checker::Property* const> properties = {});

  // Evaluates one step line: returns nullopt and moves the world on if it
  // conforms, else the departure (and the evaluator must not be used again).
  std::optional<Departure> step(const TraceStep& line);
  // Evaluates one event line (version 2): any event under async, a crash or
  // an erasure between steps under the synchronous readings; same contract.
  std::optional<Departure> event(const TraceEvent& line);
  // Evaluates the end line against the world reached; same contract.
  std::optional<Departure> end(const TraceEnd& line);
  // Remembers the world at a lasso's loop marker.
  void mark_loop();
  // At the last line of a lasso: returns nullopt iff the world is again the
  // one at the marker (same contract as step()).
  std::optional<Departure> close_loop(const TraceLoop& marker);

  // The world, the last step's record and the number of steps evaluated.
  const Referee& referee() const { return referee_; }
  // Returns true iff every robot has terminated (or crashed).
  bool complete() const { return referee_.final(); }
  // Returns each robot's work so far: its edge traversals.
  const std::vector<std::uint64_t>& work() const { return work_; }

  // Returns each property's verdict on the execution so far (unknown where it
  // needs the end and the execution is not complete). Call once, after the
  // last line, only if no line departed.
  std::vector<checker::ExecutionVerdict> claims();

 private:
  std::optional<Departure> recorded_step(const TraceStep& line);
  std::optional<Departure> free_step(const TraceStep& line);
  bool try_order(const Referee::Group& group, std::span<const RobotId> order, std::span<const Port> moves);
  bool greedy(const Referee::Group& group, std::span<const Port> moves, std::vector<RobotId>& order);
  std::optional<Departure> blame(std::size_t group_index, std::span<const Port> moves,
                                 const std::vector<std::vector<RobotId>>& found);
  void redo(std::size_t groups, std::span<const Port> moves, const std::vector<std::vector<RobotId>>& found);

  const Model& model_;
  Referee referee_;
  checker::ExecutionMonitor monitor_;
  bool observes_steps_ = false;
  bool spent_ = false;
  std::optional<SuccessorEnumerator> enumerator_;  // only for rules where greedy is not complete
  std::vector<std::uint64_t> work_;
  World before_, loop_world_;  // the world before an event (for monitors), at the loop marker
  // The synchronous readings with faults: the world before the faults of the
  // next step, which the monitors see as the world before it (the search's
  // successors are the faults and the step together).
  World before_faults_;
  bool faulted_ = false;
};

// What evaluating a whole trace found.
struct TraceCertificate {
  bool conforms = false;      // every line evaluated is consistent with the model
  bool complete = false;      // the trace ends with every robot terminated
  bool lasso = false;         // the trace is a lasso and its loop returns to where it began
  std::size_t steps_checked = 0;
  std::size_t events_checked = 0;
  std::optional<Departure> departure;
  std::size_t departure_line = 0;  // the trace line that departed (0: not from a file)
  std::vector<checker::ExecutionVerdict> claims;  // if it conforms: each property on the execution
  World last;                                     // if it conforms: the world after the last step
};

// Evaluates every line of `trace` in order with one TraceEvaluator, calling
// `observe` after each conforming step and `observe_event` after each
// conforming event. Never throws for a trace that departs: the departure is
// the result.
TraceCertificate evaluate_trace(const Model& model, const Trace& trace,
                                std::span<const checker::Property* const> properties = {},
                                const StepObserver& observe = {}, const EventObserver& observe_event = {});

}  // namespace mrdfs
