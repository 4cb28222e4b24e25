// Claims on one execution (see execution.hpp). The monitor bytes of each
// property live in a buffer of their own, laid out as in a search state: the
// shared part, then one part per robot.
#include "mrdfs/checker/execution.hpp"

#include "mrdfs/model/errors.hpp"

namespace mrdfs::checker {

ExecutionMonitor::ExecutionMonitor(const Model& model, std::span<const Property* const> properties,
                                   const std::uint8_t* genesis)
    : model_(model) {
  for (const Property* property : properties) {
    ExecutionVerdict verdict{std::string(property->id()), Verdict::holds, 0, {}};
    Running running{property, {}, {}, 0, 0};
    if (!property->applies(model)) {
      verdict.verdict = Verdict::not_applicable;
    } else {
      // One execution: its monitors are exact (nothing to join).
      running.shared = property->exact_shared_monitor_bytes(model);
      running.per_robot = property->exact_robot_monitor_bytes(model);
      running.bytes.assign(running.shared + running.per_robot * model.robots(), 0);
      property->start(model, genesis, running.monitor());
      if (property->observes_steps()) running.shadow = running.bytes;
    }
    verdicts_.push_back(std::move(verdict));
    running_.push_back(std::move(running));
  }
}

bool ExecutionMonitor::observes_steps() const {
  for (std::size_t p = 0; p < running_.size(); ++p)
    if (verdicts_[p].verdict == Verdict::holds && running_[p].property->observes_steps()) return true;
  return false;
}

void ExecutionMonitor::step(const std::uint8_t* before, std::span<const Port> joint_move, const std::uint8_t* after) {
  for (std::size_t p = 0; p < running_.size(); ++p) {
    Running& r = running_[p];
    if (verdicts_[p].verdict != Verdict::holds || !r.property->observes_steps()) continue;
    // The shadow is the monitor before the step, for explain_step. It is kept
    // by stepping it too (a property's step depends only on its arguments),
    // which costs O(k) where copying the monitor would cost O(e k) per step.
    if (r.property->step(model_, before, joint_move, after, r.monitor())) {
      r.property->step(model_, before, joint_move, after, r.shadow_monitor());
      continue;
    }
    verdicts_[p].verdict = Verdict::fails;
    verdicts_[p].time = model_.layout().time(after);
    verdicts_[p].explanation =
        r.property->explain_step(model_, before, joint_move, after, ConstMonitor(r.shadow_monitor()));
  }
}

void ExecutionMonitor::event(const std::uint8_t* before, const Event& e, const std::uint8_t* after) {
  for (std::size_t p = 0; p < running_.size(); ++p) {
    Running& r = running_[p];
    if (verdicts_[p].verdict != Verdict::holds || !r.property->observes_steps()) continue;
    if (r.property->event(model_, before, e, after, r.monitor())) {
      r.property->event(model_, before, e, after, r.shadow_monitor());
      continue;
    }
    verdicts_[p].verdict = Verdict::fails;
    verdicts_[p].time = model_.layout().time(after);
    verdicts_[p].explanation = r.property->explain_event(model_, before, e, after, ConstMonitor(r.shadow_monitor()));
  }
}

std::vector<ExecutionVerdict> ExecutionMonitor::finish(const std::uint8_t* last, bool complete,
                                                       std::uint64_t steps) {
  InstanceSummary summary;
  if (complete) {
    summary.executions = 1;
    summary.states = steps;
    summary.min_exploration_time = summary.max_exploration_time = model_.exploration_time(last);
  }
  for (std::size_t p = 0; p < running_.size(); ++p) {
    Running& r = running_[p];
    ExecutionVerdict& v = verdicts_[p];
    if (v.verdict != Verdict::holds) continue;
    if (!complete) {
      v.verdict = Verdict::unknown;
    } else if (!r.property->at_end(model_, last, r.monitor())) {
      v.verdict = Verdict::fails;
      v.time = model_.layout().time(last);
      v.explanation = r.property->explain_end(model_, last, r.monitor());
    } else if (!r.property->over_all_executions(model_, summary)) {
      v.verdict = Verdict::fails;
      v.time = summary.max_exploration_time;
      v.explanation = r.property->explain_over_all(model_, summary);
    }
  }
  return std::move(verdicts_);
}

std::vector<ExecutionVerdict> check_execution(const Model& model, std::span<const Property* const> properties,
                                              const std::uint8_t* genesis, std::span<const World> worlds,
                                              std::span<const std::vector<Port>> joint_moves, bool complete) {
  MRDFS_INVARIANT(worlds.size() == joint_moves.size(), "one joint move per world of an execution");
  ExecutionMonitor monitor(model, properties, genesis);
  const std::uint8_t* before = genesis;
  for (std::size_t s = 0; s < worlds.size(); ++s) {
    monitor.step(before, joint_moves[s], worlds[s].data());
    before = worlds[s].data();
  }
  return monitor.finish(before, complete, worlds.size());
}

}  // namespace mrdfs::checker
