// Live async certification under optimal DPOR against the enumeration of
// every order (live_orders_checks.hpp), heavy tier (label slow): every rooted
// tree up to 4 edges and connected graph up to 4 vertices with k <= 3, under
// async, async+crash:1 and (k = 3) async+crash:2. DPOR is run to the end
// wherever an instance has at most 10 million classes (every instance with
// k <= 2, the smallest ones with k = 3: beyond, an instance has up to 10^10
// classes); every seeded fault that shows on an instance is found within
// 200,000 runs (with k = 3, a few are found only with k = 2: counted and
// printed), and none is reported where it does not show.
#include <gtest/gtest.h>

#include "live_orders_checks.hpp"

namespace mrdfs::test {
namespace {

OrderScope heavy(const char* variant, std::size_t min_k, std::size_t max_k) {
  OrderScope scope;
  scope.specs = {"trees:e=1..4", "graphs:n=1..4"};
  scope.variant = variant;
  scope.min_k = min_k;
  scope.max_k = max_k;
  scope.max_classes = 10'000'000;
  return scope;
}

TEST(LiveOrdersSlow, EveryInstanceWithUpToTwoRobots) {
  const OrderTally t = check_orders(heavy("async", 1, 2));
  EXPECT_EQ(t.optimal, t.checks);
  std::cout << "async k<=2: " << t.checks << " checks, " << t.runs << " DPOR runs, " << t.plain_runs
            << " plain runs on " << t.compared_with_plain << "; " << t.faults_found << " of " << t.fault_checks
            << " fault checks departed, in " << t.fault_runs_dpor << " DPOR runs\n";
}

TEST(LiveOrdersSlow, EveryInstanceWithThreeRobots) {
  OrderScope scope = heavy("async", 3, 3);
  scope.missed_at_two = true;
  const OrderTally t = check_orders(scope);
  EXPECT_GE(t.optimal, 2u);
  std::cout << "async k=3: " << t.checks << " checks, " << t.optimal << " run to the end in " << t.runs
            << " runs; " << t.faults_found << " of " << t.fault_checks << " fault checks departed, in "
            << t.fault_runs_dpor << " DPOR runs; " << t.faults_found_at_two << " found only with k = 2\n";
}

TEST(LiveOrdersSlow, CrashPoints) {
  OrderScope crash_one = heavy("async+crash:1", 2, 3), crash_two = heavy("async+crash:2", 3, 3);
  crash_one.missed_at_two = crash_two.missed_at_two = true;
  const OrderTally one = check_orders(crash_one);
  const OrderTally two = check_orders(crash_two);
  EXPECT_GE(one.optimal, 32u);
  EXPECT_GE(two.optimal, 1u);
  std::cout << "crash:1: " << one.optimal << " of " << one.checks << " run to the end in " << one.runs
            << " runs; crash:2: " << two.optimal << " of " << two.checks << " in " << two.runs << " runs\n";
}

}  // namespace
}  // namespace mrdfs::test
