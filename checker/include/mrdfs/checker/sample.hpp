// Sampling: random executions of instances too large to search exhaustively,
// with every property evaluated on every run (`mrdfs sample`).
//
// Instances come from a feed, as for a sweep (sweep.hpp). For each instance,
// each robot count and each rule variant, `runs` executions are drawn with
// the random policy (model/policy.hpp: a uniform announcement order at every
// vertex and a uniform choice among the least-used eligible edges, from a
// seeded std::mt19937_64), and each property is evaluated on each run as on
// one execution (execution.hpp). The result is a SweepReport with mode
// "sampled": a row per (family, size, robots, variant) whose `executions` and
// `states` count runs and steps, claim totals whose `instances` count the runs
// on which the claim applies, and the smallest failing run of each claim as
// its counterexample. A claim that "holds" there held on every run drawn; it
// is not a statement about every execution.
//
// Every run's policy seed is a function of the sample seed and the run's
// place (position of the instance in the feed, robot count and variant by
// their index in the options, run number), so a sample is the same for any
// number of jobs, and one run is reproduced by `mrdfs simulate --policy
// random --seed` with its seed.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "mrdfs/checker/property.hpp"
#include "mrdfs/checker/sweep.hpp"
#include "mrdfs/model/rules.hpp"

namespace mrdfs::checker {

struct SampleOptions {
  std::vector<std::size_t> robots{1};
  std::vector<Rules> variants{Rules{}};
  std::uint64_t runs = 1;     // per (instance, robots, variant); at least 1
  std::uint64_t seed = 1;
  // A run still going after this many steps is cut off: its undecided claims
  // are unknown and the report is incomplete ("max-steps"). 0: 8e + 64.
  std::uint64_t max_steps = 0;
  std::optional<std::chrono::steady_clock::time_point> deadline;  // for the whole sample
  std::size_t jobs = 1;
  // Called now and then from a worker (under the sampler's lock) with the
  // runs and steps done so far; may be empty.
  std::function<void(std::uint64_t runs, std::uint64_t steps)> progress;
  // Stops drawing runs once true (SIGINT, SIGTERM): the report is incomplete
  // ("interrupted"). May be null.
  const std::atomic<bool>* stop = nullptr;
};

struct SampleResult {
  SweepReport report;  // mode "sampled"; searches = runs
  // Parallel to report.claims: the policy seed of the run that gave the
  // claim's smallest counterexample, if it failed.
  std::vector<std::optional<std::uint64_t>> counterexample_seeds;
};

// Returns the random policy's seed for run `run` of the instance at
// `position` in the feed, with the robot count at `robots_index` and the
// variant at `variant_index` of the options.
std::uint64_t run_seed(std::uint64_t seed, std::uint64_t position, std::size_t robots_index,
                       std::size_t variant_index, std::uint64_t run);

// Returns the number of runs a sample draws from `instances` instances
// (runs x robot counts x variants each), or nothing if the instances are not
// known or the product does not fit in 64 bits (the progress line's total).
std::optional<std::uint64_t> sample_run_total(std::optional<std::uint64_t> instances, const SampleOptions& options);

// Draws options.runs random executions of every instance of the feed for
// every robot count and variant and evaluates every property on each.
// Requires runs >= 1 and thread-safe properties. Rethrows the first exception
// a worker hit (e.g. InputError from a model that cannot be built).
SampleResult sample(const InstanceFeed& feed, std::span<const Property* const> properties,
                    const SampleOptions& options);

}  // namespace mrdfs::checker
