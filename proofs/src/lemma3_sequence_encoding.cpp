// Lemma 3 at one vertex, second encoding: the announcements at v as one
// sequence of slots, with prefix sums (the "ranked" encoding in
// lemma3_decreasing_branching.cpp compares every pair of announcements).
//
// Paper (Section IV-C), as in lemma3.hpp: at a vertex visited by j robots with
// d outgoing edges, the proof bounds the sorted robot counts of the edges by
// j, j-1, ..., j-d+1 (j >= d) or j, ..., 1, 1, ..., 1 (j < d).
//
// Encoding. Slot t = 0..j(d+1)-1 holds one announcement at v (used slots form a
// prefix): robot rho_t, time tau_t (units of two steps, nondecreasing), edge
// x_t in 1..d or 0 (leave upwards), excursion length h_t >= 1. Per robot, before
// each slot: arrived, gone, away (the edge it is in, 0 = none) and ret (when it
// is back). A robot announces at its arrival time a_r (first announcement) or
// at ret (back through `away`); no other robot's pending time may lie before
// the slot's time, so slots follow the steps and, within a step, the free
// announcement order. At the end every robot is gone, so every pending
// announcement has a slot. finished_t(c) = finished_{t-1}(c) or some robot away
// in c is back at tau_t (arrivals before choices); departures_t(c) is the
// prefix count of earlier slots taking c (earlier steps and earlier in the
// same step). The rule is SEMANTICS.md step 3, as in the ranked encoding;
// robots are numbered by first announcement, edges by first departure.
// synchronised_returns: robots away in the same edge at the same time have the
// same ret (equivalent to "all robots that took c come back together": a robot
// can only enter c while c is unfinished, i.e. while the others are still in it).
// Every execution at v of every tree is a model, as for the ranked encoding
// (docs/proofs.md); the two are cross-checked in tests/proofs/lemma3_test.cpp.
#include <fmt/format.h>

#include "mrdfs/model/errors.hpp"
#include "mrdfs/proofs/lemma3.hpp"

