// Lemma 3, the decreasing branching property, at one vertex v of a tree.
//
// Paper (Section IV-C): "If a vertex is visited by j robots, then among the
// outgoing edges there is at most one edge that is taken by all j robots, and
// at most i+1 edges that are taken by at least j-i robots, for i = 0,...,j-1."
// The proof ends: sorted descending, the d outgoing edges are used by at most
// j, j-1, ..., j-d+1 robots (j >= d), or j, j-1, ..., 1, 1, ..., 1 (j < d).
//
// Encoding. Time is counted in units of two steps (every robot is at v only at
// steps of the parity of v's depth, a tree being bipartite). Robot r reaches v
// at time a_r (free; a_0 = 0, a_0 <= a_1 <= ..., and robots arriving together
// ordered by their first announcement, break the robots' symmetry)
// and then makes announcements m = 0..d-1 at times s_{r,m}: s_{r,0} = a_r and
// s_{r,m+1} = s_{r,m} + h_{r,m}, h >= 1 (an excursion into a child subtree is a
// closed walk of even length >= 2). Announcement m takes outgoing edge
// x_{r,m} in 1..d or leaves v upwards (x = 0; on a tree the robot never
// returns); later announcements exist only while the robot keeps taking edges.
// A rank key_{r,m} orders all announcements: earlier times first, and within a
// time step the announcement order, which is free. The rules at v are exact
// (SEMANTICS.md, step 3): edge c is finished at time s iff some robot came
// back through it at a time <= s (arrivals are applied before choices); it is
// eligible iff not finished (outgoing edges are nobody's entrance edge to v);
// departures(c) seen by an announcement count the announcements of c ranked
// before it (earlier steps, and earlier in the same step). A robot takes an
// eligible edge if there is one - under least-used one with the fewest
// departures - and leaves upwards otherwise. Each robot takes each edge at most
// once (finished after its own return), so d announcements per robot bound
// nothing (a (d+1)-th one can only leave v upwards). The edges are numbered by their first departure
// (symmetry breaking: edge c+1 is first taken after edge c).
//
// Abstraction of the subtrees: free_durations lets every excursion last any
// h >= 1 on its own; synchronised_returns adds that all robots that took the
// same edge come back at the same time, which holds on every tree
// (docs/proofs.md proves it from the synchronous rules, like Lemma 2).
// Either way every behaviour of every tree at v is a model of the encoding, so
// unsat of the negated bound proves the bound for all trees with that j and d.
// A model (sat) is a schedule; it is a real counterexample only once replayed.
//
// This file holds the "ranked" encoding and check_lemma3, which runs it and the
// "sequence" encoding (lemma3_sequence_encoding.cpp) as a portfolio on two
// threads: the first definite answer interrupts the other.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <limits>
#include <sstream>
#include <thread>
#include <tuple>

#include <fmt/format.h>

#include "mrdfs/model/errors.hpp"
#include "mrdfs/proofs/lemma3.hpp"

