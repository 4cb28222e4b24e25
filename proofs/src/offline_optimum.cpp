// The offline optimum OPT_k on a known tree, by Z3 Optimize and by brute force.
//
// Paper (Section IV-A): "for a given graph G with e edges and radius r, the lower
// bound for the exploration time is ... max(2e/k, 2r) if it is a tree. Since the
// optimum strategy, which knows the graph in advance and just has to visit all
// edges, takes at least this time ...".
//
// Encoding: each robot's closed walk from the root covers a subtree S_i that
// contains the root; walking S_i by DFS costs 2|S_i|, and no closed walk
// covering S_i is shorter (it crosses each edge of S_i twice). Boolean x[i][v]
// puts the edge from v to its parent into S_i; S_i is closed towards the root;
// every edge is in some S_i; T >= 2|S_i| for all i; Z3 Optimize minimises T.
// The claim checked over small trees is that Z3's optimum equals an exhaustive
// search over owners and is at least max(2e/k, 2r): the lower bound of Section IV-A.
#include <algorithm>
#include <numeric>

#include <fmt/format.h>

#include "mrdfs/model/errors.hpp"
#include "mrdfs/proofs/offline_optimum.hpp"

namespace mrdfs::proofs {

namespace {

// parent[v] for v != root (root: itself), and the parent edge of v.
struct TreeShape {
  std::vector<Vertex> parent;
  std::vector<EdgeId> parent_edge;
};

TreeShape shape_of(const Graph& tree) {
  MRDFS_INVARIANT(tree.is_tree(), "the offline optimum is defined here on trees");
  TreeShape s;
  s.parent.assign(tree.vertex_count(), tree.root());
  s.parent_edge.assign(tree.vertex_count(), 0);
  for (Vertex v = 0; v < tree.vertex_count(); ++v) {
    if (v == tree.root()) continue;
    const PortTarget& t = tree.target(v, tree.parent_port(v));
    s.parent[v] = t.neighbour;
    s.parent_edge[v] = t.edge;
  }
  return s;
}

}  // namespace

OfflineOptimum offline_optimum_z3(const Graph& tree, unsigned robots, unsigned timeout_ms) {
  const TreeShape shape = shape_of(tree);
  const Vertex root = tree.root();
  z3::context ctx;
  z3::optimize opt(ctx);
  opt.set(timeout_params(ctx, timeout_ms));
  const std::size_t n = tree.vertex_count();
  std::vector<std::vector<z3::expr>> x(robots);
  for (unsigned i = 0; i < robots; ++i)
    for (Vertex v = 0; v < n; ++v) x[i].push_back(ctx.bool_const(fmt::format("x_{}_{}", i, v).c_str()));
  const z3::expr longest = ctx.int_const("T");
  for (Vertex v = 0; v < n; ++v) {
    if (v == root) continue;
    z3::expr covered = ctx.bool_val(false);
    for (unsigned i = 0; i < robots; ++i) {
      covered = covered || x[i][v];
      if (shape.parent[v] != root) opt.add(z3::implies(x[i][v], x[i][shape.parent[v]]));
    }
    opt.add(covered);
  }
  for (unsigned i = 0; i < robots; ++i) {
    z3::expr size = ctx.int_val(0);
    for (Vertex v = 0; v < n; ++v)
      if (v != root) size = size + z3::ite(x[i][v], ctx.int_val(1), ctx.int_val(0));
    opt.add(longest >= 2 * size);
  }
  opt.minimize(longest);
  OfflineOptimum result;
  Stopwatch watch;
  const z3::check_result answer = opt.check();
  result.seconds = watch.seconds();
  if (answer != z3::sat) {
    result.verdict = answer == z3::unknown ? verdict_of(answer, Z3_optimize_get_reason_unknown(ctx, opt)) : Verdict::unknown;
    return result;
  }
  const z3::model m = opt.get_model();
  result.verdict = Verdict::proved;
  result.steps = static_cast<unsigned>(m.eval(longest, true).get_numeral_int());
  result.owner.assign(tree.edge_count(), 0);
  for (Vertex v = 0; v < n; ++v) {
    if (v == root) continue;
    for (unsigned i = 0; i < robots; ++i)
      if (m.eval(x[i][v], true).is_true()) {
        result.owner[shape.parent_edge[v]] = i;
        break;
      }
  }
  return result;
}

unsigned offline_optimum_brute_force(const Graph& tree, unsigned robots) {
  const TreeShape shape = shape_of(tree);
  const std::size_t n = tree.vertex_count();
  std::vector<Vertex> non_root;
  for (Vertex v = 0; v < n; ++v)
    if (v != tree.root()) non_root.push_back(v);
  std::vector<unsigned> owner(non_root.size(), 0);
  unsigned best = ~0u;
  std::vector<std::uint8_t> in(n * robots);
  while (true) {
    std::fill(in.begin(), in.end(), 0);
    for (std::size_t idx = 0; idx < non_root.size(); ++idx)
      for (Vertex v = non_root[idx]; v != tree.root(); v = shape.parent[v]) in[owner[idx] * n + v] = 1;
    unsigned longest = 0;
    for (unsigned i = 0; i < robots; ++i)
      longest = std::max(longest, 2u * static_cast<unsigned>(std::count(in.begin() + i * n, in.begin() + (i + 1) * n, 1)));
    best = std::min(best, longest);
    std::size_t idx = 0;
    for (; idx < owner.size(); ++idx) {
      if (++owner[idx] < robots) break;
      owner[idx] = 0;
    }
    if (idx == owner.size()) break;
  }
  return best == ~0u ? 0 : best;
}

std::vector<Graph> recursive_trees(unsigned edges) {
  std::vector<Graph> trees;
  std::vector<Vertex> parent(edges + 1, 0);  // parent[v] for v = 1..e, parent[v] < v
  while (true) {
    std::vector<Edge> list;
    for (Vertex v = 1; v <= edges; ++v) list.push_back({parent[v], v});
    trees.push_back(Graph::from_edges(edges + 1, list, 0, "recursive tree"));
    Vertex v = 1;
    for (; v <= edges; ++v) {
      if (++parent[v] < v) break;
      parent[v] = 0;
    }
    if (v > edges) break;
  }
  return trees;
}

ProofResult check_offline_optimum(unsigned max_edges, unsigned max_robots, unsigned timeout_ms) {
  ProofResult result{"offline-optimum", fmt::format("e<={} k<={}", max_edges, max_robots), Verdict::proved, 0, ""};
  Stopwatch watch;
  std::size_t instances = 0;
  for (unsigned e = 1; e <= max_edges; ++e)
    for (const Graph& tree : recursive_trees(e))
      for (unsigned k = 1; k <= max_robots; ++k) {
        ++instances;
        const OfflineOptimum z = offline_optimum_z3(tree, k, timeout_ms);
        if (z.verdict != Verdict::proved) {
          result.verdict = z.verdict;
          result.detail = fmt::format("Z3 Optimize did not finish on a tree with e={} k={}", e, k);
          result.seconds = watch.seconds();
          return result;
        }
        const unsigned brute = offline_optimum_brute_force(tree, k);
        const unsigned lower = std::max((2 * e + k - 1) / k, 2u * static_cast<unsigned>(tree.radius()));
        if (z.steps != brute || z.steps < lower) {
          result.verdict = Verdict::counterexample;
          std::string edges_text;
          for (const Edge& x : tree.edges()) edges_text += fmt::format(" {}-{}", x.u, x.v);
          result.detail = fmt::format("tree{} k={}: Z3 optimum {}, brute force {}, lower bound max(2e/k,2r) = {}",
                                      edges_text, k, z.steps, brute, lower);
          result.seconds = watch.seconds();
          return result;
        }
      }
  result.seconds = watch.seconds();
  result.detail = fmt::format("{} (tree, k) instances: Z3 optimum = brute force >= max(2e/k, 2r)", instances);
  return result;
}

}  // namespace mrdfs::proofs
