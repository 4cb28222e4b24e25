// One execution under a deterministic policy, from genesis to termination.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "mrdfs/model/policy.hpp"

namespace mrdfs {

struct RunSummary {
  bool complete = false;                   // every robot terminated within the step limit
  std::uint32_t exploration_time = 0;      // t_c: the last finishing time
  std::vector<std::uint32_t> finish_times; // by robot
  std::vector<std::uint32_t> multiplicity; // by edge id: how many distinct robots used it
  std::uint64_t moves = 0;                 // edge traversals by all robots together
  std::uint64_t steps = 0;
};

// Counts which robots traversed which edges, step by step.
class EdgeUsage {
 public:
  explicit EdgeUsage(const Model& model);
  // Records the traversals of one step; returns how many robots moved.
  std::size_t add(const StepRecord& record);
  // By edge id: the number of distinct robots that traversed it.
  std::vector<std::uint32_t> multiplicity() const;

 private:
  const Model& model_;
  std::vector<std::uint8_t> used_;  // used_[edge * k + robot]
};

// Returns the summary of a finished (or cut-off) run from its final world.
RunSummary summarize(const Model& model, const std::uint8_t* final_world, const EdgeUsage& usage,
                     std::uint64_t moves, std::uint64_t steps);

// Called after each step with its record and the world after it.
using StepObserver = std::function<void(const StepRecord&, const std::uint8_t* world)>;

// Runs `policy` from the genesis world until every robot has terminated or
// `max_steps` steps were taken (then complete = false). `world` receives the
// last world. `observe` may be empty.
RunSummary run_policy(const Model& model, Policy& policy, std::uint64_t max_steps, World& world,
                      const StepObserver& observe = {});

}  // namespace mrdfs
