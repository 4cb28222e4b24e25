// Bounded model checking of MR-DFS on a symbolic tree.
//
// Paper: Theorem 1, "The algorithm MR-DFS explores any connected graph with e
// edges ... in at most 2e steps", and Theorem 3, "The MR-DFS algorithm with two
// robots explores a tree with e edges and radius r in time at most e + r".
//
// Encoding. The tree is symbolic: vertex 0 is the root and parent(v) in 0..v-1
// for v = 1..n-1 (every rooted tree with n vertices has such a numbering);
// depth(v) = depth(parent(v)) + 1 and r = the largest depth. The state at time t:
// each robot's vertex and whether it is active; for each non-root w, whether
// the edge parent(w)-w is finished at parent(w) and its departures. On a tree
// robots enter a vertex only from its parent and never bounce, so every robot
// at a vertex announces (SEMANTICS.md step 3): eligible are the children w with
// the edge not finished; it takes one with the fewest departures, counting the
// departures announced before it in the same step at the same vertex; with
// none eligible it goes to the parent, or terminates at the root. Robots at
// the same vertex at the same time are interchangeable on a tree (Algorithm 2:
// a robot's state is its position), so they announce in robot order without
// loss of generality. A return through parent(w)-w marks it finished at
// parent(w), visible to the choices of the step of arrival. 2e+1 choice steps
// are unrolled (times 0..2e). The negated property is asserted; unsat proves it
// for every tree with n vertices and every execution.
#include <fmt/format.h>

#include "mrdfs/model/errors.hpp"
#include "mrdfs/proofs/bounded_model_check.hpp"

namespace mrdfs::proofs {

ProofResult check_bounded(BoundedProperty property, unsigned n, unsigned k, unsigned timeout_ms) {
  MRDFS_INVARIANT(n >= 2 && k >= 1, "a tree with an edge and a robot");
  const unsigned e = n - 1, steps = 2 * e;
  z3::context ctx;
  z3::solver solver(ctx);
  solver.set(timeout_params(ctx, timeout_ms));
  auto I = [&](int v) { return ctx.int_val(v); };
  auto name = [](const char* what, unsigned a, unsigned b) { return fmt::format("{}_{}_{}", what, a, b); };

  std::vector<z3::expr> parent{I(0)}, depth{I(0)};
  for (unsigned v = 1; v < n; ++v) {
    parent.push_back(ctx.int_const(fmt::format("parent_{}", v).c_str()));
    depth.push_back(ctx.int_const(fmt::format("depth_{}", v).c_str()));
    solver.add(parent[v] >= 0 && parent[v] < static_cast<int>(v));
    for (unsigned u = 0; u < v; ++u) solver.add(z3::implies(parent[v] == static_cast<int>(u), depth[v] == depth[u] + 1));
  }
  const z3::expr radius = ctx.int_const("r");
  z3::expr attained = ctx.bool_val(false);
  for (unsigned v = 1; v < n; ++v) {
    solver.add(radius >= depth[v]);
    attained = attained || radius == depth[v];
  }
  solver.add(attained);
  // parent_of(x) for a symbolic vertex x >= 1.
  auto parent_of = [&](const z3::expr& x) {
    z3::expr p = I(0);
    for (unsigned v = 1; v < n; ++v) p = z3::ite(x == static_cast<int>(v), parent[v], p);
    return p;
  };

  std::vector<z3::expr> pos, active, finished, departures;  // current time
  for (unsigned i = 0; i < k; ++i) {
    pos.push_back(I(0));
    active.push_back(ctx.bool_val(true));
  }
  for (unsigned w = 0; w < n; ++w) {
    finished.push_back(ctx.bool_val(false));
    departures.push_back(I(0));
  }
  z3::expr late = ctx.bool_val(false);  // some robot terminates after the bound
  for (unsigned t = 0; t <= steps; ++t) {
    std::vector<z3::expr> next, goes_down, goes_up, stops;
    for (unsigned i = 0; i < k; ++i) {
      next.push_back(ctx.int_const(name("next", t, i).c_str()));
      z3::expr any = ctx.bool_val(false);
      std::vector<z3::expr> eligible, seen;
      for (unsigned w = 1; w < n; ++w) {
        eligible.push_back(parent[w] == pos[i] && !finished[w]);
        any = any || eligible.back();
        z3::expr s = departures[w];
        for (unsigned before = 0; before < i; ++before)
          s = s + z3::ite(goes_down[before] && pos[before] == pos[i] && next[before] == static_cast<int>(w), I(1), I(0));
        seen.push_back(s);
      }
      goes_down.push_back(active[i] && any);
      goes_up.push_back(active[i] && !any && pos[i] != 0);
      stops.push_back(active[i] && !any && pos[i] == 0);
      z3::expr choice = ctx.bool_val(false);
      for (unsigned w = 1; w < n; ++w) {
        choice = choice || (next[i] == static_cast<int>(w) && eligible[w - 1]);
        for (unsigned w2 = 1; w2 < n; ++w2)
          if (w2 != w)
            solver.add(z3::implies(goes_down[i] && next[i] == static_cast<int>(w) && eligible[w2 - 1],
                                   seen[w - 1] <= seen[w2 - 1]));
      }
      solver.add(z3::implies(goes_down[i], choice));
      solver.add(z3::implies(goes_up[i], next[i] == parent_of(pos[i])));
      solver.add(z3::implies(!goes_down[i] && !goes_up[i], next[i] == pos[i]));
      if (property == BoundedProperty::theorem3)
        late = late || (stops[i] && I(static_cast<int>(t)) > static_cast<int>(e) + radius);
      if (property == BoundedProperty::faster_than_dfs) late = late || (stops[i] && t >= steps);
    }
    // Arrival at t+1: finished marks and departures.
    std::vector<z3::expr> new_finished{ctx.bool_val(false)}, new_departures{I(0)};
    for (unsigned w = 1; w < n; ++w) {
      z3::expr mark = finished[w];
      z3::expr count = departures[w];
      for (unsigned i = 0; i < k; ++i) {
        mark = mark || (goes_up[i] && pos[i] == static_cast<int>(w));
        count = count + z3::ite(goes_down[i] && next[i] == static_cast<int>(w), I(1), I(0));
      }
      z3::expr f = ctx.bool_const(name("finished", t + 1, w).c_str());
      z3::expr d = ctx.int_const(name("departures", t + 1, w).c_str());
      solver.add(f == mark);
      solver.add(d == count);
      new_finished.push_back(f);
      new_departures.push_back(d);
    }
    for (unsigned i = 0; i < k; ++i) {
      z3::expr p = ctx.int_const(name("pos", t + 1, i).c_str());
      z3::expr a = ctx.bool_const(name("active", t + 1, i).c_str());
      solver.add(p == next[i]);
      solver.add(a == (active[i] && !stops[i]));
      pos[i] = p;
      active[i] = a;
    }
    finished = new_finished;
    departures = new_departures;
  }
  z3::expr still_running = ctx.bool_val(false);
  for (unsigned i = 0; i < k; ++i) still_running = still_running || active[i];
  solver.add(property == BoundedProperty::theorem1 ? still_running : (late || still_running));
  static const char* const names[] = {"bmc-theorem1", "bmc-theorem3", "bmc-faster-than-dfs"};

  ProofResult result{names[static_cast<int>(property)],
                     fmt::format("n={} k={}", n, k), Verdict::unknown, 0,
                     fmt::format("all trees with {} vertices, all executions, {} steps unrolled", n, steps + 1)};
  check_negation(solver, result);
  return result;
}

}  // namespace mrdfs::proofs
