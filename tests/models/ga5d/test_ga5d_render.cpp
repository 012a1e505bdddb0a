// Whole renders of tests/raytracer/data/small.scene by the 5D conformal model,
// in both implementations, against 3D LA's (the "identical images" criteria,
// tests/models/render_checks.hpp), and no generic fallback in the specialized
// implementation over a whole render (world building included).
#include <gtest/gtest.h>

#include "../render_checks.hpp"
#include "instances/5dga.hpp"

namespace {

using SpecD = rt::GA5D<double, c3ga::impl<double>::specialized>;
using GenD = rt::GA5D<double, c3ga::impl<double>::generic>;
using SpecF = rt::GA5D<float, c3ga::impl<float>::specialized>;
using GenF = rt::GA5D<float, c3ga::impl<float>::generic>;

TEST(GA5DRender, SpecializedDoubleMatches3DLA) { rt::test::expect_matches_la3d<SpecD>(); }
TEST(GA5DRender, GenericDoubleMatches3DLA) { rt::test::expect_matches_la3d<GenD>(); }
TEST(GA5DRender, SpecializedFloatMatches3DLAFloat) { rt::test::expect_matches_la3d<SpecF>(); }
TEST(GA5DRender, GenericFloatMatches3DLAFloat) { rt::test::expect_matches_la3d<GenF>(); }
TEST(GA5DRender, PrepassGivesTheIdenticalImage) { rt::test::expect_prepass_identical<SpecD>(); }
TEST(GA5DRender, SpecializedTakesNoFallback) {
  rt::test::expect_no_fallbacks<SpecD, SpecF>(c3ga::reset_fallbacks, c3ga::fallback_total, c3ga::fallback_report);
}

}  // namespace
