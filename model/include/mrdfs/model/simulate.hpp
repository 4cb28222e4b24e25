// One execution under a deterministic policy, from genesis to termination.
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <vector>

#include "mrdfs/model/events.hpp"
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
// last world. `observe` may be empty. Under crash:f and erase-finished:m,
// `faults` (if given) draws the faults before each step (random_faults);
// without it the run is fault-free. Requires a synchronous model.
RunSummary run_policy(const Model& model, Policy& policy, std::uint64_t max_steps, World& world,
                      const StepObserver& observe = {}, std::mt19937_64* faults = nullptr);

// What an asynchronous run did.
struct EventRunSummary {
  bool complete = false;                 // no robot can act any more
  std::uint64_t events = 0;
  std::vector<std::uint64_t> work;       // by robot: edge traversals (arrive events)
  std::vector<std::uint32_t> multiplicity;  // by edge id: how many distinct robots traversed it
  std::vector<RobotStatus> status;       // by robot, at the end
};

// Called after each event with the event, the world before it and after it.
using EventObserver = std::function<void(const Event&, const std::uint8_t* before, const std::uint8_t* after)>;

// Runs an asynchronous model from genesis for at most `max_events` events:
// with `rng`, each event is drawn uniformly among the possible ones (which
// robot acts, its tie, a crash, an erasure: every interleaving has a chance);
// without it, the first possible one is taken (the lowest robot acts, its
// lowest port among ties; no faults). `world` receives the last world.
EventRunSummary run_events(const Model& model, std::mt19937_64* rng, std::uint64_t max_events, World& world,
                           const EventObserver& observe = {});

}  // namespace mrdfs