namespace mrdfs::proofs {

namespace {

unsigned bound_of(unsigned j, unsigned a) { return a <= j ? j - a + 1 : 1; }

}  // namespace

Lemma3Outcome check_lemma3_sequence(const Lemma3Query& q) {
  MRDFS_INVARIANT(q.robots >= 1 && q.edges >= 1, "Lemma 3 needs j >= 1 and d >= 1");
  const unsigned j = q.robots, d = q.edges, slots = j * (d + 1);
  z3::context ctx;
  const Lemma3ContextGuard guard(q, ctx);
  z3::solver solver(ctx);
  solver.set(timeout_params(ctx, q.timeout_ms));
  auto name = [](const char* what, unsigned a, unsigned b) { return fmt::format("{}_{}_{}", what, a, b); };
  auto I = [&](int v) { return ctx.int_val(v); };

  std::vector<z3::expr> arrival;
  for (unsigned r = 0; r < j; ++r) {
    arrival.push_back(ctx.int_const(fmt::format("a_{}", r).c_str()));
    solver.add(arrival[r] >= 0);
  }
  solver.add(arrival[0] == 0);

  // Per-robot state before slot t, t = 0..slots.
  std::vector<std::vector<z3::expr>> arrived(slots + 1), gone(slots + 1), away(slots + 1), ret(slots + 1);
  for (unsigned t = 0; t <= slots; ++t)
    for (unsigned r = 0; r < j; ++r) {
      if (t == 0) {
        arrived[t].push_back(ctx.bool_val(false));
        gone[t].push_back(ctx.bool_val(false));
        away[t].push_back(I(0));
        ret[t].push_back(I(0));
      } else {
        arrived[t].push_back(ctx.bool_const(name("arrived", t, r).c_str()));
        gone[t].push_back(ctx.bool_const(name("gone", t, r).c_str()));
        away[t].push_back(ctx.int_const(name("away", t, r).c_str()));
        ret[t].push_back(ctx.int_const(name("ret", t, r).c_str()));
      }
    }
  std::vector<z3::expr> used, robot, time, edge, length;
  std::vector<std::vector<z3::expr>> finished(slots), departures(slots + 1);
  for (unsigned c = 1; c <= d; ++c) departures[0].push_back(I(0));

  for (unsigned t = 0; t < slots; ++t) {
    used.push_back(ctx.bool_const(fmt::format("used_{}", t).c_str()));
    robot.push_back(ctx.int_const(fmt::format("robot_{}", t).c_str()));
    time.push_back(ctx.int_const(fmt::format("tau_{}", t).c_str()));
    edge.push_back(ctx.int_const(fmt::format("x_{}", t).c_str()));
    length.push_back(ctx.int_const(fmt::format("h_{}", t).c_str()));
    const z3::expr& u = used[t];
    if (t > 0) solver.add(z3::implies(u, used[t - 1] && time[t - 1] <= time[t]));
    solver.add(z3::implies(u, robot[t] >= 0 && robot[t] < static_cast<int>(j) && edge[t] >= 0 &&
                                  edge[t] <= static_cast<int>(d) && length[t] >= 1));
    for (unsigned r = 0; r < j; ++r) {
      const z3::expr me = u && robot[t] == static_cast<int>(r);
      // When r announces: at its arrival (first time) or when back from its edge.
      solver.add(z3::implies(me, !gone[t][r]));
      solver.add(z3::implies(me && !arrived[t][r], time[t] == arrival[r]));
      solver.add(z3::implies(me && arrived[t][r], away[t][r] >= 1 && time[t] == ret[t][r]));
      // Nobody's pending announcement lies in the past of this slot.
      solver.add(z3::implies(u && !gone[t][r], z3::ite(arrived[t][r], ret[t][r], arrival[r]) >= time[t]));
      // Robots are numbered by first announcement.
      if (r > 0) solver.add(z3::implies(me && !arrived[t][r], arrived[t][r - 1]));
      // Transition.
      const z3::expr leaves = edge[t] == 0;
      solver.add(arrived[t + 1][r] == (arrived[t][r] || me));
      solver.add(gone[t + 1][r] == (gone[t][r] || (me && leaves)));
      solver.add(away[t + 1][r] == z3::ite(me, z3::ite(leaves, I(0), edge[t]), away[t][r]));
      solver.add(ret[t + 1][r] == z3::ite(me && !leaves, time[t] + length[t], ret[t][r]));
    }
    // finished (before the choices of slot t) and departures (earlier slots).
    z3::expr any_eligible = ctx.bool_val(false);
    for (unsigned c = 1; c <= d; ++c) {
      z3::expr f = t > 0 ? finished[t - 1][c - 1] : ctx.bool_val(false);
      for (unsigned r = 0; r < j; ++r)
        f = f || (!gone[t][r] && arrived[t][r] && away[t][r] == static_cast<int>(c) && ret[t][r] <= time[t]);
      z3::expr named = ctx.bool_const(name("finished", t, c).c_str());
      solver.add(named == (u && f));
      finished[t].push_back(named);
      any_eligible = any_eligible || !named;
      z3::expr next = ctx.int_const(name("departures", t + 1, c).c_str());
      solver.add(next == departures[t][c - 1] + z3::ite(u && edge[t] == static_cast<int>(c), I(1), I(0)));
      departures[t + 1].push_back(next);
    }
    z3::expr rule = z3::ite(any_eligible, edge[t] >= 1, edge[t] == 0);
    for (unsigned c = 1; c <= d; ++c) {
      const z3::expr takes = edge[t] == static_cast<int>(c);
      rule = rule && z3::implies(takes, !finished[t][c - 1]);
      if (c >= 2) rule = rule && z3::implies(takes, departures[t][c - 2] >= 1);  // edges by first departure
      if (q.rule == ChoiceRule::least_used)
        for (unsigned c2 = 1; c2 <= d; ++c2)
          if (c2 != c)
            rule = rule &&
                   z3::implies(takes && !finished[t][c2 - 1], departures[t][c - 1] <= departures[t][c2 - 1]);
    }
    solver.add(z3::implies(u, rule));
    if (q.arrivals_together)
      for (unsigned r = 0; r < j; ++r) solver.add(arrival[r] == 0);
    if (q.abstraction == Abstraction::synchronised_returns)
      for (unsigned r = 0; r < j; ++r)
        for (unsigned r2 = r + 1; r2 < j; ++r2)
          solver.add(z3::implies(!gone[t + 1][r] && !gone[t + 1][r2] && arrived[t + 1][r] && arrived[t + 1][r2] &&
                                     away[t + 1][r] >= 1 && away[t + 1][r] == away[t + 1][r2],
                                 ret[t + 1][r] == ret[t + 1][r2]));
  }
  for (unsigned r = 0; r < j; ++r) solver.add(gone[slots][r]);

  const std::vector<z3::expr>& counts = departures[slots];
  auto edges_with_at_least = [&](unsigned threshold) {
    z3::expr k = I(0);
    for (const z3::expr& c : counts) k = k + z3::ite(c >= static_cast<int>(threshold), I(1), I(0));
    return k;
  };
  if (q.reading == Lemma3Reading::statement) {
    solver.add(edges_with_at_least(j - q.statement_i) >= static_cast<int>(q.statement_i + 2));
  } else if (q.reading == Lemma3Reading::worst_case) {
    for (unsigned t = 1; t <= j; ++t) {
      unsigned listed = 0;
      for (unsigned a = 1; a <= d; ++a) listed += bound_of(j, a) >= t;
      solver.add(edges_with_at_least(t) == static_cast<int>(listed));
    }
  } else {
    z3::expr violated = ctx.bool_val(false);
    for (unsigned a = 1; a <= d; ++a)
      violated = violated || edges_with_at_least(bound_of(j, a) + 1) >= static_cast<int>(a);
    solver.add(violated);
  }

  Lemma3Outcome outcome;
  outcome.result.parameters = fmt::format("j={} d={}", j, d);
  if (q.reading == Lemma3Reading::statement) outcome.result.parameters += fmt::format(" i={}", q.statement_i);
  Stopwatch watch;
  const z3::check_result answer = solver.check();
  outcome.result.seconds = watch.seconds();
  outcome.result.verdict = verdict_of(answer, answer == z3::unknown ? solver.reason_unknown() : "");
  if (answer == z3::unknown) outcome.result.detail = "Z3: " + solver.reason_unknown();
  if (answer != z3::sat) return outcome;

  const z3::model m = solver.get_model();
  auto value = [&](const z3::expr& x) { return static_cast<unsigned>(m.eval(x, true).get_numeral_int()); };
  Lemma3Schedule s;
  s.robots = j;
  s.edges = d;
  s.counts.assign(d, 0);
  for (unsigned r = 0; r < j; ++r) s.arrival.push_back(value(arrival[r]));
  for (unsigned t = 0; t < slots; ++t) {
    if (!m.eval(used[t], true).is_true()) break;
    Lemma3Announcement a;
    a.robot = value(robot[t]);
    a.time = value(time[t]);
    a.order = t;
    a.edge = value(edge[t]);
    a.return_time = a.edge ? a.time + value(length[t]) : 0;
    if (a.edge) ++s.counts[a.edge - 1];
    s.announcements.push_back(a);
  }
  outcome.result.detail = s.text();
  outcome.schedule = std::move(s);
  return outcome;
}

}  // namespace mrdfs::proofs
