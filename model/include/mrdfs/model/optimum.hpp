// The exact offline optimum OPT_k of k robots on a known tree (Section IV-A):
// k closed walks from the root that together traverse every edge, the longest
// as short as possible (the min-max rooted subtree cover).
//
// On a tree a closed walk from the root that covers a rooted subtree S takes
// exactly 2|S| steps, so OPT_k = 2 min over covers of the edges by k subtrees
// S_1..S_k containing the root of max_i |S_i|. The search is exact and
// exponential in the number of leaves; it is meant for small trees: each rooted
// tree with 14 edges takes under 10 microseconds for k = 2..4, random trees
// with 40 edges up to about 10 ms, but 60 edges with k >= 4 can take seconds
// (docs/performance.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mrdfs/model/graph.hpp"

namespace mrdfs {

// The most edges for which the claims and the tightness table compute OPT_k:
// beyond it the exact search can take seconds to hours (docs/performance.md),
// so they treat larger trees as outside their scope.
inline constexpr std::size_t kMaxOptimumEdges = 40;

struct OfflineOptimum {
  std::uint32_t steps = 0;           // OPT_k, in time steps (= 2 * max_i |S_i|)
  std::vector<std::uint32_t> owner;  // per edge id: one robot (0..k-1) whose walk covers it
};

// Returns the exact offline optimum of `robots` robots on `tree` from its root.
// Requires tree.is_tree() and robots >= 1; throws InputError otherwise.
OfflineOptimum offline_optimum(const Graph& tree, std::size_t robots);

}  // namespace mrdfs
