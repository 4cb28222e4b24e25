// One run, simulated or replayed (see simulation.hpp). The rules are the
// model's (run_policy, run_events) and the evaluator's (replay_trace); this
// file only writes the trace lines and counts what the run did.
#include "mrdfs/certify/simulation.hpp"

#include <fmt/format.h>

#include <memory>
#include <ostream>
#include <random>

#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/events.hpp"
#include "mrdfs/model/policy.hpp"
#include "mrdfs/model/step.hpp"

namespace mrdfs {

namespace {

// Counts the traversals of each robot and which robots used which edge.
class Tally {
 public:
  explicit Tally(const Model& model)
      : model_(model), work_(model.robots(), 0), used_(model.graph().edge_count() * model.robots(), 0) {}

  void traversal(std::size_t robot, EdgeId edge) {
    ++work_[robot];
    used_[edge * model_.robots() + robot] = 1;
  }
  // Every robot's traversal in one synchronous step.
  void step(const StepRecord& record) {
    for (std::size_t i = 0; i < model_.robots(); ++i)
      if (record.moved[i] != kNoPort) traversal(i, model_.graph().target(record.from[i], record.moved[i]).edge);
  }
  // The traversal an async arrive event ends (the world before it says which edge).
  void event(const Event& e, const std::uint8_t* before) {
    if (e.kind != EventKind::arrive) return;
    const WorldLayout& L = model_.layout();
    traversal(e.robot, model_.graph().target(L.vertex(before, e.robot), L.next_port(before, e.robot)).edge);
  }

  void fill(RunRecord& r, const std::uint8_t* last) const {
    const std::size_t k = model_.robots();
    r.work = work_;
    r.moves = 0;
    for (std::uint64_t w : work_) r.moves += w;
    r.multiplicity.assign(model_.graph().edge_count(), 0);
    for (std::size_t e = 0; e < r.multiplicity.size(); ++e)
      for (std::size_t i = 0; i < k; ++i) r.multiplicity[e] += used_[e * k + i];
    r.status.clear();
    for (std::size_t i = 0; i < k; ++i) r.status.push_back(model_.layout().status(last, i));
    r.last.assign(last, last + model_.layout().bytes);
  }

  const std::vector<std::uint64_t>& work() const { return work_; }

