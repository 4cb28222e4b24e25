// The untimed search (async, crash:f, erase-finished) against independent
// enumerators, and the readings against each other:
//  - the naive async enumerator (naive_async.hpp): plain recursion over every
//    interleaving, where its executions can be enumerated one by one: k = 1
//    on trees up to 5 edges, k = 2 up to 2 edges and the triangle, k = 3 on
//    the single edge (671,178 executions). The count grows like the
//    multinomial of the robots' event counts: 1.6 * 10^11 on the 2-edge trees
//    with k = 3, 5.9 * 10^27 on the 5-edge trees;
//  - a memoised counter independent of the checker (recursion over worlds by
//    their bytes, no reduction, only check_event and apply_event of the
//    model): every rooted tree up to 4 edges with k = 1..3, 5 edges with
//    k = 1..2, every connected graph with 3 vertices and k = 1..3 and with 4
//    vertices and k = 1..2 (the unreduced space of the 5-edge trees with
//    k = 3 has 5.6 million states, too many for a unit of this label);
//  - k = 1: async and sync have the same sets of edge sequences;
//  - crash:0 is the fault-free model;
//  - every reduction gives the same verdicts; the ones that keep counts give
//    the same counts, and partial-order reduction says the count is not counted.
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "instances.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/model/successors.hpp"
#include "mrdfs/properties/registry.hpp"
#include "naive_async.hpp"

