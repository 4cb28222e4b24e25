// The offline optimum of k robots on a known tree (Section IV-A's OPT), as a
// Z3 Optimize problem, and the lower bound the paper compares against.
//
// Section IV-A: an optimal explorer that knows the tree needs at least
// max(2e/k, 2r) steps. On a tree a closed walk from the root covering a rooted
// subtree S costs exactly 2|S| edges, so OPT_k = min over covers of the edge set
// by k root-containing subtrees S_1..S_k of max_i 2|S_i|.
#pragma once

#include <vector>

#include "mrdfs/model/graph.hpp"
#include "mrdfs/proofs/verdict.hpp"

namespace mrdfs::proofs {

struct OfflineOptimum {
  Verdict verdict = Verdict::unknown;  // proved = optimum found and proved optimal by Z3
  unsigned steps = 0;                  // OPT_k (valid iff proved)
  std::vector<unsigned> owner;         // per edge id, one robot whose walk covers it
  double seconds = 0;
};

// Minimises max_i 2|S_i| with Z3 Optimize: x[i][v] says edge parent(v)-v is in
// S_i; every edge is in some S_i; x[i][v] implies x[i][parent edge of parent(v)].
// Requires a tree and k >= 1.
OfflineOptimum offline_optimum_z3(const Graph& tree, unsigned robots, unsigned timeout_ms);

// Returns OPT_k by trying every owner robot for every edge (k^e assignments,
// each S_i closed towards the root). Requires a tree, k >= 1 and k^e small.
unsigned offline_optimum_brute_force(const Graph& tree, unsigned robots);

// Returns every rooted tree with e edges given by a parent array p(v) < v
// (vertex 0 the root; (e)! arrays, every rooted shape at least once).
std::vector<Graph> recursive_trees(unsigned edges);

// For every tree of recursive_trees(e), e <= max_edges, and k <= max_robots:
// Z3's optimum equals the brute force and is >= max(2e/k, 2r). Proved iff all do.
ProofResult check_offline_optimum(unsigned max_edges, unsigned max_robots, unsigned timeout_ms);

}  // namespace mrdfs::proofs
