// The worst exploration time of each instance of a feed: the largest t_c over
// every execution (every announcement order and tie), found by the exhaustive
// search with no claim. The data of Section V's linear bound
// (`mrdfs prove linear-bound`, proofs/linear_bound.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mrdfs/checker/search.hpp"
#include "mrdfs/checker/sweep.hpp"

namespace mrdfs::properties {

struct InstanceWorstCase {
  std::string instance;  // a spec naming it
  std::uint64_t edges = 0, radius = 0;
  std::uint32_t time = 0;  // the largest t_c (if complete)
  bool complete = false;   // false: a limit stopped the search; time says nothing
  std::string stopped_by;
  std::vector<std::vector<Port>> execution;  // the joint moves of one execution with that t_c
};

// Searches every instance of `feed` with `robots` robots under `rules` on
// `jobs` threads (instances in parallel) and returns their worst cases in the
// feed's order. `limits` apply to each search.
std::vector<InstanceWorstCase> worst_cases(const checker::InstanceFeed& feed, std::size_t robots, const Rules& rules,
                                           std::size_t jobs, const checker::SearchLimits& limits = {});

}  // namespace mrdfs::properties
