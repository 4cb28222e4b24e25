// Bounded model checking on a symbolic tree: Theorems 1 and 3 on every small
// tree, and two false properties that the encoding must refute.
#include <gtest/gtest.h>

#include "mrdfs/proofs/bounded_model_check.hpp"

namespace mrdfs::proofs {
namespace {

constexpr unsigned kTimeout = 60000;

TEST(BoundedModelCheck, Theorem1OnTreesUpToFiveVertices) {
  for (unsigned n = 2; n <= 5; ++n)
    for (unsigned k = 1; k <= 2; ++k)
      EXPECT_EQ(check_bounded(BoundedProperty::theorem1, n, k, kTimeout).verdict, Verdict::proved) << n << " " << k;
}

TEST(BoundedModelCheck, Theorem3ForTwoRobotsUpToFiveVertices) {
  for (unsigned n = 2; n <= 5; ++n)
    EXPECT_EQ(check_bounded(BoundedProperty::theorem3, n, 2, kTimeout).verdict, Verdict::proved) << n;
}

TEST(BoundedModelCheck, OneRobotIsNoFasterThanDepthFirstSearch) {
  // One robot needs exactly 2e steps, so "before 2e" is refuted ...
  EXPECT_EQ(check_bounded(BoundedProperty::faster_than_dfs, 3, 1, kTimeout).verdict, Verdict::counterexample);
  // ... and e + r fails for one robot on the star with two leaves (2e = 4 > e + r = 3).
  EXPECT_EQ(check_bounded(BoundedProperty::theorem3, 3, 1, kTimeout).verdict, Verdict::counterexample);
}

}  // namespace
}  // namespace mrdfs::proofs
