// GA4D's compose and renormalize: make_om of the
// composed images, and of the re-orthonormalized matrix, against 3D LA's.
// In a file of its own: in test_ga4d_geometry.cpp's translation unit, its
// instantiations made Primitives' exact point check fail for float
// specialized (not understood yet; see the branch's report).
#include <gtest/gtest.h>

#include <type_traits>

#include "../motion_chains.hpp"
#include "models/ga4d.hpp"
#include "models/la3d.hpp"

namespace {

template <class M>
struct Motions : ::testing::Test {};
using Models =
    ::testing::Types<rt::GA4D<double, h3ga::impl<double>::specialized>, rt::GA4D<double, h3ga::impl<double>::generic>,
                     rt::GA4D<float, h3ga::impl<float>::specialized>, rt::GA4D<float, h3ga::impl<float>::generic>>;
TYPED_TEST_SUITE(Motions, Models);

TYPED_TEST(Motions, ComposedAndRenormalizedMotions) {
  using F = typename TypeParam::Scalar;
  h3ga::reset_fallbacks();
  rt::test::expect_motion_chains<TypeParam, rt::LA3D<F>>(std::is_same_v<F, double> ? 1e-9 : 2e-4);
  // The specialized implementation computes them without a generic fallback.
  if constexpr (std::is_same_v<TypeParam, rt::GA4D<F, typename h3ga::impl<F>::specialized>>) {
    EXPECT_EQ(h3ga::fallback_total(), 0u);
  }
}

}  // namespace
