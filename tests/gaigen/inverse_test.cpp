// The inverse of any multivector (docs/spec-format.md, inverse): the
// specialized closed form on each test algebra's full type and the generic
// inverse (the same closed forms up to 5 dimensions, Gaussian elimination in
// dense6), in both float types, on random full multivectors (fixed seeds):
// a a^-1 = 1, a^-1 a = 1, and a^-1 against the brute-force reference's
// inverse, which solves the left multiplication's linear system built from the
// metric alone (written here, not read from the specs). And the singular case:
// the generic throws std::domain_error, the specialized returns non-finite
// coordinates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "c3ga.hpp"
#include "cga2.hpp"
#include "cl22.hpp"
#include "degenerate5.hpp"
#include "dense6.hpp"
#include "generated_checks.hpp"
#include "grassmann3.hpp"
#include "pga3.hpp"
#include "skew4.hpp"
#include "sta.hpp"

namespace {

using checks::Ref;
using checks::RMV;

double distance_to_one(RMV x) {
  x[0] -= 1;
  return checks::max_abs(x);
}

// The largest error seen, in units of the condition times epsilon, for the
// record (gaigen_tests --gtest_output=xml).
struct Worst {
  double error = 0;
  ~Worst() { ::testing::Test::RecordProperty("max_error_in_condition_epsilons", std::to_string(error)); }
};

// x = a^-1 for the input a (its coordinates as the float type holds them):
// against the reference's inverse and both products with a, in double, to
// within 'ulps' times the condition times epsilon.
template <class F>
void expect_inverse(const Ref& ref, const RMV& a, const RMV& x, double ulps, Worst& worst) {
  const double unit = ref.inverse_condition(a) * std::numeric_limits<F>::epsilon();
  const RMV expected = ref.inverse_general(a);
  EXPECT_TRUE(checks::close(x, expected, ulps * unit));
  const double residual = std::max(distance_to_one(ref.gp(a, x)), distance_to_one(ref.gp(x, a)));
  double error = 0;
  for (size_t b = 0; b < x.size(); ++b)
    error = std::max(error, std::abs(x[b] - expected[b]) / (1 + checks::max_abs(expected)));
  worst.error = std::max({worst.error, residual / unit, error / unit});
  EXPECT_LE(residual, ulps * unit) << "|a a^-1 - 1| or |a^-1 a - 1|";
}

// Alg: the algebra's tables; Full: its specialized type of every blade, or
// void where the spec has none. Random full multivectors whose inverse has a
// condition of at most 0.01 / epsilon.
template <class Alg, class MV, class Full>
void check_random_full(const Ref& ref) {
  using F = std::remove_reference_t<decltype(MV().c[0])>;
  constexpr double ulps = 64;
  std::mt19937 rng(29);
  Worst worst;
  for (int t = 0; t < 100; ++t) {
    SCOPED_TRACE("trial " + std::to_string(t));
    const MV a =
        checks::from_ref<MV, Alg>(checks::random_invertible(ref, rng, nullptr, -1, checks::inverse_max_condition<F>()));
    const RMV in = checks::to_ref(a, ref.size());
    expect_inverse<F>(ref, in, checks::to_ref(inverse(a), ref.size()), ulps, worst);
    if constexpr (!std::is_void_v<Full>) {
      const Full x = inverse(from_mv<Full>(a));
      expect_inverse<F>(ref, in, checks::to_ref(to_mv(x), ref.size()), ulps, worst);
    }
  }
}

// z = s + c e_i with z z-bar = 0 (s^2 = c^2 e_i.e_i; s = 0 for a null e_i):
// singular. The generic throws for z, for 0, and for the products X z Y of
// random X and Y, which are singular up to round-off; the specialized
// returns non-finite coordinates for z (its denominator is exactly 0).
template <class Alg, class MV, class Full, class F>
void check_singular(const Ref& ref, int i, F s, F c) {
  F full[std::size(MV().c)] = {};
  full[0] = s;
  full[1 + i] = c;  // grade 1 starts at 1, in bitmap order
  const MV z = MV::from_full(full, 3u);
  EXPECT_THROW(inverse(z), std::domain_error);
  EXPECT_THROW(inverse(MV()), std::domain_error);
  std::mt19937 rng(31);
  for (int t = 0; t < 20; ++t) {
    const MV x = checks::from_ref<MV, Alg>(checks::random_mv(ref, rng)),
             y = checks::from_ref<MV, Alg>(checks::random_mv(ref, rng));
    EXPECT_THROW(inverse(gp(gp(x, z), y)), std::domain_error) << "trial " << t;
  }
  if constexpr (!std::is_void_v<Full>) {
    const MV x = to_mv(inverse(from_mv<Full>(z)));
    bool finite = true;
    for (int b = 0; b < ref.size(); ++b) finite &= std::isfinite(x.get(unsigned(b)));
    EXPECT_FALSE(finite) << "the specialized inverse of a singular value";
  }
}

}  // namespace