 private:
  const Model& model_;
  std::vector<std::uint64_t> work_;
  std::vector<std::uint8_t> used_;
};

RunRecord simulate_events(const Model& model, const SimulationOptions& o, std::ostream* trace,
                          const EventObserver& observe_event) {
  RunRecord r;
  r.policy = o.policy;
  const std::uint64_t max_events = o.max_steps ? o.max_steps : 16 * model.graph().edge_count() * model.robots() + 64;
  std::mt19937_64 rng(o.seed);
  if (trace) write_trace_header(*trace, TraceHeader{model.graph(), model.robots(), model.rules(), r.policy});
  Tally tally(model);
  World world;
  const EventRunSummary summary =
      run_events(model, o.policy == "random" ? &rng : nullptr, max_events, world,
                 [&](const Event& e, const std::uint8_t* before, const std::uint8_t* after) {
                   tally.event(e, before);
                   if (trace) write_trace_event(*trace, e);
                   if (observe_event) observe_event(e, before, after);
                 });
  r.complete = summary.complete;
  r.events = summary.events;
  tally.fill(r, world.data());
  if (trace && r.complete) write_trace_work_end(*trace, r.work);
  return r;
}

}  // namespace

std::optional<std::string> policy_problem(const Rules& rules, const std::string& policy) {
  if (rules.async) {
    if (policy == "first" || policy == "random") return std::nullopt;
    return fmt::format("under {} the policy is first or random (it chooses who acts)", rules.variant_name());
  }
  if (make_policy(policy, 1)) return std::nullopt;
  return std::string("expected first, random or homogeneous");
}

RunRecord simulate_run(const Model& model, const SimulationOptions& o, std::ostream* trace,
                       const StepObserver& observe, const EventObserver& observe_event) {
  if (std::optional<std::string> problem = policy_problem(model.rules(), o.policy))
    throw InputError(fmt::format("policy {}: {}", o.policy, *problem));
  if (model.rules().async) return simulate_events(model, o, trace, observe_event);
  const std::unique_ptr<Policy> policy = make_policy(o.policy, o.seed);
  RunRecord r;
  r.policy = policy->name();
  const Rules& rules = model.rules();
  const bool faults = rules.crash > 0 || rules.erase_finished > 0;
  const std::uint64_t max_steps = o.max_steps ? o.max_steps : 8 * model.graph().edge_count() + 16;
  std::mt19937_64 fault_rng(o.seed ^ 0x5EEDFA17u);
  if (trace) write_trace_header(*trace, TraceHeader{model.graph(), model.robots(), rules, r.policy});
  Tally tally(model);
  std::size_t lines = 0;
  World world, observed = model.genesis();
  // Under durations:D a step line records the duration of each traversal it
  // begins, known only when the traversal ends: the lines (each with the
  // fault lines before it) are written once the run is over.
  struct PendingLine {
    std::vector<Event> faults;
    TraceStep step;
  };
  std::vector<PendingLine> pending;
  auto write_line = [&](const PendingLine& line) {
    for (const Event& e : line.faults) write_trace_event(*trace, e);
    write_trace_step(*trace, line.step);
  };
  r.summary = run_policy(
      model, *policy, max_steps, world,
      [&](const StepRecord& record, const std::uint8_t* w) {
        tally.step(record);
        // The faults made before this step come first (trace format v2).
        PendingLine line;
        for (RobotId robot : record.crashed) line.faults.push_back(Event{EventKind::crash, robot, kNoPort, 0});
        if (record.erased_slot != kNoSlot) line.faults.push_back(erasure_of_slot(model.graph(), record.erased_slot));
        r.events += line.faults.size();
        if (trace) {
          line.step = TraceStep{static_cast<std::uint32_t>(lines), {}, record.choices};
          for (Port p : joint_move_of(model, record, w)) line.step.moves.push_back(p == kCrashed ? kNoPort : p);
          if (rules.durations != 0)
            pending.push_back(std::move(line));
          else
            write_line(line);
        }
        ++lines;
        observed.assign(w, w + model.layout().bytes);
        if (observe) observe(record, w);
      },
      faults && o.policy == "random" ? &fault_rng : nullptr);
  // Faults that stop the last robots able to act leave no step (run_policy
  // ends there without a record): the trace ends with their lines, the
  // erasure first (it needs a robot still live), then the crashes.
  const WorldLayout& L = model.layout();
  std::vector<Event> last_faults;
  for (std::uint32_t slot = 0; slot < L.slots; ++slot)
    if ((L.flags(observed.data(), slot) & kFinished) && !(L.flags(world.data(), slot) & kFinished))
      last_faults.push_back(erasure_of_slot(model.graph(), slot));
  for (std::size_t i = 0; i < model.robots(); ++i)
    if (L.status(world.data(), i) == RobotStatus::crashed && L.status(observed.data(), i) != RobotStatus::crashed)
      last_faults.push_back(Event{EventKind::crash, static_cast<RobotId>(i), kNoPort, 0});
  r.events += last_faults.size();
  if (trace && !pending.empty()) {
    std::vector<std::vector<Port>> moves;
    for (const PendingLine& line : pending) moves.push_back(line.step.moves);
    const std::vector<std::vector<std::uint8_t>> durations = traversal_durations(moves);
    for (std::size_t t = 0; t < pending.size(); ++t) {
      pending[t].step.durations = durations[t];
      write_line(pending[t]);
    }
  }
  if (trace)
    for (const Event& e : last_faults) write_trace_event(*trace, e);
  r.complete = r.summary.complete;
  // Steps of time taken: the step lines after time 0's (run_policy also
  // counts the step the last faults left untaken).
  r.steps = r.summary.steps = lines == 0 ? 0 : lines - 1;
  tally.fill(r, world.data());
  if (trace && r.complete) {
    if (rules.timed())
      write_trace_end(*trace, r.summary.exploration_time, r.summary.finish_times);
    else
      write_trace_work_end(*trace, r.work);
  }
  return r;
}

RunRecord replay_run(const Model& model, const Trace& trace, const std::string& source, const StepObserver& observe,
                     const EventObserver& observe_event) {
  RunRecord r;
  r.policy = trace.header.policy;
  Tally tally(model);
  EdgeUsage usage(model);
  std::uint64_t records = 0;
  const Replay replay = replay_trace(
      model, trace, source,
      [&](const StepRecord& record, const std::uint8_t* world) {
        tally.step(record);
        usage.add(record);
        ++records;
        if (observe) observe(record, world);
      },
      [&](const Event& e, const std::uint8_t* before, const std::uint8_t* after) {
        tally.event(e, before);
        ++r.events;
        if (observe_event) observe_event(e, before, after);
      });
  r.complete = replay.complete;
  r.lasso = replay.lasso;
  tally.fill(r, replay.last.data());
  if (!model.rules().async) {
    // The first step line is time 0's announcements, not a step of time.
    r.steps = records == 0 ? 0 : records - 1;
    r.summary = summarize(model, replay.last.data(), usage, r.moves, r.steps);
  }
  return r;
}

}  // namespace mrdfs
