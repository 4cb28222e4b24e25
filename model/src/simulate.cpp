// Running one execution under a policy (see simulate.hpp).
#include "mrdfs/model/simulate.hpp"

#include <algorithm>

namespace mrdfs {

RunSummary run_policy(const Model& model, Policy& policy, std::uint64_t max_steps, World& world,
                      const StepObserver& observe) {
  const WorldLayout& L = model.layout();
  const Graph& g = model.graph();
  const std::size_t k = model.robots();
  world = model.genesis();
  RunSummary summary;
  // used[edge * k + robot]: robot has traversed edge.
  std::vector<std::uint8_t> used(g.edge_count() * k, 0);
  StepRecord record;
  // Genesis is not a step of time; it is always performed.
  for (std::uint64_t s = 0; !model.is_final(world.data()); ++s) {
    if (s > max_steps) return summary;
    policy_step(model, world.data(), policy, record);
    for (std::size_t i = 0; i < k; ++i) {
      if (record.moved[i] == kNoPort) continue;
      ++summary.moves;
      used[g.target(record.from[i], record.moved[i]).edge * k + i] = 1;
    }
    if (L.phase(world.data()) == Phase::running && record.time > 0) ++summary.steps;
    if (observe) observe(record, world.data());
  }
  summary.complete = true;
  summary.exploration_time = model.exploration_time(world.data());
  summary.finish_times.resize(k);
  for (std::size_t i = 0; i < k; ++i) summary.finish_times[i] = L.finish_time(world.data(), i);
  summary.multiplicity.assign(g.edge_count(), 0);
  for (std::size_t e = 0; e < g.edge_count(); ++e)
    for (std::size_t i = 0; i < k; ++i) summary.multiplicity[e] += used[e * k + i];
  return summary;
}

}  // namespace mrdfs
