// The fixed runtime code that gaigen embeds in every generated file
// (gaigen/runtime/), compiled and tested here as the C++ it is.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "fallbacks.hpp"
#include "ratio.hpp"

// grade_bits.hpp, as in a generated float namespace: F and kernel_inline_ given.
#define kernel_inline_ inline
namespace f64 {
using F = double;
#include "grade_bits.hpp"
}  // namespace f64
namespace f32 {
using F = float;
#include "grade_bits.hpp"
}  // namespace f32
#undef kernel_inline_

namespace {

TEST(Runtime, RatioIsTheNearestFloat) {
  EXPECT_EQ((ratio_<double, 1, 3>), 1.0 / 3.0);
  EXPECT_EQ((ratio_<double, -2, 3>), -2.0 / 3.0);
  EXPECT_EQ((ratio_<float, 1, 10>), 0.1f);
  EXPECT_EQ((ratio_<double, 0, 7>), 0.0);
  EXPECT_EQ((ratio_<double, 6, 3>), 2.0);
  // (2^53 + 1) / 1 is a tie between 2^53 and 2^53 + 2: to even, 2^53.
  EXPECT_EQ((ratio_<double, (1ll << 53) + 1, 1>), 9007199254740992.0);
  EXPECT_EQ((ratio_<double, (1ll << 53) + 3, 1>), 9007199254740996.0);
  EXPECT_EQ((ratio_<double, std::numeric_limits<long long>::min(), 1>), -9223372036854775808.0);
}

struct vector_type {
  static constexpr const char* name = "vector";
};
struct rotor_type {
  static constexpr const char* name = "rotor";
};

TEST(Runtime, FallbacksCountPerSiteInTheSpecsWords) {
  reset_fallbacks();
  for (int i = 0; i < 3; ++i) count_fallback<0, vector_type, rotor_type>("gp", "double", "gp", "");
  count_fallback<1, rotor_type>("grade2", "float", "grade", " 2");
  EXPECT_EQ(fallback_total(), 4u);
  bool gp = false, grade = false;
  for (const fallback_record& r : fallback_report()) {
    if (r.function == std::string("gp")) {
      gp = true;
      EXPECT_EQ(r.arguments, "vector, rotor");
      EXPECT_EQ(r.spec_line, "gp vector rotor");
      EXPECT_EQ(r.count, 3u);
      EXPECT_EQ(r.float_type, "double");
    }
    if (r.function == std::string("grade2")) {
      grade = true;
      EXPECT_EQ(r.spec_line, "grade rotor 2");
      EXPECT_EQ(r.count, 1u);
    }
  }
  EXPECT_TRUE(gp && grade);
  reset_fallbacks();
  EXPECT_EQ(fallback_total(), 0u);
}

template <class F>
void check_grade_bits(bool (*range)(const F*, int, int)) {
  const F c[] = {F(0), -F(0), F(1e-30), std::numeric_limits<F>::quiet_NaN()};
  EXPECT_FALSE(range(c, 0, 2));  // +0 and -0 are zero
  EXPECT_TRUE(range(c, 1, 3));   // a tiny value is not
  EXPECT_TRUE(range(c, 3, 4));   // nor is a NaN
  EXPECT_FALSE(range(c, 2, 2));  // an empty range
}

TEST(Runtime, GradeBitsTellZeroFromNonzero) {
  EXPECT_EQ(f64::lowest_grade_(1u), 0);
  EXPECT_EQ(f64::lowest_grade_(12u), 2);
  check_grade_bits<double>(f64::nonzero_range_);
  check_grade_bits<float>(f32::nonzero_range_);
  EXPECT_FALSE(f64::nonzero_values_(0.0, -0.0));
  EXPECT_TRUE(f64::nonzero_values_(0.0, 1e-300));
  EXPECT_TRUE(f32::nonzero_values_(-0.0f, std::numeric_limits<float>::quiet_NaN()));
  EXPECT_FALSE(f32::nonzero_values_(-0.0f));
}

}  // namespace
