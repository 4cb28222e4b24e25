// Live async certification under optimal DPOR against the enumeration of
// every order (live_orders_checks.hpp), default tier (about 15 s): every
// rooted tree up to 3 edges and connected graph up to 3 vertices with k <= 2
// and every seeded fault; the trees of 4 edges and graphs of 4 vertices with
// k = 2 where they have at most 20,000 classes; k = 3 on the tree of one edge;
// crash:1 and crash:2. The heavy tier (every tree up to 4 edges and graph up
// to 4 vertices, k <= 3, every fault) is live_orders_slow_test.cpp (label
// slow).
#include <gtest/gtest.h>

#include "live_orders_checks.hpp"

namespace mrdfs::test {
namespace {

TEST(LiveOrders, OneRunPerClassAndTheVerdictOfEveryOrderWithUpToTwoRobots) {
  OrderScope scope;
  scope.specs = {"trees:e=1..3", "graphs:n=1..3"};
  const OrderTally t = check_orders(scope);
  EXPECT_EQ(t.checks, (7 + 5) * 2u);
  EXPECT_EQ(t.optimal, t.checks);
  EXPECT_GE(t.compared_with_plain, 15u);
  EXPECT_GE(t.faults_found, 40u);  // most faults show on most instances
}

TEST(LiveOrders, OneRunPerClassWithTwoRobotsOnFourEdgesOrVertices) {
  OrderScope scope;
  scope.specs = {"trees:e=4", "graphs:n=4"};
  scope.min_k = 2;
  scope.max_classes = 20'000;
  scope.faults = false;
  const OrderTally t = check_orders(scope);
  EXPECT_EQ(t.checks, 9u + 11u);
  EXPECT_EQ(t.optimal, 8u);  // the instances with at most 20,000 classes (4 trees, 4 graphs)
}

TEST(LiveOrders, OneRunPerClassWithThreeRobotsOnOneEdge) {
  OrderScope scope;
  scope.specs = {"trees:e=1"};
  scope.min_k = scope.max_k = 3;
  scope.max_classes = 60'000;
  const OrderTally t = check_orders(scope);
  EXPECT_EQ(t.optimal, 1u);
  EXPECT_EQ(t.runs, 49'482u);  // classes of three robots on one edge, by the enumeration
}

TEST(LiveOrders, CrashPointsOneRunPerClass) {
  OrderScope scope;
  scope.specs = {"trees:e=1..2", "graphs:n=3"};
  scope.variant = "async+crash:1";
  scope.plain_cap = 2'000;
  const OrderTally t = check_orders(scope);
  EXPECT_EQ(t.optimal, t.checks);
  EXPECT_GT(t.faults_found, 0u);
  OrderScope two;
  two.specs = {"trees:e=1"};
  two.variant = "async+crash:2";
  two.min_k = two.max_k = 3;
  const OrderTally u = check_orders(two);
  EXPECT_EQ(u.optimal, 1u);
  EXPECT_EQ(u.runs, 149'727u);
}

}  // namespace
}  // namespace mrdfs::test
