// The checker against the naive enumerator (naive.hpp): the same execution
// counts, min/max exploration times, verdicts and shortest violation times,
// with and without robot symmetry, on every small instance.
#include <gtest/gtest.h>

#include <chrono>

#include "instances.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/properties/registry.hpp"
#include "naive.hpp"

namespace mrdfs::checker {
namespace {

// Compares checker and naive on one instance; returns the executions.
Uint128 compare(const Graph& g, std::size_t k, const Rules& rules) {
  Model model(g, k, rules);
  std::vector<const properties::Claim*> claims = properties::parse_claims("all");
  std::vector<const Property*> props = properties::properties_of(claims);
  test::NaiveResult naive = test::NaiveEnumerator(model, props).run();
  EXPECT_EQ(naive.distinct_sequences, static_cast<std::size_t>(naive.executions)) << test::describe(g, k, rules);
  for (bool symmetry : {false, true}) {
    SearchOptions o;
    o.reductions.robot_symmetry = symmetry;
    SearchResult r = search(model, props, o);
    const std::string where = test::describe(g, k, rules) + (symmetry ? " robot-symmetry" : " none");
    EXPECT_TRUE(r.complete) << where;
    EXPECT_EQ(to_string(r.summary.executions), to_string(naive.executions)) << where;
    EXPECT_EQ(r.summary.min_exploration_time, naive.min_exploration_time) << where;
    EXPECT_EQ(r.summary.max_exploration_time, naive.max_exploration_time) << where;
    for (std::size_t p = 0; p < props.size(); ++p) {
      EXPECT_EQ(r.properties[p].verdict, naive.verdicts[p]) << where << " " << claims[p]->id;
      if (r.properties[p].verdict == Verdict::fails && naive.verdicts[p] == Verdict::fails) {
        EXPECT_EQ(r.properties[p].counterexample->time, naive.first_violation[p]) << where << " " << claims[p]->id;
      }
    }
  }
  return naive.executions;
}

TEST(NaiveAgreement, LabelledTreesUpToFiveEdges) {
  for (std::size_t n = 2; n <= 6; ++n)
    for (const Graph& g : test::all_labelled_trees(n))
      for (std::size_t k = 1; k <= 3; ++k) compare(g, k, Rules{});
}

TEST(NaiveAgreement, RootedTreesUpToSixEdges) {
  for (std::size_t e = 1; e <= 6; ++e)
    for (const Graph& g : test::rooted_trees(e))
      for (std::size_t k = 1; k <= 3; ++k) compare(g, k, Rules{});
}

TEST(NaiveAgreement, ConnectedGraphsUpToFourVertices) {
  std::size_t count = 0;
  for (std::size_t n = 1; n <= 4; ++n)
    for (const Graph& g : test::all_connected_graphs(n)) {
      ++count;
      for (std::size_t k = 1; k <= 3; ++k) compare(g, k, Rules{});
    }
  EXPECT_EQ(count, 1u + 1u + 4u + 38u);  // connected labelled graphs on 1..4 vertices
}

// The rule variants change the executions; the two searches must still agree.
TEST(NaiveAgreement, RuleVariantsOnSmallInstances) {
  std::vector<Rules> variants;
  for (const char* name : {"literal-bounce", "no-preference", "interleaved", "compact-device"})
    variants.push_back(*parse_variant(name));
  for (const Rules& rules : variants) {
    for (std::size_t e = 1; e <= 4; ++e)
      for (const Graph& g : test::rooted_trees(e))
        for (std::size_t k = 1; k <= 3; ++k) compare(g, k, rules);
    for (std::size_t n = 3; n <= 4; ++n)
      for (const Graph& g : test::all_connected_graphs(n))
        for (std::size_t k = 1; k <= 2; ++k) compare(g, k, rules);
  }
}

// Hand-checked counts that pin the naive enumerator itself.
TEST(NaiveAgreement, NaiveCountsByHand) {
  EXPECT_EQ(compare(test::tree_from_parents({0, 0}), 1, Rules{}), Uint128{2});
  EXPECT_EQ(compare(test::tree_from_parents({0, 0, 0}), 3, Rules{}), Uint128{6});
  EXPECT_EQ(compare(test::path(3), 3, Rules{}), Uint128{1});
}

// The smallest instance on which Lemma 2 fails (tests/properties): K4 with a
// pendant edge at the root; the naive enumerator must find the same verdicts.
TEST(NaiveAgreement, Lemma2CounterexampleInstance) {
  Graph g = Graph::from_edges(5, {{0, 1}, {0, 2}, {0, 3}, {0, 4}, {1, 2}, {1, 3}, {2, 3}});
  EXPECT_EQ(compare(g, 2, Rules{}), Uint128{120});
  Graph diamond = Graph::from_edges(4, {{0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}});
  compare(diamond, 4, Rules{});
}

// SEMANTICS.md, "Algorithm 2 (trees)": on every tree Algorithm 1 and
// Algorithm 2 produce the same set of executions (a claim to check).
TEST(NaiveAgreement, AlgorithmsOneAndTwoHaveTheSameExecutionsOnTrees) {
  Rules tree_rules;
  tree_rules.algorithm = Algorithm::tree;
  for (std::size_t e = 1; e <= 5; ++e)
    for (const Graph& g : test::rooted_trees(e))
      for (std::size_t k = 1; k <= 3; ++k) {
        test::NaiveResult one = test::NaiveEnumerator(Model(g, k), {}).run();
        test::NaiveResult two = test::NaiveEnumerator(Model(g, k, tree_rules), {}).run();
        EXPECT_EQ(one.sequences, two.sequences) << "e=" << e << " k=" << k;
        SearchResult checked = search(Model(g, k, tree_rules), {});
        EXPECT_EQ(to_string(checked.summary.executions), to_string(one.executions));
      }
}

// SEMANTICS.md, `compact-device`: must be execution-equivalent to canonical.
TEST(NaiveAgreement, CompactDeviceHasTheCanonicalExecutions) {
  Rules compact = *parse_variant("compact-device");
  std::vector<Graph> graphs;
  for (std::size_t e = 1; e <= 5; ++e)
    for (Graph& g : test::rooted_trees(e)) graphs.push_back(std::move(g));
  for (std::size_t n = 3; n <= 4; ++n)
    for (Graph& g : test::all_connected_graphs(n)) graphs.push_back(std::move(g));
  for (const Graph& g : graphs)
    for (std::size_t k = 1; k <= 3; ++k) {
      test::NaiveResult canonical = test::NaiveEnumerator(Model(g, k), {}).run();
      test::NaiveResult reduced = test::NaiveEnumerator(Model(g, k, compact), {}).run();
      EXPECT_EQ(canonical.sequences, reduced.sequences) << "e=" << g.edge_count() << " k=" << k;
    }
}

}  // namespace
}  // namespace mrdfs::checker
