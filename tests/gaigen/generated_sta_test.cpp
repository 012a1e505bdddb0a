// sta (tests/gaigen/specs/sta.gaspec): the spacetime algebra Cl(1,3), every function
// kind in both implementations and float types, against the brute-force reference.
#include "generated_checks.hpp"
#include "sta_testing.hpp"

GENERATED_ALGEBRA_TESTS(sta, 5e-4, {{1, 0, 0, 0}, {0, -1, 0, 0}, {0, 0, -1, 0}, {0, 0, 0, -1}})

namespace {

// exp of a non-simple bivector, 0.5 t^x + 0.7 y^z: B B has a t^x^y^z part W
// with W W < 0, and the specialized exp is the closed form of its two
// commuting parts (no fallback), with the t^x^y^z term a 2-blade formula misses.
TEST(sta, ExpOfANonSimpleBivectorHasItsPseudoscalarPart) {
  using namespace sta::f64;
  const bivector B{0.5, 0, 0, 0.7, 0, 0};  // t^x t^y t^z y^z z^x x^y
  sta::reset_fallbacks();
  const mv e = to_mv(exp(B));
  EXPECT_EQ(sta::fallback_total(), 0u) << "exp(bivector) has a closed form";
  const checks::RMV expected = sta_reference().exp(checks::to_ref(to_mv(B), 16));
  EXPECT_TRUE(checks::close(checks::to_ref(e, 16), expected, 1e-12));
  // exp(a t^x) exp(b y^z), the two commuting parts: cosh a cos b t^x^y^z coefficient sinh a sin b.
  EXPECT_NEAR(e.get(sta::blade::t_x_y_z), std::sinh(0.5) * std::sin(0.7), 1e-12);
  EXPECT_NEAR(e.get(0), std::cosh(0.5) * std::cos(0.7), 1e-12);
}

}  // namespace