// The full type of a float namespace: "full", or "none" (void) for dense6.
#define INVERSE_FULL_full(NS) NS::full
#define INVERSE_FULL_none(NS) void

// One algebra: the singular value s + c e_i, its full type (full or none) and
// its metric (e_i . e_j).
#define INVERSE_TESTS(NAME, I, S, C, FULL, ...)                                                   \
  namespace {                                                                                     \
  struct NAME##_inverse_tables {                                                                  \
    static constexpr int dimension = NAME::dimension;                                             \
    static constexpr const int* blade_at = NAME::blade_at;                                        \
  };                                                                                              \
  const Ref& NAME##_inverse_reference() {                                                         \
    static const Ref ref(std::vector<std::vector<double>> __VA_ARGS__);                           \
    return ref;                                                                                   \
  }                                                                                               \
  }                                                                                               \
  TEST(Inverse, NAME##RandomFullDouble) {                                                         \
    check_random_full<NAME##_inverse_tables, NAME::f64::mv, INVERSE_FULL_##FULL(NAME::f64)>(      \
        NAME##_inverse_reference());                                                              \
  }                                                                                               \
  TEST(Inverse, NAME##RandomFullFloat) {                                                          \
    check_random_full<NAME##_inverse_tables, NAME::f32::mv, INVERSE_FULL_##FULL(NAME::f32)>(      \
        NAME##_inverse_reference());                                                              \
  }                                                                                               \
  TEST(Inverse, NAME##Singular) {                                                                 \
    check_singular<NAME##_inverse_tables, NAME::f64::mv, INVERSE_FULL_##FULL(NAME::f64), double>( \
        NAME##_inverse_reference(), I, S, C);                                                     \
    check_singular<NAME##_inverse_tables, NAME::f32::mv, INVERSE_FULL_##FULL(NAME::f32), float>(  \
        NAME##_inverse_reference(), I, S, C);                                                     \
  }

// 3D: the zero metric, where 1 + u is invertible and u (null) is not.
INVERSE_TESTS(grassmann3, 0, 0, 1, full, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}})
// 4D: degenerate (PGA), null pair, Lorentzian, skewed split, skewed indefinite.
INVERSE_TESTS(pga3, 1, 1, 1, full, {{0, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}})
INVERSE_TESTS(cga2, 1, 1, 1, full, {{0, 0, 0, -1}, {0, 1, 0, 0}, {0, 0, 1, 0}, {-1, 0, 0, 0}})
INVERSE_TESTS(sta, 0, 1, 1, full, {{1, 0, 0, 0}, {0, -1, 0, 0}, {0, 0, -1, 0}, {0, 0, 0, -1}})
INVERSE_TESTS(cl22, 0, 1, 1, full, {{1, 0, 0.5, 0}, {0, 1, 0, -1.0 / 3}, {0.5, 0, -1, 0}, {0, -1.0 / 3, 0, -1}})
INVERSE_TESTS(skew4, 0, 1, 1, full, {{1, 0.5, 0, 0}, {0.5, 2, 1.0 / 3, 0}, {0, 1.0 / 3, -1, -0.25}, {0, 0, -0.25, 1}})
// 5D: the conformal model (generic only: c3ga asks for no full inverse) and a
// dense degenerate metric (generic only here: its specialized inverse(full),
// 11231 multiplications in the user basis, is checked against the reference
// in generated_degenerate5_test.cpp; compiling it here too, in both float
// types, would add the largest function of the tests twice more).
INVERSE_TESTS(degenerate5, 0, 1, 1, none,
              {{1, 1, 0, 1, -2}, {1, 0, 1, 0, -3}, {0, 1, 1, 5, -3}, {1, 0, 5, 8, -11}, {-2, -3, -3, -11, 23.0 / 2}})
INVERSE_TESTS(c3ga, 1, 1, 1, none,
              {{0, 0, 0, 0, -1}, {0, 1, 0, 0, 0}, {0, 0, 1, 0, 0}, {0, 0, 0, 1, 0}, {-1, 0, 0, 0, 0}})
// 6D: Gaussian elimination; a.a = 4, so 1 + a/2 is singular.
INVERSE_TESTS(dense6, 0, 1, 0.5, none,
              {{4, 1, -5, -1, 2, -5.0 / 2},
               {1, 2, 1.0 / 3, 1, -4, 4.0 / 3},
               {-5, 1.0 / 3, -1.0 / 3, 4.0 / 3, -2, -1.0 / 2},
               {-1, 1, 4.0 / 3, -4, 5.0 / 2, -4},
               {2, -4, -2, 5.0 / 2, 4, 5.0 / 2},
               {-5.0 / 2, 4.0 / 3, -1.0 / 2, -4, 5.0 / 2, 2}})
