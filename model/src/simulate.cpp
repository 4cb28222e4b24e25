// Running one execution under a policy (see simulate.hpp).
#include "mrdfs/model/simulate.hpp"

#include <algorithm>

namespace mrdfs {

EdgeUsage::EdgeUsage(const Model& model)
    : model_(model), used_(model.graph().edge_count() * model.robots(), 0) {}

std::size_t EdgeUsage::add(const StepRecord& record) {
  const std::size_t k = model_.robots();
  std::size_t moved = 0;
  for (std::size_t i = 0; i < k; ++i) {
    if (record.moved[i] == kNoPort) continue;
    ++moved;
    used_[model_.graph().target(record.from[i], record.moved[i]).edge * k + i] = 1;
  }
  return moved;
}

std::vector<std::uint32_t> EdgeUsage::multiplicity() const {
  const std::size_t k = model_.robots();
  std::vector<std::uint32_t> m(model_.graph().edge_count(), 0);
  for (std::size_t e = 0; e < m.size(); ++e)
    for (std::size_t i = 0; i < k; ++i) m[e] += used_[e * k + i];
  return m;
}

RunSummary summarize(const Model& model, const std::uint8_t* w, const EdgeUsage& usage,
                     std::uint64_t moves, std::uint64_t steps) {
  RunSummary summary;
  summary.complete = model.is_final(w);
  summary.moves = moves;
  summary.steps = steps;
  summary.multiplicity = usage.multiplicity();
  const std::size_t k = model.robots();
  summary.finish_times.resize(k);
  for (std::size_t i = 0; i < k; ++i) summary.finish_times[i] = model.layout().finish_time(w, i);
  if (summary.complete) summary.exploration_time = model.exploration_time(w);
  return summary;
}

RunSummary run_policy(const Model& model, Policy& policy, std::uint64_t max_steps, World& world,
                      const StepObserver& observe, std::mt19937_64* faults) {
  world = model.genesis();
  EdgeUsage usage(model);
  std::uint64_t moves = 0, steps = 0;
  StepRecord record;
  // Genesis (the announcements at time 0) is not a step of time; steps counts
  // the steps of time taken.
  while (!model.is_final(world.data()) && steps < max_steps) {
    bool genesis = model.layout().phase(world.data()) == Phase::genesis;
    StepFaults drawn;
    if (faults) {
      drawn = random_faults(model, world.data(), *faults);
      apply_faults(model, world.data(), drawn);
    }
    if (model.is_final(world.data())) {  // the last robots that could act crashed
      ++steps;
      break;
    }
    policy_step(model, world.data(), policy, record);
    record.crashed = drawn.crashed;
    record.erased_slot = drawn.erased_slot;
    moves += usage.add(record);
    if (!genesis) ++steps;
    if (observe) observe(record, world.data());
  }
  return summarize(model, world.data(), usage, moves, steps);
}

}  // namespace mrdfs

namespace mrdfs {

EventRunSummary run_events(const Model& model, std::mt19937_64* rng, std::uint64_t max_events, World& world,
                           const EventObserver& observe) {
  const WorldLayout& L = model.layout();
  const std::size_t k = model.robots();
  world = model.genesis();
  EventRunSummary summary;
  summary.work.assign(k, 0);
  std::vector<std::uint8_t> used(model.graph().edge_count() * k, 0);
  EventEnumerator enumerator(model);
  World before;
  while (!model.is_final(world.data()) && summary.events < max_events) {
    before = world;
    Event e;
    if (rng) {
      e = random_event(model, world.data(), *rng);
    } else {
      bool found = false;
      enumerator.for_each(world.data(), [&](const Event& candidate, std::span<const std::uint8_t>) {
        if (!found && candidate.kind != EventKind::crash && candidate.kind != EventKind::erase) {
          e = candidate;
          found = true;
        }
      });
      apply_event(model, world.data(), e);
    }
    ++summary.events;
    if (e.kind == EventKind::arrive) {
      ++summary.work[e.robot];
      used[model.graph().target(L.vertex(before.data(), e.robot), L.next_port(before.data(), e.robot)).edge * k +
           e.robot] = 1;
    }
    if (observe) observe(e, before.data(), world.data());
  }
  summary.complete = model.is_final(world.data());
  summary.multiplicity.assign(model.graph().edge_count(), 0);
  for (std::size_t edge = 0; edge < summary.multiplicity.size(); ++edge)
    for (std::size_t i = 0; i < k; ++i) summary.multiplicity[edge] += used[edge * k + i];
  for (std::size_t i = 0; i < k; ++i) summary.status.push_back(L.status(world.data(), i));
  return summary;
}

}  // namespace mrdfs
