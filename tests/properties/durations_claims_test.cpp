// The time claims under durations:D (issue 25): each read literally (its own
// id) and scaled by D (id "-scaled"). Pinned here: the smallest instance where
// asynchrony costs more than the slowdown (Theorem 3 times D fails on the root
// with two leaves), what still holds (Theorem 1 times D, Lemma 1, the sync-in-
// async embedding), and the tightness table's measure of the slowdown.
#include <gtest/gtest.h>

#include "../checker/instances.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/properties/registry.hpp"
#include "mrdfs/properties/tightness.hpp"

namespace mrdfs::properties {
namespace {

using checker::Verdict;

checker::PropertyResult check(std::string_view id, const Graph& g, std::size_t k, Rules rules) {
  const Claim* c = find_claim(id);
  EXPECT_NE(c, nullptr) << id;
  std::vector<const checker::Property*> props{&c->property()};
  checker::SearchResult r = checker::search(Model(g, k, rules), props);
  EXPECT_TRUE(r.complete) << id;
  return r.properties[0];
}

Rules durations(std::uint8_t d) {
  Rules r;
  r.durations = d;
  return r;
}

Graph cherry() { return test::tree_from_parents({0, 0}); }

TEST(DurationsClaims, Theorem3TimesDFailsOnTheRootWithTwoLeaves) {
  // Robot 0 takes a leaf in 1 and comes back in 2 (t = 3) while robot 1 is
  // still on its way back from the other leaf (2 + 2): robot 0 goes there too,
  // 2 + 2 more: t_c = 7 > D (e + r) = 6. Synchronously t_c = 2.
  const checker::PropertyResult r = check("theorem3-scaled", cherry(), 2, durations(2));
  ASSERT_EQ(r.verdict, Verdict::fails);
  EXPECT_EQ(r.counterexample->time, 7u);
  EXPECT_NE(r.counterexample->explanation.find("t_c = 7 > 2 * e + r = 6/1"), std::string::npos)
      << r.counterexample->explanation;
  EXPECT_EQ(check("lemma4-scaled", cherry(), 2, durations(2)).verdict, Verdict::fails);
  // No smaller tree fails: the single edge, k = 2 (out and back, each robot alone).
  EXPECT_EQ(check("theorem3-scaled", test::path(1), 2, durations(2)).verdict, Verdict::holds);
  EXPECT_EQ(check("theorem3-scaled", test::path(2), 2, durations(3)).verdict, Verdict::holds);
  // Theorem 2's min(2e, ...) times D still holds there: 7 <= 2 * 4.
  EXPECT_EQ(check("theorem2-scaled", cherry(), 2, durations(2)).verdict, Verdict::holds);
}

TEST(DurationsClaims, TheLiteralBoundsFailAtOnceAndTheorem1TimesDHolds) {
  EXPECT_EQ(check("theorem1", test::path(1), 1, durations(2)).verdict, Verdict::fails);
  EXPECT_EQ(check("lemma2", test::path(1), 2, durations(2)).verdict, Verdict::fails);
  // Every robot traverses each edge at most once each way (Lemma 1) and never
  // waits, so t_c <= 2eD: on every tree up to 4 edges and graph up to 4 vertices.
  std::vector<Graph> graphs;
  for (std::size_t e = 1; e <= 4; ++e)
    for (Graph& g : test::rooted_trees(e)) graphs.push_back(std::move(g));
  for (Graph& g : test::all_connected_graphs(4))
    if (!g.is_tree()) graphs.push_back(std::move(g));
  for (const Graph& g : graphs)
    for (std::size_t k = 1; k <= 2; ++k) {
      const Rules d = durations(k == 1 ? 3 : 2);
      EXPECT_EQ(check("theorem1-scaled", g, k, d).verdict, Verdict::holds) << test::describe(g, k, d);
      EXPECT_EQ(check("lemma1", g, k, d).verdict, Verdict::holds) << test::describe(g, k, d);
      EXPECT_EQ(check("success", g, k, d).verdict, Verdict::holds) << test::describe(g, k, d);
      EXPECT_EQ(check("sync-in-async", g, k, d).verdict, Verdict::holds) << test::describe(g, k, d);
    }
}

TEST(DurationsClaims, ScaledClaimsApplyOnlyUnderDurations) {
  for (const char* id : {"theorem1-scaled", "lemma2-scaled", "theorem3-scaled", "remark3-scaled"}) {
    const checker::PropertyResult r = check(id, test::path(1), 2, Rules{});
    EXPECT_EQ(r.verdict, Verdict::not_applicable) << id;
    EXPECT_NE(r.not_applicable_reason.find("the scaled reading multiplies"), std::string::npos) << id;
  }
  Rules async;
  async.async = true;
  EXPECT_EQ(check("theorem1-scaled", test::path(1), 1, async).verdict, Verdict::not_applicable);
}

TEST(DurationsClaims, TheSyncMeasureIsTheSynchronousWorstTime) {
  EXPECT_EQ(tightness_measures().size(), 4u);
  const std::vector<Rules> variants{Rules{}, durations(2)};
  const std::vector<checker::TightnessMeasure> measures = tightness_measures(variants);
  ASSERT_EQ(measures.size(), 5u);
  ASSERT_EQ(measures[4].name, "sync");
  EXPECT_FALSE(measures[4].reference(Model(cherry(), 2)));
  const std::optional<Rational> sync = measures[4].reference(Model(cherry(), 2, durations(2)));
  ASSERT_TRUE(sync);
  EXPECT_EQ(sync->p, 2u);
  EXPECT_EQ(sync->q, 1u);
}

}  // namespace
}  // namespace mrdfs::properties
