#include <gtest/gtest.h>

#include "rational.hpp"

using gaigen::Rational;

TEST(Rational, NormalizesAndComputesExactly) {
  EXPECT_EQ(Rational(2, -4), Rational(-1, 2));
  EXPECT_EQ(Rational(1, 3) + Rational(1, 6), Rational(1, 2));
  EXPECT_EQ(Rational(1, 3) * Rational(3, 7), Rational(1, 7));
  EXPECT_EQ(Rational(1, 2) / Rational(1, 4), Rational(2));
  EXPECT_THROW(Rational(1) / Rational(0), std::domain_error);
}

TEST(Rational, EmitsExactCppLiterals) {
  EXPECT_EQ(Rational(-1, 2).to_cpp(), "-0.5");
  EXPECT_EQ(Rational(3, 8).to_cpp(), "0.375");
  EXPECT_EQ(Rational(1, 3).to_cpp(), "(1.0/3.0)");
  EXPECT_EQ(Rational(7).to_cpp(), "7");
}

TEST(Rational, OverflowIsAnErrorNotARoundOff) {
  Rational big(INT64_MAX / 2);
  EXPECT_THROW(big * big, std::overflow_error);
}
