// cga2 (tests/gaigen/specs/cga2.gaspec): 2D conformal GA, no.ni = -1, every function
// kind in both implementations and float types, against the brute-force reference.
#include "generated_checks.hpp"
#include "cga2_testing.hpp"

GENERATED_ALGEBRA_TESTS(cga2, 5e-4, {{0, 0, 0, -1}, {0, 1, 0, 0}, {0, 0, 1, 0}, {-1, 0, 0, 0}})

namespace {

// exp(0.5 + 0.3 e1^e2) = e^0.5 (cos 0.3 + sin 0.3 e1^e2) = 1.5751 + 0.4872 e1^e2,
// in both implementations (once 1.0811 + 0.3081 e12 and 1.5945 + 0.3081 e12).
TEST(cga2, ExpOfAScalarPlusABivector) {
  const double a = std::exp(0.5) * std::cos(0.3), b = std::exp(0.5) * std::sin(0.3);
  const cga2::f64::spinor x{0.5, 0.3};
  const auto specialized = exp(x);
  EXPECT_NEAR(specialized.get(0), a, 1e-14);
  EXPECT_NEAR(specialized.get(cga2::blade::e1_e2), b, 1e-14);
  const cga2::f64::mv generic = exp(to_mv(x));
  EXPECT_NEAR(generic.get(0), a, 1e-14);
  EXPECT_NEAR(generic.get(cga2::blade::e1_e2), b, 1e-14);
  EXPECT_NEAR(a, 1.5751, 1e-4);
  EXPECT_NEAR(b, 0.4872, 1e-4);
}

}  // namespace
