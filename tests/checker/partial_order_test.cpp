// Partial-order reduction (issue 21, item 2; docs/checker.md, "Partial-order
// reduction"): the persistent sets built from the dependency relation must
// leave every verdict as the search without them gives it, under every
// reading where they apply (async and its rule variants, Algorithm 2 on
// trees, the seeded faults that keep the argument), and their
// counterexamples must replay as concrete runs that violate the claim. A
// deliberately too large independence (SearchOptions::
// unsound_independence_for_tests) must be caught by the same comparison.
// The unit tier checks trees up to 4 edges and graphs up to 3 vertices; the
// `slow` tier (PartialOrderSlow) trees up to 6 edges and graphs up to 4
// vertices, k = 1..3.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "instances.hpp"
#include "mrdfs/checker/execution.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/model/errors.hpp"
#include "mrdfs/model/events.hpp"
#include "mrdfs/properties/mutants.hpp"
#include "mrdfs/properties/registry.hpp"

namespace mrdfs::checker {
namespace {

std::vector<const Property*> all_properties() {
  return properties::properties_of(properties::parse_claims("all"));
}

// Returns "" if `cx` is a run of `model` from genesis on which property p
// fails, else what is wrong with it.
std::string replay_failure(const Model& model, const Property* p, const Counterexample& cx) {
  World w = model.genesis();
  const Property* one[] = {p};
  ExecutionMonitor monitor(model, one, w.data());
  for (std::size_t e = 0; e < cx.events.size(); ++e) {
    if (std::optional<std::string> why = check_event(model, w.data(), cx.events[e]))
      return "event " + std::to_string(e) + " is impossible: " + *why;
    World next = w;
    apply_event(model, next.data(), cx.events[e]);
    monitor.event(w.data(), cx.events[e], next.data());
    w = std::move(next);
  }
  const std::vector<ExecutionVerdict> v = monitor.finish(w.data(), model.is_final(w.data()), cx.events.size());
  return v[0].verdict == Verdict::fails ? "" : "the replayed run does not violate " + std::string(p->id());
}

struct Comparison {
  std::vector<std::string> disagreements;
  std::uint64_t states_without = 0, states_with = 0;
  std::size_t searches = 0, reduced = 0;  // searches, and those the reduction made smaller
};

// Searches `model` with robot symmetry and automorphisms, without and with
// partial-order reduction, and records every verdict that differs and every
// counterexample of the reduced search that does not replay.
void compare(const Model& model, const std::vector<const Property*>& props, const std::string& at, Comparison& out,
             bool unsound = false, std::uint64_t max_states = 0) {
  SearchOptions without, with;
  without.limits.max_states = with.limits.max_states = max_states;
  without.reductions = Reductions{true, true, false};
  with.reductions = Reductions{true, true, true};
  with.unsound_independence_for_tests = unsound;
  const SearchResult a = search(model, props, without), b = search(model, props, with);
  ++out.searches;
  out.states_without += a.summary.states;
  out.states_with += b.summary.states;
  out.reduced += b.summary.states < a.summary.states;
  if (!a.complete || !b.complete) {
    if (max_states == 0 || a.complete != b.complete) out.disagreements.push_back(at + ": incomplete");
    return;
  }
  if (b.summary.states > a.summary.states) out.disagreements.push_back(at + ": more states with the reduction");
  for (std::size_t p = 0; p < props.size(); ++p) {
    const PropertyResult& x = a.properties[p];
    const PropertyResult& y = b.properties[p];
    if (x.verdict != y.verdict) {
      out.disagreements.push_back(at + " " + std::string(props[p]->id()) + ": " +
                                  std::string(verdict_name(x.verdict)) + " without, " +
                                  std::string(verdict_name(y.verdict)) + " with the reduction");
      continue;
    }
    // A lasso (a fault whose runs need not end, searched in full) violates
    // by repeating its loop; the others violate on their events as given.
    // Only where the reduction was used (the count is then not counted): the
    // replay of a full search's counterexample is no question for this test.
    if (y.verdict == Verdict::fails && y.counterexample && !y.counterexample->loop_start &&
        props[p]->quantifier() == Quantifier::universal && b.summary.executions.kind() == Count::Kind::uncounted) {
      const std::string why = replay_failure(model, props[p], *y.counterexample);
      if (!why.empty()) out.disagreements.push_back(at + " " + std::string(props[p]->id()) + ": " + why);
    }
  }
}

// Every rule variant that combines with async, Algorithm 2 on trees too.
std::vector<Rules> async_readings(bool tree) {
  std::vector<Rules> out;
  for (const char* name : {"async", "literal-bounce+async", "no-preference+async", "compact-device+async"}) {
    out.push_back(*parse_variant(name));
    if (tree) out.push_back(*parse_variant(name, Algorithm::tree));
  }
  return out;
}

Comparison compare_sweep(std::size_t edges, std::size_t vertices, std::size_t k3_edges, bool unsound = false) {
  const std::vector<const Property*> props = all_properties();
  Comparison out;
  auto each = [&](const Graph& g) {
    for (const Rules& rules : async_readings(g.is_tree()))
      for (std::size_t k = 1; k <= 3; ++k) {
        if (k == 3 && g.edge_count() > k3_edges) continue;
        const Model model(g, k, rules);
        compare(model, props, test::describe(g, k, rules), out, unsound);
      }
  };
  for (std::size_t e = 1; e <= edges; ++e)
    for (const Graph& g : test::rooted_trees(e)) each(g);
  for (std::size_t n = 3; n <= vertices; ++n)
    for (const Graph& g : test::all_connected_graphs(n))
      if (!g.is_tree()) each(g);
  return out;
}

std::string first(const std::vector<std::string>& v) {
  std::string all;
  for (const std::string& s : v) all += s + "\n";
  return all;
}

TEST(PartialOrder, VerdictsAsWithoutItOnSmallSweepsOfEveryAsyncReading) {
  const Comparison c = compare_sweep(4, 3, 4);
  EXPECT_EQ(c.disagreements.size(), 0u) << first(c.disagreements);
  EXPECT_GT(c.searches, 300u);
  // It pays: most searches with two or more robots are smaller.
  EXPECT_GT(c.reduced, c.searches / 2);
  EXPECT_LT(c.states_with * 2, c.states_without);
}

// The comparison can fail: with every arrival taken to commute with every
// other robot's events (a relation too large), some verdict changes or some
// counterexample is no run.
TEST(PartialOrder, ATooLargeIndependenceIsCaught) {
  const Comparison c = compare_sweep(4, 3, 3, true);
  EXPECT_GT(c.disagreements.size(), 0u);
}

// Every seeded fault of `mrdfs mutants` under async: the reduction is on
// for those whose rules keep its argument (marks only accumulate), and there
// every verdict is as without it, so each mutant is killed where it was; it
// is off for retreat-forgets and never-terminate.
TEST(PartialOrder, EveryMutantUnderAsyncHasTheVerdictsOfTheFullSearch) {
  const std::vector<const Property*> props = all_properties();
  std::vector<Graph> graphs;
  for (std::size_t e = 1; e <= 3; ++e)
    for (Graph& g : test::rooted_trees(e)) graphs.push_back(std::move(g));
  for (Graph& g : test::all_connected_graphs(3))
    if (!g.is_tree()) graphs.push_back(std::move(g));
  for (const properties::Mutant& m : properties::seeded_mutants()) {
    const Rules rules = m.under(*parse_variant("async"));
    Comparison c;
    for (const Graph& g : graphs)
      for (std::size_t k = 1; k <= (g.edge_count() <= 2 ? 3u : 2u); ++k) {
        const Model model(g, k, rules);
        try {
          // A fault whose runs need not end (never-terminate) is cut short
          // at the same place with and without the reduction.
          compare(model, props, m.name + " " + test::describe(g, k, rules), c, false, 200000);
        } catch (const ModelLimit&) {
          // never-terminate: a departure counter passes 255 (searched in full either way)
        }
      }
    EXPECT_EQ(c.disagreements.size(), 0u) << first(c.disagreements);
    const bool allowed = m.mutation != Mutation::retreat_forgets && m.mutation != Mutation::never_terminate;
    if (allowed) {
      EXPECT_GT(c.reduced, 0u) << m.name;
    } else {
      EXPECT_EQ(c.reduced, 0u) << m.name;
    }
  }
}

// The bounds of the issue: trees up to 6 edges, graphs up to 4 vertices,
// k = 1..3, every async reading.
TEST(PartialOrderSlow, VerdictsAsWithoutItOnTheIssuesSweeps) {
  const Comparison c = compare_sweep(6, 4, 6);
  EXPECT_EQ(c.disagreements.size(), 0u) << first(c.disagreements);
  EXPECT_GT(c.searches, 2000u);  // 84 trees x 8 readings x 3, 23 graphs x 4 x 3
  EXPECT_LT(c.states_with * 2, c.states_without);  // 3.0x over every reading (measured: 156,959,701 and 52,469,444 states)
}

}  // namespace
}  // namespace mrdfs::checker
