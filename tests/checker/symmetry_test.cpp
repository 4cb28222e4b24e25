// Robot symmetry against the plain search: identical verdicts, min/max
// exploration times and exact execution counts on every small instance, under
// every rule variant; and the reduction must actually reduce.
#include <gtest/gtest.h>

#include "instances.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/properties/registry.hpp"

namespace mrdfs::checker {
namespace {

struct Totals {
  std::uint64_t plain_states = 0;
  std::uint64_t symmetric_states = 0;
};

void compare(const Graph& g, std::size_t k, const Rules& rules, Totals& totals) {
  Model model(g, k, rules);
  std::vector<const properties::Claim*> claims = properties::parse_claims("all");
  std::vector<const Property*> props = properties::properties_of(claims);
  SearchOptions plain;
  plain.reductions = *parse_reductions("none");
  SearchResult a = search(model, props, plain);
  SearchResult b = search(model, props);
  std::string where = "k=" + std::to_string(k) + " " + rules.variant_name() + " edges:";
  for (const Edge& e : g.edges()) where += " " + std::to_string(e.u) + "-" + std::to_string(e.v);
  ASSERT_TRUE(a.complete && b.complete) << where;
  EXPECT_EQ(to_string(a.summary.executions), to_string(b.summary.executions)) << where;
  EXPECT_EQ(a.summary.min_exploration_time, b.summary.min_exploration_time) << where;
  EXPECT_EQ(a.summary.max_exploration_time, b.summary.max_exploration_time) << where;
  EXPECT_LE(b.summary.states, a.summary.states) << where;
  for (std::size_t p = 0; p < props.size(); ++p) {
    EXPECT_EQ(a.properties[p].verdict, b.properties[p].verdict) << where << " " << claims[p]->id;
    if (a.properties[p].verdict == Verdict::fails && b.properties[p].verdict == Verdict::fails) {
      EXPECT_EQ(a.properties[p].counterexample->time, b.properties[p].counterexample->time) << where;
    }
  }
  totals.plain_states += a.summary.states;
  totals.symmetric_states += b.summary.states;
}

TEST(RobotSymmetry, AllLabelledTreesUpToSixEdges) {
  Totals totals;
  for (std::size_t n = 2; n <= 7; ++n)
    for (const Graph& g : test::all_labelled_trees(n))
      for (std::size_t k = 1; k <= 3; ++k) compare(g, k, Rules{}, totals);
  EXPECT_LT(totals.symmetric_states * 3, totals.plain_states * 2);  // at least a third fewer
}

TEST(RobotSymmetry, RootedTreesUpToEightEdgesFourRobots) {
  Totals totals;
  for (std::size_t e = 7; e <= 8; ++e)
    for (const Graph& g : test::rooted_trees(e))
      for (std::size_t k = 2; k <= 4; ++k) compare(g, k, Rules{}, totals);
}

TEST(RobotSymmetry, AllConnectedGraphsUpToFiveVertices) {
  Totals totals;
  for (std::size_t n = 1; n <= 5; ++n)
    for (const Graph& g : test::all_connected_graphs(n))
      for (std::size_t k = 1; k <= 3; ++k) compare(g, k, Rules{}, totals);
  EXPECT_LT(totals.symmetric_states, totals.plain_states);
}

TEST(RobotSymmetry, EveryRuleVariant) {
  Totals totals;
  for (const char* name : {"literal-bounce", "no-preference", "interleaved", "compact-device"}) {
    Rules rules = *parse_variant(name);
    for (std::size_t e = 1; e <= 6; ++e)
      for (const Graph& g : test::rooted_trees(e))
        for (std::size_t k = 1; k <= 3; ++k) compare(g, k, rules, totals);
    for (std::size_t n = 3; n <= 4; ++n)
      for (const Graph& g : test::all_connected_graphs(n))
        for (std::size_t k = 1; k <= 3; ++k) compare(g, k, rules, totals);
  }
}

}  // namespace
}  // namespace mrdfs::checker