namespace mrdfs::checker {
namespace {

std::vector<const Property*> all_properties() {
  return properties::properties_of(properties::parse_claims("all"));
}

Rules reading(const char* name) { return *parse_variant(name); }

bool model_is_async(const char* name) { return reading(name).async; }

SearchResult run(const Model& model, const std::vector<const Property*>& props, Reductions reductions) {
  SearchOptions o;
  o.reductions = reductions;
  return search(model, props, o);
}

// The number of executions from `w` by memoised recursion over worlds.
boost::multiprecision::cpp_int count_from(const Model& model, const World& w,
                                          std::map<World, boost::multiprecision::cpp_int>& memo) {
  auto it = memo.find(w);
  if (it != memo.end()) return it->second;
  boost::multiprecision::cpp_int total = 0;
  bool any = false;
  const WorldLayout& L = model.layout();
  for (std::size_t i = 0; i < model.robots(); ++i) {
    const RobotId r = static_cast<RobotId>(i);
    std::vector<Event> candidates{Event{EventKind::arrive, r, kNoPort, 0}, Event{EventKind::crash, r, kNoPort, 0},
                                  Event{EventKind::choose, r, kNoPort, 0}};
    for (Port p = 0; p < model.graph().degree(L.vertex(w.data(), i)); ++p)
      candidates.push_back(Event{EventKind::choose, r, p, 0});
    for (const Event& e : candidates) {
      if (check_event(model, w.data(), e)) continue;
      World next = w;
      apply_event(model, next.data(), e);
      total += count_from(model, next, memo);
      any = true;
    }
  }
  if (!any) total = 1;
  memo.emplace(w, total);
  return total;
}

std::string memoised_count(const Model& model) {
  std::map<World, boost::multiprecision::cpp_int> memo;
  return count_from(model, model.genesis(), memo).str();
}

// Compares the search with and without each reduction against `verdicts`
// and `executions` (decimal).
void compare_search(const Model& model, const std::vector<const Property*>& props,
                    const std::vector<Verdict>& verdicts, const std::string& executions, const std::string& where) {
  for (Reductions red : {Reductions{false, false, false}, Reductions{true, false, false}, Reductions{true, true, false},
                         Reductions{true, true, true}}) {
    SearchResult r = run(model, props, red);
    const std::string at = where + " reductions " + red.names();
    ASSERT_TRUE(r.complete) << at;
    if (red.partial_order && model.rules().async && model.rules().erase_finished == 0 &&
        r.summary.executions.kind() == Count::Kind::uncounted) {
      // The reduction explored fewer interleavings: no count, said so.
    } else {
      EXPECT_EQ(to_string(r.summary.executions), executions) << at;
    }
    for (std::size_t p = 0; p < props.size(); ++p)
      EXPECT_EQ(r.properties[p].verdict, verdicts[p]) << at << " " << props[p]->id();
  }
}

TEST(AsyncNaive, EveryInterleavingOfSmallInstances) {
  const std::vector<const Property*> props = all_properties();
  for (std::size_t e = 1; e <= 5; ++e)
    for (const Graph& g : test::rooted_trees(e))
      for (std::size_t k = 1; k <= (e == 1 ? 3u : e == 2 ? 2u : 1u); ++k)
        for (const char* name : {"async", "async+crash:1"}) {
          Rules rules = reading(name);
          if (rules.crash >= k) continue;
          if (k == 3 && rules.crash > 0) continue;  // 10^7 executions and more
          Model model(g, k, rules);
          const bool collect = k < 3;
          test::NaiveAsyncResult naive = test::NaiveAsyncEnumerator(model, props, collect).run();
          ASSERT_FALSE(naive.too_long);
          if (collect) {
            EXPECT_EQ(naive.sequences.size(), static_cast<std::size_t>(naive.executions));
          }
          compare_search(model, props, naive.verdicts, to_string(naive.executions), test::describe(g, k, rules));
        }
  Model triangle(Graph::from_edges(3, {{0, 1}, {0, 2}, {1, 2}}), 2, reading("async"));
  test::NaiveAsyncResult naive = test::NaiveAsyncEnumerator(triangle, props).run();
  compare_search(triangle, props, naive.verdicts, to_string(naive.executions), "triangle k=2 async");
}

// The bounds, where one-by-one enumeration cannot go: counts by an
// independent memoised recursion, verdicts against each reduction.
TEST(AsyncNaive, MemoisedCountsOnTreesUpToFiveEdgesAndGraphsUpToFourVertices) {
  const std::vector<const Property*> props = all_properties();
  std::vector<std::pair<Graph, std::size_t>> instances;  // graph, largest k
  for (std::size_t e = 1; e <= 5; ++e)
    for (Graph& g : test::rooted_trees(e)) instances.emplace_back(std::move(g), e <= 4 ? 3 : 2);
  for (std::size_t n = 3; n <= 4; ++n)
    for (Graph& g : test::all_connected_graphs(n))
      if (!g.is_tree()) instances.emplace_back(std::move(g), n == 3 ? 3 : 2);
  for (const auto& [g, largest] : instances)
    for (std::size_t k = 1; k <= largest; ++k) {
      Model model(g, k, reading("async"));
      const std::string where = test::describe(g, k, model.rules());
      SearchResult plain = run(model, props, Reductions{false, false, false});
      ASSERT_TRUE(plain.complete) << where;
      EXPECT_EQ(to_string(plain.summary.executions), memoised_count(model)) << where;
      std::vector<Verdict> verdicts;
      for (const PropertyResult& pr : plain.properties) verdicts.push_back(pr.verdict);
      compare_search(model, props, verdicts, to_string(plain.summary.executions), where);
    }
}

// k = 1: one robot alone; async and sync traverse the same edge sequences.
TEST(AsyncReadings, OneRobotAsyncEqualsSync) {
  for (std::size_t e = 1; e <= 5; ++e)
    for (const Graph& g : test::rooted_trees(e)) {
      Model async(g, 1, reading("async"));
      test::NaiveAsyncResult a = test::NaiveAsyncEnumerator(async, {}, true).run();
      // The synchronous edge sequences, by recursion over the step enumerator.
      Model sync(g, 1);
      std::set<std::vector<std::pair<Vertex, Vertex>>> s;
      std::vector<std::pair<Vertex, Vertex>> path;
      SuccessorEnumerator steps(sync);
      std::function<void(const World&)> walk = [&](const World& w) {
        if (sync.is_final(w.data())) {
          s.insert(path);
          return;
        }
        std::vector<World> next;
        steps.for_each(w.data(), [&](std::span<const Port>, std::span<const std::uint8_t> succ) {
          next.emplace_back(succ.begin(), succ.end());
        });
        for (const World& n : next) {
          const WorldLayout& L = sync.layout();
          const bool moved = L.phase(w.data()) == Phase::running;
          if (moved) path.push_back({L.vertex(w.data(), 0), L.vertex(n.data(), 0)});
          walk(n);
          if (moved) path.pop_back();
        }
      };
      walk(sync.genesis());
      EXPECT_EQ(a.edge_sequences, s) << "e=" << e;
      EXPECT_FALSE(s.empty());
    }
}

// crash:0 lets no robot crash: the fault-free model, sync and async.
TEST(AsyncReadings, CrashZeroIsFaultFree) {
  const std::vector<const Property*> props = all_properties();
  for (std::size_t e = 1; e <= 5; ++e)
    for (const Graph& g : test::rooted_trees(e))
      for (std::size_t k = 1; k <= 3; ++k)
        for (const char* base : {"canonical", "async"}) {
          Rules plain = reading(base);
          Rules zero = plain;
          zero.crash = 0;
          EXPECT_EQ(reading(base == std::string("canonical") ? "crash:0" : "async+crash:0"), plain);
          SearchResult a = run(Model(g, k, plain), props, Reductions{});
          SearchResult b = run(Model(g, k, zero), props, Reductions{});
          EXPECT_EQ(to_string(a.summary.executions), to_string(b.summary.executions));
          for (std::size_t p = 0; p < props.size(); ++p) EXPECT_EQ(a.properties[p].verdict, b.properties[p].verdict);
        }
}

// Erasures make cycles.
//  - Async, on the path 0-1-2 with one robot: when the robot is back at 1 and
//    ready, the adversary clears the finished mark of 1's edge to 2, and the
//    robot goes 1 -> 2 -> 1 again. With one erasure it does so once and then
//    terminates; with no limit it may do so for ever.
//  - Synchronous, the same path terminates whatever the adversary does: a
//    robot chooses in the step it arrives, and by the time a mark can be
//    cleared it has left the vertex for good. At a root with two leaves it
//    does not: while the robot is away at one leaf the adversary clears the
//    other leaf's mark, and the robot alternates between them for ever.
// The loop of the lasso is a real cycle of worlds because the model keeps
// the departure counters of a vertex shifted to a minimum of 0 under
// erase-finished:inf (step.cpp, shift_departures).
TEST(AsyncReadings, ErasureGivesALasso) {
  const Property* termination = &properties::find_claim("termination")->property();
  const Property* prediction = &properties::find_claim("erasure-nontermination")->property();
  const Property* props[] = {termination, prediction};
  const Graph cherry = Graph::from_edges(3, {{0, 1}, {0, 2}});
  struct Case {
    const char* reading;
    Graph graph;
    bool forever;
  };
  const Case cases[] = {
      {"async+erase-finished:1", test::path(2), false},  {"async+erase-finished:inf", test::path(2), true},
      {"erase-finished:inf", test::path(2), false},      {"erase-finished:1", cherry, false},
      {"erase-finished:inf", cherry, true},
  };
  for (const Case& c : cases) {
    const std::string name = std::string(c.reading) + (c.graph.edge_count() == 2 && c.graph.degree(0) == 2 ? " cherry" : " path");
    for (Reductions red : {Reductions{false, false, false}, Reductions{}}) {
      SearchOptions options;
      options.reductions = red;
      SearchResult r = search(Model(c.graph, 1, reading(c.reading)), props, options);
      const std::string at = name + " reductions " + red.names();
      ASSERT_TRUE(r.complete) << at << " " << r.stopped_by;
      EXPECT_EQ(r.summary.nonterminating, c.forever) << at;
      EXPECT_EQ(r.properties[0].verdict, c.forever ? Verdict::fails : Verdict::holds) << at;
      EXPECT_EQ(r.properties[1].verdict, c.forever ? Verdict::holds : Verdict::fails) << at;
      EXPECT_EQ(r.summary.executions.kind(), c.forever ? Count::Kind::infinite : Count::Kind::finite) << at;
      if (!c.forever) continue;
      ASSERT_TRUE(r.properties[0].counterexample) << at;
      const Counterexample& cx = *r.properties[0].counterexample;
      ASSERT_TRUE(cx.loop_start) << at;
      const std::size_t length = model_is_async(c.reading) ? cx.events.size() : cx.joint_moves.size();
      EXPECT_LT(*cx.loop_start, length) << at;
    }
  }
}

// Replays a lasso's events from genesis: every event must be possible where
// it happens, the loop must return to the world where it started, and every
// robot live there must act in it (SEMANTICS.md: a run where a robot is never
// scheduled again is not an execution). Returns "" or what was wrong.
std::string unfair_or_broken(const Model& model, const Counterexample& cx) {
  if (!cx.loop_start) return "not a lasso";
  World w = model.genesis();
  World start;
  std::set<std::size_t> acting;
  for (std::size_t e = 0; e < cx.events.size(); ++e) {
    if (e == *cx.loop_start) start = w;
    if (std::optional<std::string> why = check_event(model, w.data(), cx.events[e]))
      return "event " + std::to_string(e) + " is impossible: " + *why;
    if (e >= *cx.loop_start && cx.events[e].kind != EventKind::erase) acting.insert(cx.events[e].robot);
    apply_event(model, w.data(), cx.events[e]);
  }
  if (w != start) return "the loop does not return to the world where it started";
  for (std::size_t i = 0; i < model.robots(); ++i)
    if (model.live(start.data(), i) && !acting.contains(i))
      return "robot " + std::to_string(i) + " is live in the loop but never acts";
  return "";
}

// Issue 20, defect 8: under robot symmetry the lasso's fairness was judged by
// the robots' positions in the representatives, which are no robots of the
// concrete run: path:n=1 with k = 2 printed a loop in which robot 1 stayed
// ready at the root for ever. Every printed lasso is checked on the concrete
// run, under every combination of reductions.
TEST(AsyncReadings, EveryLassoIsAFairRunOfTheSemantics) {
  const Property* termination = &properties::find_claim("termination")->property();
  const Property* prediction = &properties::find_claim("erasure-nontermination")->property();
  const Property* props[] = {termination, prediction};
  std::vector<std::pair<Graph, std::size_t>> instances;
  for (std::size_t e = 1; e <= 3; ++e) instances.emplace_back(test::path(e), 2);
  instances.emplace_back(test::path(1), 3);
  for (const auto& [g, k] : instances)
    for (const char* name : {"async+erase-finished:inf", "async+erase-finished:inf+no-preference"})
      for (Reductions red : {Reductions{false, false, false}, Reductions{true, false, false},
                             Reductions{false, true, false}, Reductions{}}) {
        const Model model(g, k, reading(name));
        SearchOptions options;
        options.reductions = red;
        const SearchResult r = search(model, props, options);
        const std::string at = test::describe(g, k, model.rules()) + " reductions " + red.names();
        ASSERT_TRUE(r.complete) << at << " " << r.stopped_by;
        ASSERT_EQ(r.properties[0].verdict, Verdict::fails) << at;
        ASSERT_EQ(r.properties[1].verdict, Verdict::holds) << at;
        for (const PropertyResult& pr : r.properties) {
          ASSERT_TRUE(pr.counterexample) << at;
          EXPECT_EQ(unfair_or_broken(model, *pr.counterexample), "") << at;
        }
      }
}

// Counts the transitions of the whole reachable space of `model` (every
// world, no reduction) that do not raise the progress measure (events.hpp).
std::size_t transitions_not_raising_progress(const Model& model, std::size_t* transitions = nullptr) {
  std::set<World> seen{model.genesis()};
  std::vector<World> todo{model.genesis()};
  std::size_t bad = 0, all = 0;
  auto visit = [&](const World& from, std::span<const std::uint8_t> to) {
    ++all;
    if (progress(model, to.data()) <= progress(model, from.data())) ++bad;
    World w(to.begin(), to.end());
    if (seen.insert(w).second) todo.push_back(std::move(w));
  };
  std::unique_ptr<EventEnumerator> events;
  std::unique_ptr<SuccessorEnumerator> steps;
  if (model.rules().async)
    events = std::make_unique<EventEnumerator>(model);
  else
    steps = std::make_unique<SuccessorEnumerator>(model);
  while (!todo.empty()) {
    const World w = std::move(todo.back());
    todo.pop_back();
    if (model.rules().async)
      events->for_each(w.data(), [&](const Event&, std::span<const std::uint8_t> to) { visit(w, to); });
    else
      steps->for_each(w.data(), [&](std::span<const Port>, std::span<const std::uint8_t> to) { visit(w, to); });
  }
  if (transitions) *transitions = all;
  return bad;
}

// The progress measure (events.hpp, docs/checker.md) rises on every
// transition of every reachable world, with no reduction: under async, its
// crashes and finite erasures, the synchronous erase-finished:m, and the rule
// variants with Algorithm 1 and Algorithm 2. Under literal-bounce a bounce
// makes the robot look as if it explored from the far end, and the measure
// may fall: the layered search detects it and searches with the stored search.
TEST(Progress, EveryTransitionRaisesTheMeasure) {
  struct Case {
    const char* reading;
    std::size_t edges, vertices, robots;  // trees up to `edges` edges, graphs up to `vertices` vertices, k <= robots (2 beyond 3 edges)
  };
  const Case cases[] = {{"async", 4, 4, 3},
                        {"async+crash:1", 4, 4, 3},
                        {"async+no-preference", 3, 4, 3},
                        {"async+compact-device", 3, 4, 3},
                        {"async+erase-finished:1", 3, 3, 2},
                        {"async+crash:1+erase-finished:1", 2, 3, 2},
                        {"erase-finished:1", 4, 4, 3},
                        {"erase-finished:2", 4, 4, 2}};
  for (const Case& c : cases)
    for (const Algorithm algorithm : {Algorithm::graph, Algorithm::tree}) {
      Rules rules = reading(c.reading);
      rules.algorithm = algorithm;
      std::vector<Graph> graphs;
      for (std::size_t e = 1; e <= c.edges; ++e)
        for (Graph& g : test::rooted_trees(e)) graphs.push_back(std::move(g));
      if (algorithm == Algorithm::graph && !rules.compact_device)
        for (std::size_t n = 3; n <= c.vertices; ++n)
          for (Graph& g : test::all_connected_graphs(n))
            if (!g.is_tree()) graphs.push_back(std::move(g));
      if (algorithm == Algorithm::tree && rules.compact_device) continue;
      std::size_t transitions = 0;
      for (const Graph& g : graphs)
        for (std::size_t k = 1 + rules.crash; k <= (g.edge_count() <= 3 ? c.robots : 2); ++k) {
          std::size_t all = 0;
          EXPECT_EQ(transitions_not_raising_progress(Model(g, k, rules), &all), 0u)
              << test::describe(g, k, rules) << (algorithm == Algorithm::tree ? " algorithm 2" : "");
          transitions += all;
        }
      EXPECT_GT(transitions, 1000u) << c.reading;
    }
  std::size_t all = 0;
  EXPECT_GT(transitions_not_raising_progress(Model(Graph::from_edges(3, {{0, 1}, {0, 2}, {1, 2}}), 2, reading("async+literal-bounce")), &all), 0u);
  EXPECT_GT(transitions_not_raising_progress(Model(test::path(2), 1, reading("async+erase-finished:inf")), &all), 0u);
}

// What the two engines must agree on for one instance: completeness, states,
// counts, times, lassos, verdicts and which claims have a counterexample.
std::string disagreement(const SearchResult& layered, const SearchResult& stored, bool states) {
  std::ostringstream out;
  if (layered.complete != stored.complete) out << " complete";
  if (states && layered.summary.states != stored.summary.states)
    out << " states " << layered.summary.states << " vs " << stored.summary.states;
  if (to_string(layered.summary.executions) != to_string(stored.summary.executions))
    out << " executions " << to_string(layered.summary.executions) << " vs " << to_string(stored.summary.executions);
  if (states && layered.summary.final_states != stored.summary.final_states) out << " final states";
  if (layered.summary.min_exploration_time != stored.summary.min_exploration_time ||
      layered.summary.max_exploration_time != stored.summary.max_exploration_time)
    out << " exploration times";
  if (layered.summary.nonterminating != stored.summary.nonterminating) out << " nonterminating";
  for (std::size_t p = 0; p < layered.properties.size(); ++p) {
    const PropertyResult &a = layered.properties[p], &b = stored.properties[p];
    if (a.verdict != b.verdict)
      out << " property " << p << ": " << verdict_name(a.verdict) << " vs " << verdict_name(b.verdict);
    if (a.counterexample.has_value() != b.counterexample.has_value()) out << " property " << p << ": counterexample";
  }
  return out.str();
}

// Issue 21, item 1: the layered search (keyed by the progress measure) and
// the stored search give the same result on whole small sweeps of every
// acyclic reading: trees up to 5 edges (4 with k = 3), every connected graph
// up to 4 vertices, k = 1..3; the same states and exact counts with robot
// symmetry and automorphisms, the same verdicts with partial-order reduction
// too. No transition fails to raise the measure there, so the layered search
// never falls back (SearchResult::stored).
TEST(LayeredSearch, AgreesWithTheStoredSearchOnWholeSweeps) {
  const std::vector<const Property*> props = all_properties();
  std::vector<Graph> graphs;
  for (std::size_t e = 1; e <= 5; ++e)
    for (Graph& g : test::rooted_trees(e)) graphs.push_back(std::move(g));
  for (std::size_t n = 3; n <= 4; ++n)
    for (Graph& g : test::all_connected_graphs(n))
      if (!g.is_tree()) graphs.push_back(std::move(g));
  std::size_t searches = 0, states = 0;
  for (const char* name : {"async", "async+crash:1", "erase-finished:1", "erase-finished:2", "async+erase-finished:1"})
    for (const Graph& g : graphs)
      for (std::size_t k = 1; k <= 3; ++k) {
        const Rules rules = reading(name);
        if (rules.crash >= k) continue;
        // Keep the unit's time down where the spaces grow fastest.
        if (k == 3 && g.edge_count() > (rules.async ? (rules.crash || rules.erase_finished ? 3u : 4u) : 5u)) continue;
        if (rules.async && rules.erase_finished && g.edge_count() > 4) continue;
        const Model model(g, k, rules);
        const std::string at = test::describe(g, k, rules);
        for (Reductions red : {Reductions{true, true, false}, Reductions{}}) {
          SearchOptions layered_options;
          layered_options.reductions = red;
          SearchOptions stored_options;
          stored_options.reductions = Reductions{true, true, false};
          stored_options.stored = true;
          const SearchResult layered = search(model, props, layered_options);
          const SearchResult stored = search(model, props, stored_options);
          ASSERT_TRUE(layered.complete && stored.complete) << at;
          EXPECT_FALSE(layered.stored) << at;
          EXPECT_TRUE(stored.stored) << at;
          const bool counted = layered.summary.executions.kind() != Count::Kind::uncounted;
          if (counted) {
            EXPECT_EQ(disagreement(layered, stored, true), "") << at << " reductions " << red.names();
          } else {
            // Partial-order reduction: fewer states and no count, the same verdicts.
            SearchResult uncounted = stored;
            uncounted.summary.executions = Count::uncounted();
            EXPECT_LE(layered.summary.states, stored.summary.states) << at;
            EXPECT_EQ(disagreement(layered, uncounted, false), "") << at << " reductions " << red.names();
          }
          ++searches;
          if (red.partial_order) states += stored.summary.states;
        }
      }
  EXPECT_GT(searches, 1000u);
  EXPECT_GT(states, 100000u);
}

// Issue 20, defect 13: under erase-finished:inf a departure counter that the
// shift cannot bring down passes 255 on the cherry (a root with two leaves)
// with one robot. The search used to report 0 states and "unknown" for every
// claim there; it keeps the states explored, and the fair lasso found among
// them decides termination (fails) and erasure-nontermination (holds),
// although the search is incomplete. The count is "infinite", never 0.
TEST(AsyncReadings, ADepartureCounterLimitKeepsItsStatesAndItsLasso) {
  const Property* termination = &properties::find_claim("termination")->property();
  const Property* prediction = &properties::find_claim("erasure-nontermination")->property();
  const Property* props[] = {termination, prediction};
  const Model model(Graph::from_edges(3, {{0, 1}, {0, 2}}), 1, reading("async+erase-finished:inf"));
  for (Reductions red : {Reductions{false, false, false}, Reductions{}}) {
    SearchOptions options;
    options.reductions = red;
    const SearchResult r = search(model, props, options);
    const std::string at = "reductions " + red.names();
    EXPECT_FALSE(r.complete) << at;
    EXPECT_EQ(r.stopped_by.rfind("model-limit: departure counter", 0), 0u) << at << " " << r.stopped_by;
    EXPECT_GT(r.summary.states, 10000u) << at;
    EXPECT_TRUE(r.summary.nonterminating) << at;
    EXPECT_EQ(r.summary.executions.kind(), Count::Kind::infinite) << at;
    ASSERT_EQ(r.properties[0].verdict, Verdict::fails) << at;
    ASSERT_EQ(r.properties[1].verdict, Verdict::holds) << at;
    for (const PropertyResult& pr : r.properties) {
      ASSERT_TRUE(pr.counterexample) << at;
      EXPECT_EQ(unfair_or_broken(model, *pr.counterexample), "") << at;
    }
  }
  // A claim whose witness is no lasso stays undecided there.
  const Property* success = &properties::find_claim("success")->property();
  const Property* one[] = {success};
  EXPECT_EQ(search(model, one, SearchOptions{}).properties[0].verdict, Verdict::unknown);
}

// Issue 20, defect 13: docs/checker.md said that partial-order reduction is
// never used under crashes, while the code used it once the crash budget was
// spent, where it saved no state and only lost the count. It is off under
// crash:f: the same states and the exact count with or without it asked for.
TEST(LayeredSearch, NoPartialOrderReductionUnderCrashes) {
  const std::vector<const Property*> props = all_properties();
  const Graph spider = Graph::from_edges(5, {{0, 1}, {1, 2}, {0, 3}, {3, 4}});
  for (const char* name : {"async+crash:1", "async+crash:2"}) {
    const Model model(spider, 3, reading(name));
    SearchOptions with, without;
    without.reductions.partial_order = false;
    const SearchResult a = search(model, props, with), b = search(model, props, without);
    ASSERT_TRUE(a.complete && b.complete) << name;
    EXPECT_EQ(a.summary.states, b.summary.states) << name;
    EXPECT_EQ(a.summary.executions.kind(), Count::Kind::finite) << name;
    EXPECT_EQ(to_string(a.summary.executions), to_string(b.summary.executions)) << name;
    for (std::size_t p = 0; p < props.size(); ++p) EXPECT_EQ(a.properties[p].verdict, b.properties[p].verdict);
  }
  // Without crashes it still pays.
  const Model plain(spider, 3, reading("async"));
  SearchOptions without;
  without.reductions.partial_order = false;
  EXPECT_LT(search(plain, props, SearchOptions{}).summary.states, search(plain, props, without).summary.states);
}

}  // namespace
}  // namespace mrdfs::checker
