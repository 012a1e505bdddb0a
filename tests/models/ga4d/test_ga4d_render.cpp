// Whole renders of tests/raytracer/data/small.scene by the 4D GA model, in
// both implementations, against 3D LA's (the "identical images" criteria,
// tests/models/render_checks.hpp), and no generic fallback in the specialized
// implementation (every function it calls is in algebras/h3ga.gaspec).
#include <gtest/gtest.h>

#include "../render_checks.hpp"
#include "instances/4dga.hpp"

namespace {

using SpecD = rt::GA4D<double, h3ga::impl<double>::specialized>;
using GenD = rt::GA4D<double, h3ga::impl<double>::generic>;
using SpecF = rt::GA4D<float, h3ga::impl<float>::specialized>;
using GenF = rt::GA4D<float, h3ga::impl<float>::generic>;

TEST(GA4DRender, SpecializedDoubleMatches3DLA) { rt::test::expect_matches_la3d<SpecD>(); }
TEST(GA4DRender, GenericDoubleMatches3DLA) { rt::test::expect_matches_la3d<GenD>(); }
TEST(GA4DRender, SpecializedFloatMatches3DLAFloat) { rt::test::expect_matches_la3d<SpecF>(); }
TEST(GA4DRender, GenericFloatMatches3DLAFloat) { rt::test::expect_matches_la3d<GenF>(); }
TEST(GA4DRender, PrepassGivesTheIdenticalImage) { rt::test::expect_prepass_identical<SpecD>(); }
TEST(GA4DRender, SpecializedTakesNoFallback) {
  rt::test::expect_no_fallbacks<SpecD, SpecF>(h3ga::reset_fallbacks, h3ga::fallback_total, h3ga::fallback_report);
  // The generic implementation is, by construction, all generic (its calls
  // are on mv and are not fallbacks either).
  rt::test::render_small<GenD>();
  EXPECT_EQ(h3ga::fallback_total(), 0u);
}

}  // namespace
