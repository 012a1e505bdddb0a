// complex1 (tests/gaigen/specs/complex1.gaspec): one dimension, e.e = -1 (the complex numbers), every function
// kind in both implementations and float types, against the brute-force reference.
#include "generated_checks.hpp"
#include "complex1_testing.hpp"

GENERATED_ALGEBRA_TESTS(complex1, 5e-4, {{-1}})

// The versor inverse of a one-coordinate type is (k / c) / x rather than
// ~X / <X ~X>_0: right where x x overflows or underflows (there ~X / <X ~X>_0
// gives 0 or infinity). With e e = -1, (x e)^-1 = -e / x, and (x e) (x e)^-1 = 1.
TEST(complex1, VersorInverseOfOneCoordinateNeitherOverflowsNorUnderflows) {
  for (double x : {1e200, -1e200, 1e-200, 3.0}) {
    const complex1::f64::vector v{x};
    const complex1::f64::vector inverse = versor_inverse(v);
    EXPECT_EQ(inverse.e, -1 / x) << x;
    EXPECT_NEAR(gp(v, inverse), 1, 1e-15) << x;
  }
  for (float x : {1e30f, -1e-30f, 3.0f}) {
    const complex1::f32::vector inverse = versor_inverse(complex1::f32::vector{x});
    EXPECT_EQ(inverse.e, -1 / x) << x;
  }
}
