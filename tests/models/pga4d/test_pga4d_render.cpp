// Whole renders of tests/raytracer/data/small.scene by the 3D projective GA model, in
// both implementations, against 3D LA's (the "identical images" criteria,
// tests/models/render_checks.hpp), and no generic fallback in the specialized
// implementation (every function it calls is in algebras/p3ga.gaspec).
#include <gtest/gtest.h>

#include "../render_checks.hpp"
#include "instances/4dpga.hpp"

namespace {

using SpecD = rt::PGA4D<double, p3ga::impl<double>::specialized>;
using GenD = rt::PGA4D<double, p3ga::impl<double>::generic>;
using SpecF = rt::PGA4D<float, p3ga::impl<float>::specialized>;
using GenF = rt::PGA4D<float, p3ga::impl<float>::generic>;

TEST(PGA4DRender, SpecializedDoubleMatches3DLA) { rt::test::expect_matches_la3d<SpecD>(); }
TEST(PGA4DRender, GenericDoubleMatches3DLA) { rt::test::expect_matches_la3d<GenD>(); }
TEST(PGA4DRender, SpecializedFloatMatches3DLAFloat) { rt::test::expect_matches_la3d<SpecF>(); }
TEST(PGA4DRender, GenericFloatMatches3DLAFloat) { rt::test::expect_matches_la3d<GenF>(); }
TEST(PGA4DRender, PrepassGivesTheIdenticalImage) { rt::test::expect_prepass_identical<SpecD>(); }
TEST(PGA4DRender, SpecializedTakesNoFallback) {
  rt::test::expect_no_fallbacks<SpecD, SpecF>(p3ga::reset_fallbacks, p3ga::fallback_total, p3ga::fallback_report);
  // The generic implementation is, by construction, all generic (its calls
  // are on mv and are not fallbacks either).
  rt::test::render_small<GenD>();
  EXPECT_EQ(p3ga::fallback_total(), 0u);
}

}  // namespace
