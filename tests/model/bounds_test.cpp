// The paper's bounds on hand-computed instances.
#include "mrdfs/model/bounds.hpp"

#include <gtest/gtest.h>

namespace mrdfs {
namespace {

TEST(Bounds, Binomial) {
  EXPECT_EQ(binomial(5, 2), 10u);
  EXPECT_EQ(binomial(5, 0), 1u);
  EXPECT_EQ(binomial(3, 5), 0u);
  EXPECT_EQ(binomial(60, 30), 118264581564861424ull);
  EXPECT_FALSE(binomial(200, 100).has_value());
}

TEST(Bounds, LowerBoundOnTreesAndGraphs) {
  // e = 8, r = 3, k = 2: trees max(8, 6) = 8; graphs max(4, 6) = 6.
  EXPECT_DOUBLE_EQ(lower_bound(8, 3, 2, true).value(), 8.0);
  EXPECT_DOUBLE_EQ(lower_bound(8, 3, 2, false).value(), 6.0);
  EXPECT_DOUBLE_EQ(lower_bound(7, 1, 3, true).value(), 14.0 / 3.0);
}

TEST(Bounds, Theorem2AndTheorem3) {
  // e = 8, r = 3, k = 2: 2e/k + (2/k) C(5, 1) = 8 + 5 = 13 < 2e = 16.
  auto b = theorem2_bound(8, 3, 2);
  ASSERT_TRUE(b);
  EXPECT_DOUBLE_EQ(b->value(), 13.0);
  // k = 1: min(2e, 2e + 2 C(r+1, 0)) = 2e.
  EXPECT_DOUBLE_EQ(theorem2_bound(8, 3, 1)->value(), 16.0);
  EXPECT_EQ(theorem3_bound(8, 3), 11u);
}

}  // namespace
}  // namespace mrdfs
