// The measures of the tightness table (`mrdfs verify --tightness`): how close
// MR-DFS's worst execution comes to the offline optimum and to the paper's
// bounds, per (e, k), on trees.
#pragma once

#include <span>
#include <vector>

#include "mrdfs/checker/sweep.hpp"

namespace mrdfs::properties {

// Returns the measures, in this order: "opt" (OPT_k, the exact offline
// optimum, mrdfs::offline_optimum; trees up to kMaxOptimumEdges edges), "lower-bound" (max(2e/k, 2r)),
// "theorem2" (Theorem 2's bound) and "e+r" (Theorem 3's bound, k = 2 only).
// All are defined on trees only. If some variant has durations:D, a fifth,
// "sync": the largest t_c of the same instance, k and rules without durations
// (every execution searched), on trees and graphs, so that the table gives per
// row the worst ratio of durations:D time to synchronous time (issue 25).
std::vector<checker::TightnessMeasure> tightness_measures(std::span<const Rules> variants = {});

}  // namespace mrdfs::properties
