// c3ga: every generated function against the reference for the conformal
// model's metric: no e1 e2 e3 ni with no.ni = -1 and null no, ni.
#include <cmath>

#include "c3ga_testing.hpp"
#include "generated_checks.hpp"

GENERATED_ALGEBRA_TESTS(c3ga, 2e-4,
                        {{0, 0, 0, 0, -1}, {0, 1, 0, 0, 0}, {0, 0, 1, 0, 0}, {0, 0, 0, 1, 0}, {-1, 0, 0, 0, 0}})

// to_mv keeps a grade where one of its slots is not (+ or -) zero, NaN
// included, as from_full does; the generic constants are those conversions.
TEST(c3ga, ToMvKeepsTheGradesWithANonzeroSlot) {
  using namespace c3ga::f64;
  EXPECT_EQ(to_mv(vector{0, 0, 0, 0, 0}).gu, 0u);
  EXPECT_EQ(to_mv(vector{-0.0, 0, -0.0, 0, 0}).gu, 0u);
  const mv nan = to_mv(vector{0, std::nan(""), 0, 0, 0});
  EXPECT_EQ(nan.gu, 2u);
  EXPECT_TRUE(std::isnan(nan.get(c3ga::blade::e1)));
  const mv p = to_mv(normalizedPoint{1, 2, 3, 7});
  EXPECT_EQ(p.gu, 2u);
  EXPECT_EQ(p.get(c3ga::blade::no), 1.0);
  EXPECT_EQ(p.get(c3ga::blade::e3), 3.0);
  EXPECT_EQ(p.get(c3ga::blade::ni), 7.0);
  const mv& e0 = generic::E0();
  const mv runtime = to_mv(E0);
  EXPECT_EQ(e0.gu, runtime.gu);
  for (unsigned b = 0; b < 32; ++b) EXPECT_EQ(e0.get(b), runtime.get(b)) << "blade " << b;
}