namespace mrdfs::proofs {

std::string Lemma3Schedule::text() const {
  std::ostringstream out;
  out << "arrivals (time unit = 2 steps):";
  for (unsigned r = 0; r < robots; ++r) out << " r" << r << "@" << arrival[r];
  out << "\n";
  for (const Lemma3Announcement& a : announcements) {
    if (a.edge == 0)
      out << fmt::format("  t={:<3} #{:<3} r{} leaves v upwards (no edge eligible)\n", a.time, a.order, a.robot);
    else
      out << fmt::format("  t={:<3} #{:<3} r{} takes edge {} (back at t={})\n", a.time, a.order, a.robot, a.edge,
                         a.return_time);
  }
  out << "counts:";
  for (unsigned c = 0; c < edges; ++c) out << " e" << c + 1 << "=" << counts[c];
  return out.str();
}

namespace {

// The proof's bound on the a-th largest count (1-based).
unsigned proof_bound(unsigned j, unsigned a) { return a <= j ? j - a + 1 : 1; }

std::string query_text(const Lemma3Query& q) {
  std::string s = fmt::format("j={} d={}", q.robots, q.edges);
  if (q.reading == Lemma3Reading::statement) s += fmt::format(" i={}", q.statement_i);
  return s;
}

}  // namespace

void Lemma3Interrupter::attach(z3::context* context) {
  std::lock_guard<std::mutex> lock(mutex_);
  contexts_.push_back(context);
  if (interrupted_) context->interrupt();
}

void Lemma3Interrupter::detach(z3::context* context) {
  std::lock_guard<std::mutex> lock(mutex_);
  contexts_.erase(std::remove(contexts_.begin(), contexts_.end(), context), contexts_.end());
}

void Lemma3Interrupter::interrupt_all() {
  std::lock_guard<std::mutex> lock(mutex_);
  interrupted_ = true;
  for (z3::context* c : contexts_) c->interrupt();
}

Lemma3Outcome check_lemma3(const Lemma3Query& q) {
  if (q.encoding == Lemma3Encoding::sequence) return check_lemma3_sequence(q);
  if (q.encoding == Lemma3Encoding::ranked) return check_lemma3_ranked(q);
  // Portfolio: the first definite answer (sat or unsat) wins and stops the other.
  Lemma3Interrupter interrupter;
  Lemma3Query ranked = q, sequence = q;
  ranked.encoding = Lemma3Encoding::ranked;
  sequence.encoding = Lemma3Encoding::sequence;
  ranked.interrupter = sequence.interrupter = &interrupter;
  // An interrupted context may throw from any call; that run then simply lost.
  auto guarded = [](Lemma3Outcome (*check)(const Lemma3Query&), const Lemma3Query& query) {
    try {
      return check(query);
    } catch (const z3::exception& e) {
      Lemma3Outcome lost;
      lost.result.verdict = Verdict::unknown;
      lost.result.detail = std::string("Z3: ") + e.msg();
      return lost;
    }
  };
  Lemma3Outcome from_ranked;
  std::atomic<bool> ranked_done{false}, sequence_done{false};
  auto definite = [](const Lemma3Outcome& o) {
    return o.result.verdict == Verdict::proved || o.result.verdict == Verdict::counterexample;
  };
  std::thread other([&] {
    from_ranked = guarded(check_lemma3_ranked, ranked);
    ranked_done = true;
    while (definite(from_ranked) && !sequence_done) {
      interrupter.interrupt_all();
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });
  Lemma3Outcome from_sequence = guarded(check_lemma3_sequence, sequence);
  sequence_done = true;
  // An interrupt that arrives while the other encoding is still being built may
  // be missed by the check that follows, so it is repeated until that one ends.
  while (definite(from_sequence) && !ranked_done) {
    interrupter.interrupt_all();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  other.join();
  const double seconds = std::max(from_ranked.result.seconds, from_sequence.result.seconds);
  Lemma3Outcome chosen;
  if (definite(from_sequence) && (!definite(from_ranked) || from_sequence.result.seconds <= from_ranked.result.seconds))
    chosen = std::move(from_sequence);
  else if (definite(from_ranked))
    chosen = std::move(from_ranked);
  else
    chosen = std::move(from_sequence);
  if (definite(chosen)) chosen.result.seconds = std::min(chosen.result.seconds, seconds);
  else chosen.result.seconds = seconds;
  return chosen;
}

// Attaches a context to the query's interrupter for the lifetime of the guard.
Lemma3ContextGuard::Lemma3ContextGuard(const Lemma3Query& q, z3::context& context)
    : interrupter_(q.interrupter), context_(&context) {
  if (interrupter_) interrupter_->attach(context_);
}

Lemma3ContextGuard::~Lemma3ContextGuard() {
  if (interrupter_) interrupter_->detach(context_);
}

Lemma3Outcome check_lemma3_ranked(const Lemma3Query& q) {
  MRDFS_INVARIANT(q.robots >= 1 && q.edges >= 1, "Lemma 3 needs j >= 1 and d >= 1");
  MRDFS_INVARIANT(q.reading == Lemma3Reading::proof || q.statement_i < q.robots, "statement needs i < j");
  // A robot's announcement after its d-th excursion is forced (all its edges are
  // finished by its own returns) and moves nothing: it is left out.
  const unsigned j = q.robots, d = q.edges, per_robot = d, n = j * per_robot;

  z3::context ctx;
  const Lemma3ContextGuard guard(q, ctx);
  z3::solver solver(ctx);
  solver.set(timeout_params(ctx, q.timeout_ms));
  auto num = [&](unsigned v) { return ctx.int_val(v); };

  std::vector<z3::expr> start, duration, edge, key, active;
  for (unsigned r = 0; r < j; ++r) {
    z3::expr arrival = ctx.int_const(fmt::format("a_{}", r).c_str());
    solver.add(arrival >= 0);
    if (r == 0 || q.arrivals_together) solver.add(arrival == 0);
    if (r > 0) solver.add(start[(r - 1) * per_robot] <= arrival);
    for (unsigned m = 0; m < per_robot; ++m) {
      const unsigned e = r * per_robot + m;
      duration.push_back(ctx.int_const(fmt::format("h_{}_{}", r, m).c_str()));
      edge.push_back(ctx.int_const(fmt::format("x_{}_{}", r, m).c_str()));
      key.push_back(ctx.int_const(fmt::format("key_{}_{}", r, m).c_str()));
      if (m == 0) {
        start.push_back(arrival);
        active.push_back(ctx.bool_val(true));
      } else {
        start.push_back(start[e - 1] + duration[e - 1]);
        active.push_back(active[e - 1] && edge[e - 1] != 0);
      }
      solver.add(duration[e] >= 1);
      solver.add(edge[e] >= 0 && edge[e] <= static_cast<int>(d));
    }
  }
  auto takes = [&](unsigned e, unsigned c) { return active[e] && edge[e] == static_cast<int>(c); };
  auto back = [&](unsigned e) { return start[e] + duration[e]; };

  // Robots are interchangeable: order those arriving together by their first announcement.
  for (unsigned r = 1; r < j; ++r)
    solver.add(z3::implies(start[(r - 1) * per_robot] == start[r * per_robot],
                           key[(r - 1) * per_robot] < key[r * per_robot]));

  // The rank: distinct, and consistent with time.
  for (unsigned e = 0; e < n; ++e)
    for (unsigned f = e + 1; f < n; ++f) {
      solver.add(z3::implies(active[e] && active[f], key[e] != key[f]));
      solver.add(z3::implies(active[e] && active[f] && start[e] < start[f], key[e] < key[f]));
      solver.add(z3::implies(active[e] && active[f] && start[f] < start[e], key[f] < key[e]));
    }

  for (unsigned f = 0; f < n; ++f) {
    std::vector<z3::expr> eligible, departures;
    z3::expr any_eligible = ctx.bool_val(false);
    for (unsigned c = 1; c <= d; ++c) {
      z3::expr finished = ctx.bool_val(false);
      z3::expr count = num(0);
      for (unsigned e = 0; e < n; ++e) {
        finished = finished || (takes(e, c) && back(e) <= start[f]);
        if (e != f) count = count + z3::ite(takes(e, c) && key[e] < key[f], num(1), num(0));
      }
      // Named, so that the least-used comparisons are atoms over two variables.
      z3::expr named = ctx.int_const(fmt::format("departures_{}_{}", f, c).c_str());
      solver.add(named == count);
      eligible.push_back(!finished);
      departures.push_back(named);
      any_eligible = any_eligible || !finished;
    }
    z3::expr rule = z3::ite(any_eligible, edge[f] >= 1, edge[f] == 0);
    for (unsigned c = 1; c <= d; ++c) {
      rule = rule && z3::implies(edge[f] == static_cast<int>(c), eligible[c - 1]);
      if (q.rule == ChoiceRule::least_used)
        for (unsigned c2 = 1; c2 <= d; ++c2)
          if (c2 != c)
            rule = rule && z3::implies(edge[f] == static_cast<int>(c) && eligible[c2 - 1],
                                       departures[c - 1] <= departures[c2 - 1]);
    }
    solver.add(z3::implies(active[f], rule));
    // Symmetry of the edges: edge c (c >= 2) is first taken after edge c-1 was taken.
    for (unsigned c = 2; c <= d; ++c) {
      z3::expr earlier = ctx.bool_val(false);
      for (unsigned e = 0; e < n; ++e)
        if (e != f) earlier = earlier || (takes(e, c - 1) && key[e] < key[f]);
      solver.add(z3::implies(takes(f, c), earlier));
    }
  }

  if (q.abstraction == Abstraction::synchronised_returns)
    for (unsigned e = 0; e < n; ++e)
      for (unsigned f = e + 1; f < n; ++f)
        for (unsigned c = 1; c <= d; ++c) solver.add(z3::implies(takes(e, c) && takes(f, c), back(e) == back(f)));

  std::vector<z3::expr> counts;
  for (unsigned c = 1; c <= d; ++c) {
    z3::expr count = num(0);
    for (unsigned e = 0; e < n; ++e) count = count + z3::ite(takes(e, c), num(1), num(0));
    counts.push_back(count);
  }
  auto edges_with_at_least = [&](unsigned threshold) {
    z3::expr k = num(0);
    for (const z3::expr& c : counts) k = k + z3::ite(c >= static_cast<int>(threshold), num(1), num(0));
    return k;
  };
  if (q.reading == Lemma3Reading::statement) {
    solver.add(edges_with_at_least(j - q.statement_i) >= static_cast<int>(q.statement_i + 2));
  } else if (q.reading == Lemma3Reading::worst_case) {
    // Equal multisets: for every threshold, as many counts reach it as in the proof's list.
    for (unsigned t = 1; t <= j; ++t) {
      unsigned listed = 0;
      for (unsigned a = 1; a <= d; ++a) listed += proof_bound(j, a) >= t;
      solver.add(edges_with_at_least(t) == static_cast<int>(listed));
    }
  } else {
    z3::expr violated = ctx.bool_val(false);
    for (unsigned a = 1; a <= d; ++a)
      violated = violated || edges_with_at_least(proof_bound(j, a) + 1) >= static_cast<int>(a);
    solver.add(violated);
  }

  Lemma3Outcome outcome;
  outcome.result.parameters = query_text(q);
  Stopwatch watch;
  const z3::check_result answer = solver.check();
  outcome.result.seconds = watch.seconds();
  outcome.result.verdict = verdict_of(answer, answer == z3::unknown ? solver.reason_unknown() : "");
  if (answer == z3::unknown) outcome.result.detail = "Z3: " + solver.reason_unknown();
  if (answer != z3::sat) return outcome;

  z3::model model = solver.get_model();
  auto value = [&](const z3::expr& x) { return static_cast<unsigned>(model.eval(x, true).get_numeral_int()); };
  Lemma3Schedule s;
  s.robots = j;
  s.edges = d;
  s.counts.assign(d, 0);
  for (unsigned r = 0; r < j; ++r) s.arrival.push_back(value(start[r * per_robot]));
  std::vector<std::int64_t> raw_rank;  // parallel to s.announcements
  for (unsigned e = 0; e < n; ++e) {
    if (!model.eval(active[e], true).is_true()) continue;
    Lemma3Announcement a;
    a.robot = e / per_robot;
    a.time = value(start[e]);
    a.edge = value(edge[e]);
    a.return_time = a.edge ? value(back(e)) : 0;
    if (a.edge) ++s.counts[a.edge - 1];
    s.announcements.push_back(a);
    raw_rank.push_back(model.eval(key[e], true).get_numeral_int64());
    if (e % per_robot == per_robot - 1 && a.edge) {
      // The left-out last announcement: back from its d-th edge, the robot leaves v.
      s.announcements.push_back({a.robot, a.return_time, 0, 0, 0});
      raw_rank.push_back(std::numeric_limits<std::int64_t>::max());
    }
  }
  // Ranks are arbitrary integers; renumber them 0, 1, ... in order.
  {
    std::vector<std::tuple<unsigned, std::int64_t, std::size_t>> ranks;
    for (std::size_t i = 0; i < raw_rank.size(); ++i) ranks.emplace_back(s.announcements[i].time, raw_rank[i], i);
    std::sort(ranks.begin(), ranks.end());
    for (std::size_t rank = 0; rank < ranks.size(); ++rank)
      s.announcements[std::get<2>(ranks[rank])].order = static_cast<unsigned>(rank);
    std::sort(s.announcements.begin(), s.announcements.end(),
              [](const Lemma3Announcement& x, const Lemma3Announcement& y) { return x.order < y.order; });
  }
  outcome.result.detail = s.text();
  outcome.schedule = std::move(s);
  return outcome;
}

}  // namespace mrdfs::proofs
