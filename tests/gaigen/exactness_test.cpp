// The generated constants are the exact rationals rounded once, correctly, to
// each float type (tests/gaigen/specs/exactness.gaspec): no literal overflows,
// no decimal loses places, no value is rounded twice.
#include <gtest/gtest.h>

#include "exactness.hpp"

namespace {

// get(b) reads the coordinate of blade b, even for a basis vector named b.
static_assert(exactness::f64::vector{5, 7}.get(exactness::blade::b) == 7);
static_assert(exactness::f64::vector{5, 7}.get(exactness::blade::a) == 5);

TEST(Exactness, MetricEntriesAtTheLimitGiveExactProducts) {
  // (a^b)(a^b) = -(a.a)(b.b) = -2^-40
  EXPECT_EQ(gp(exactness::f64::biv{1}, exactness::f64::biv{1}), -0x1p-40);
  EXPECT_EQ(gp(exactness::f32::biv{1}, exactness::f32::biv{1}), -0x1p-40f);
  using exactness::f64::mv;
  EXPECT_EQ(gp(to_mv(exactness::f64::biv{1}), to_mv(exactness::f64::biv{1})).get(0), -0x1p-40);
  EXPECT_EQ(sp(exactness::f64::vector{1, 1}, exactness::f64::vector{1, 1}), 0x1p-19);
}

TEST(Exactness, ConstantsAreCorrectlyRoundedInEachFloatType) {
  EXPECT_EQ(exactness::f64::third.scalar, 1.0 / 3.0);
  EXPECT_EQ(exactness::f32::third.scalar, 1.0f / 3.0f);
  EXPECT_EQ(exactness::f64::big.scalar, 0x1.fffffffffffffp-54);  // 1/(2^53 + 1), rounded down
  EXPECT_EQ(exactness::f32::big.scalar, 0x1p-53f);
  EXPECT_EQ(exactness::f64::decimals.scalar, 0x1.5555555555555p-2);
  EXPECT_EQ(exactness::f32::decimals.scalar, 0x1.555556p-2f);
  EXPECT_EQ(exactness::f64::small.scalar, 1e-18);
  EXPECT_EQ(exactness::f32::small.scalar, 1e-18f);
}

}  // namespace
