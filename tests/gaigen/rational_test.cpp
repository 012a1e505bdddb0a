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
  EXPECT_EQ(Rational(7).to_cpp(), "7");
  EXPECT_EQ(Rational(1, 65536).to_cpp(), "0.0000152587890625");
  // Past 16 decimal places, a hexadecimal float: exact, and no overflow (the
  // decimal of 1/2^40 once overflowed __int128 and gave -1.2e-14).
  EXPECT_EQ(Rational(-1, 1099511627776).to_cpp(), "-0x1p-40");
  EXPECT_EQ(Rational(3, 1099511627776).to_cpp(), "0x1.8p-39");
  EXPECT_EQ(Rational(INT64_MAX, INT64_C(1) << 62).to_cpp(), "ratio_<F, 9223372036854775807, 4611686018427387904>");
  // Not dyadic: rounded by the generated ratio_ for each float type.
  EXPECT_EQ(Rational(1, 3).to_cpp(), "ratio_<F, 1, 3>");
  EXPECT_EQ(Rational(1, 3).to_cpp_float(), "ratio_<F, 1, 3>");
  EXPECT_EQ(Rational(1, 4).to_cpp_float(), "F(0.25)");
}

TEST(Rational, OverflowIsAnErrorNotARoundOff) {
  Rational big(INT64_MAX / 2);
  EXPECT_THROW(big * big, std::overflow_error);
}
