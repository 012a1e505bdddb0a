// PGA4D's compose and renormalize: the product of motors, and the
// dual-number normalization, against 3D LA's chains of motions.
#include <gtest/gtest.h>

#include <type_traits>

#include "../motion_chains.hpp"
#include "models/pga4d.hpp"
#include "models/la3d.hpp"

namespace {

template <class M>
struct Motions : ::testing::Test {};
using Models =
    ::testing::Types<rt::PGA4D<double, p3ga::impl<double>::specialized>, rt::PGA4D<double, p3ga::impl<double>::generic>,
                     rt::PGA4D<float, p3ga::impl<float>::specialized>, rt::PGA4D<float, p3ga::impl<float>::generic>>;
TYPED_TEST_SUITE(Motions, Models);

TYPED_TEST(Motions, ComposedAndRenormalizedMotions) {
  using F = typename TypeParam::Scalar;
  p3ga::reset_fallbacks();
  rt::test::expect_motion_chains<TypeParam, rt::LA3D<F>>(std::is_same_v<F, double> ? 1e-9 : 2e-4);
  // The specialized implementation computes them without a generic fallback.
  if constexpr (std::is_same_v<TypeParam, rt::PGA4D<F, typename p3ga::impl<F>::specialized>>) {
    EXPECT_EQ(p3ga::fallback_total(), 0u);
  }
}

}  // namespace
