// The exact offline optimum OPT_k on a tree (Section IV-A), by branch and bound.
//
// A rooted subtree is the union of the root paths of its leaves, so a cover of
// the edges by k rooted subtrees is an assignment of the tree's leaves to the k
// robots, and OPT_k = 2 min over assignments of max_i |S_i|. The search assigns
// the leaves in depth-first order l_0, l_1, ... . In that order the part of
// l_j's root path that robot i already holds ends at the lowest common ancestor
// of l_j with the last leaf given to i, and that depth is the minimum of the
// "gaps" depth(lca(l_t, l_t+1)) between the two leaves; so a robot is just its
// size and that shared depth, and giving it l_j costs depth(l_j) - shared.
//
// Pruning: a robot never grows to the best maximum found so far; robots with
// equal size and equal shared depth are interchangeable (one of them is tried);
// the edges no robot holds yet must fit into what the robots may still take;
// and the search stops as soon as the best meets the lower bound
// max(ceil(e/k), r) of Section IV-A. Candidates are tried smallest resulting
// size first, so the first leaf of the search is the best-fit greedy cover.
#include "mrdfs/model/optimum.hpp"

#include <algorithm>
#include <string>

#include "mrdfs/model/errors.hpp"

namespace mrdfs {
namespace {

// The leaves of a tree in depth-first order (ports in order) with the depths
// the search needs.
struct LeafOrder {
  std::vector<Vertex> leaf;
  std::vector<std::uint32_t> depth;  // depth(l_j)
  std::vector<std::uint32_t> gap;    // depth(lca(l_j, l_j+1)), j = 0..m-2
};

Vertex parent_of(const Graph& tree, Vertex v) { return tree.target(v, tree.parent_port(v)).neighbour; }

LeafOrder leaf_order(const Graph& tree) {
  LeafOrder order;
  std::vector<Vertex> stack{tree.root()};
  while (!stack.empty()) {
    const Vertex v = stack.back();
    stack.pop_back();
    if (v != tree.root() && tree.degree(v) == 1) {
      order.leaf.push_back(v);
      order.depth.push_back(static_cast<std::uint32_t>(tree.depth(v)));
      continue;
    }
    // Pushed in reverse so that port 0's subtree comes first.
    for (std::size_t p = tree.degree(v); p-- > 0;) {
      if (static_cast<Port>(p) == tree.parent_port(v)) continue;
      stack.push_back(tree.target(v, static_cast<Port>(p)).neighbour);
    }
  }
  for (std::size_t j = 0; j + 1 < order.leaf.size(); ++j) {
    Vertex a = order.leaf[j], b = order.leaf[j + 1];
    while (a != b) {
      if (tree.depth(a) >= tree.depth(b)) a = parent_of(tree, a);
      else b = parent_of(tree, b);
    }
    order.gap.push_back(static_cast<std::uint32_t>(tree.depth(a)));
  }
  return order;
}

// Returns, for each leaf, the robot of a cover with the least maximum |S_i|
// (robots numbered in order of first use), and that maximum in `best`.
std::vector<std::uint32_t> best_assignment(const LeafOrder& order, std::size_t edges,
                                           std::size_t robots, std::size_t lower,
                                           std::size_t& best) {
  const std::size_t m = order.leaf.size();
  const std::size_t k = std::min(robots, m);  // more robots than leaves never help
  // covered[j]: edges held by some robot once l_0..l_j-1 are placed.
  std::vector<std::size_t> covered(m + 1, 0);
  for (std::size_t j = 0; j < m; ++j)
    covered[j + 1] = covered[j] + order.depth[j] - (j == 0 ? 0 : order.gap[j - 1]);
  MRDFS_INVARIANT(covered[m] == edges, "the leaves' root paths cover every edge");

  std::vector<std::size_t> size(k, 0);
  std::vector<std::uint32_t> shared(m * k, 0);  // shared[j*k+i]: depth(lca(last leaf of i, l_j))
  std::vector<std::uint32_t> candidate(m * k), key(k + 1);
  std::vector<std::size_t> count(m, 0), next(m, 0), used_before(m, 0), cost(m, 0);
  std::vector<std::uint32_t> chosen(m, 0), answer(m, 0);
  std::size_t used = 0, total = 0;
  const auto largest = [&] {
    return used == 0 ? std::size_t{0}
                     : *std::max_element(size.begin(), size.begin() + static_cast<std::ptrdiff_t>(used));
  };
  best = edges + 1;  // every leaf to robot 0 gives `edges`, so the first complete cover improves it

  // Lists the robots that may take l_j, smallest resulting size first.
  const auto prepare = [&](std::size_t j) {
    count[j] = 0;
    next[j] = 0;
    used_before[j] = used;
    std::uint32_t* list = &candidate[j * k];
    const std::uint32_t* here = &shared[j * k];
    const auto insert = [&](std::uint32_t robot, std::uint32_t resulting) {
      std::size_t at = count[j]++;
      for (; at > 0 && key[at - 1] > resulting; --at) {
        key[at] = key[at - 1];
        list[at] = list[at - 1];
      }
      key[at] = resulting;
      list[at] = robot;
    };
    for (std::size_t i = 0; i < used; ++i) {
      const std::size_t resulting = size[i] + order.depth[j] - here[i];
      if (resulting >= best) continue;
      bool twin = false;
      for (std::size_t h = 0; h < i && !twin; ++h) twin = size[h] == size[i] && here[h] == here[i];
      if (!twin) insert(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(resulting));
    }
    if (used < k && order.depth[j] < best) insert(static_cast<std::uint32_t>(used), order.depth[j]);
  };
  const auto undo = [&](std::size_t j) {
    size[chosen[j]] -= cost[j];
    total -= cost[j];
    used = used_before[j];
  };

  std::size_t j = 0;
  bool improved = false;  // a cover was just found: placed robots may have reached `best`
  prepare(0);
  while (true) {
    if (improved) {
      improved = largest() >= best;
      if (improved) next[j] = count[j];
    }
    if (next[j] == count[j]) {
      if (j == 0) break;
      --j;
      undo(j);
      continue;
    }
    const std::uint32_t robot = candidate[j * k + next[j]++];
    const std::size_t added = robot < used_before[j] ? order.depth[j] - shared[j * k + robot] : order.depth[j];
    if (size[robot] + added >= best) {  // candidates are sorted, and `best` may have dropped since
      next[j] = count[j];
      continue;
    }
    size[robot] += added;
    total += added;
    cost[j] = added;
    chosen[j] = robot;
    used = std::max<std::size_t>(used, robot + 1);
    if (j + 1 == m) {
      best = largest();
      answer = chosen;
      improved = true;
      undo(j);
      if (best <= lower) break;
      continue;
    }
    // The edges below the placed leaves must fit into what the robots may still take.
    if (k * (best - 1) - total < edges - covered[j + 1]) {
      undo(j);
      continue;
    }
    const std::uint32_t gap = order.gap[j];
    for (std::size_t i = 0; i < used; ++i)
      shared[(j + 1) * k + i] = i == robot ? gap : std::min(shared[j * k + i], gap);
    ++j;
    prepare(j);
  }
  return answer;
}

}  // namespace

OfflineOptimum offline_optimum(const Graph& tree, std::size_t robots) {
  if (!tree.is_tree())
    throw InputError("offline optimum: expected a tree, got a graph with " +
                     std::to_string(tree.vertex_count()) + " vertices and " +
                     std::to_string(tree.edge_count()) + " edges");
  if (robots == 0) throw InputError("offline optimum: expected at least one robot, got k = 0");

  OfflineOptimum result;
  const std::size_t edges = tree.edge_count();
  if (edges == 0) return result;
  const LeafOrder order = leaf_order(tree);
  const std::size_t lower = std::max(edges / robots + (edges % robots != 0 ? 1 : 0), tree.radius());
  std::size_t best = 0;
  const std::vector<std::uint32_t> robot_of = best_assignment(order, edges, robots, lower, best);
  MRDFS_INVARIANT(best >= lower && best <= edges, "the optimum lies between the lower bound and e");
  MRDFS_INVARIANT(2 * best <= UINT32_MAX, "OPT_k fits in 32 bits");
  result.steps = static_cast<std::uint32_t>(2 * best);

  // Each edge goes to the robot of the first leaf below it: that robot's walk covers it.
  constexpr std::uint32_t kUnowned = UINT32_MAX;
  result.owner.assign(edges, kUnowned);
  for (std::size_t j = 0; j < order.leaf.size(); ++j) {
    for (Vertex v = order.leaf[j]; v != tree.root(); v = parent_of(tree, v)) {
      std::uint32_t& owner = result.owner[tree.target(v, tree.parent_port(v)).edge];
      if (owner != kUnowned) break;  // the rest of the root path is owned already
      owner = robot_of[j];
    }
  }
  return result;
}

}  // namespace mrdfs
