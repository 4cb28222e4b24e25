// Remark 2's sharper multiplicity (properties/remark2_sharper_multiplicity.cpp):
// where it holds, the smallest tree where it fails and why, and that its first
// half, the equal distribution at the first return, holds on every small tree
// synchronously while it fails under async.
#include <gtest/gtest.h>

#include "../checker/instances.hpp"
#include "claims.hpp"
#include "mrdfs/checker/search.hpp"
#include "mrdfs/properties/registry.hpp"

namespace mrdfs::properties {
namespace {

using checker::Verdict;

checker::PropertyResult check(const checker::Property& p, const Graph& g, std::size_t k, Rules rules = {}) {
  std::vector<const checker::Property*> props{&p};
  checker::SearchResult r = checker::search(Model(g, k, rules), props);
  EXPECT_TRUE(r.complete);
  return r.properties[0];
}

const checker::Property& remark2() { return find_claim("remark2")->property(); }

Graph cherry() { return test::tree_from_parents({0, 0}); }
// trees:e=4,index=5: the root with a leaf and a vertex 1 with two leaves.
Graph late_arrival() { return test::tree_from_parents({0, 1, 1, 0}); }

TEST(Remark2, HoldsWhereEveryRobotArrivesTogether) {
  for (std::size_t k = 1; k <= 4; ++k) EXPECT_EQ(check(remark2(), cherry(), k).verdict, Verdict::holds) << k;
  // The full binary tree of radius 2: the robots that reach a vertex reach it in one step.
  EXPECT_EQ(check(remark2(), test::tree_from_parents({0, 0, 1, 1, 2, 2}), 3).verdict, Verdict::holds);
  EXPECT_EQ(check(remark2(), test::path(3), 2).verdict, Verdict::holds);  // no vertex has two outgoing edges
}

TEST(Remark2, FailsWhenARobotReachesTheVertexWithTheFirstReturn) {
  // Robot 0 enters vertex 1 at t = 1, robot 1 the root's leaf; robot 1 is back
  // at the root at t = 2 and reaches vertex 1 at t = 3, in the step in which
  // robot 0 returns from one of vertex 1's leaves: a = 1, but both take the
  // other leaf.
  const checker::PropertyResult r = check(remark2(), late_arrival(), 2);
  ASSERT_EQ(r.verdict, Verdict::fails);
  EXPECT_NE(r.counterexample->explanation.find("at vertex 1, a = 1 robot reached it before the first return, but its "
                                               "two outgoing edges are used by 2 and 1 robots"),
            std::string::npos)
      << r.counterexample->explanation;
  EXPECT_EQ(r.counterexample->time, 6u);
  // No smaller tree fails: every tree with at most 3 edges, k <= 4.
  for (std::size_t e = 1; e <= 3; ++e)
    for (const Graph& g : test::rooted_trees(e))
      for (std::size_t k = 1; k <= 4; ++k)
        EXPECT_EQ(check(remark2(), g, k).verdict, Verdict::holds) << test::describe(g, k, Rules{});
}

TEST(Remark2, TheEqualDistributionHoldsSynchronouslyOnEveryTreeUpToSixEdges) {
  const std::unique_ptr<checker::Property> split = make_remark2_split_property();
  std::size_t remark_fails = 0;
  for (std::size_t e = 1; e <= 6; ++e)
    for (const Graph& g : test::rooted_trees(e))
      for (std::size_t k = 1; k <= 3; ++k) {
        EXPECT_EQ(check(*split, g, k).verdict, Verdict::holds) << test::describe(g, k, Rules{});
        remark_fails += check(remark2(), g, k).verdict == Verdict::fails;
      }
  EXPECT_GT(remark_fails, 0u);  // while the multiplicities' half fails on some of them
}

TEST(Remark2, UnderAsyncARobotThatHasArrivedMayChooseAfterTheReturn) {
  // At the root with two leaves, robot 0 goes to a leaf and back before robot
  // 1 chooses: the two robots that were at the root split 1 and 0.
  const checker::PropertyResult r = check(*make_remark2_split_property(), cherry(), 2, *parse_variant("async"));
  ASSERT_EQ(r.verdict, Verdict::fails);
  EXPECT_NE(r.counterexample->explanation.find("the a = 2 robots that reached it before have taken its two outgoing "
                                               "edges 1 and 0 times"),
            std::string::npos)
      << r.counterexample->explanation;
  EXPECT_EQ(check(remark2(), cherry(), 1, *parse_variant("async")).verdict, Verdict::holds);
}

TEST(Remark2, NotApplicableOffTreesAndWithFaults) {
  EXPECT_EQ(check(remark2(), Graph::from_edges(3, {{0, 1}, {1, 2}, {2, 0}}), 2).verdict, Verdict::not_applicable);
  EXPECT_EQ(check(remark2(), cherry(), 2, *parse_variant("crash:1")).verdict, Verdict::not_applicable);
}

}  // namespace
}  // namespace mrdfs::properties
