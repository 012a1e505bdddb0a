// Whole renders of tests/raytracer/data/small.scene by the 3D GA model, in
// both implementations, against 3D LA's (the "identical images" criteria,
// tests/models/render_checks.hpp), and no generic fallback in the specialized
// implementation: scene set-up (transforms, triangles, BSP planes), BSP
// traversal, the prepass and the replayed render, in both float types.
#include <gtest/gtest.h>

#include "../render_checks.hpp"
#include "instances/3dga.hpp"

namespace {

using Spec = rt::GA3D<double, e3ga::impl<double>::specialized>;
using Gen = rt::GA3D<double, e3ga::impl<double>::generic>;
using SpecF = rt::GA3D<float, e3ga::impl<float>::specialized>;
using GenF = rt::GA3D<float, e3ga::impl<float>::generic>;

TEST(GA3DRender, SpecializedDoubleMatches3DLA) { rt::test::expect_matches_la3d<Spec>(); }
TEST(GA3DRender, GenericDoubleMatches3DLA) { rt::test::expect_matches_la3d<Gen>(); }
TEST(GA3DRender, SpecializedFloatMatches3DLAFloat) { rt::test::expect_matches_la3d<SpecF>(); }
TEST(GA3DRender, GenericFloatMatches3DLAFloat) { rt::test::expect_matches_la3d<GenF>(); }
TEST(GA3DRender, PrepassGivesTheIdenticalImage) { rt::test::expect_prepass_identical<Spec>(); }
TEST(GA3DRender, SpecializedTakesNoFallback) {
  rt::test::expect_no_fallbacks<Spec, SpecF>(e3ga::reset_fallbacks, e3ga::fallback_total, e3ga::fallback_report);
}

// The counter works: the generic implementation's values passed to a
// specialized-only pairing would be counted (a sanity check of the test).
TEST(GA3DRender, FallbacksAreCounted) {
  e3ga::reset_fallbacks();
  e3ga::f64::rotor R{1, 0, 0, 0};
  (void)gp(R, e3ga::f64::trivector{1});  // gp(rotor, trivector) is not in the spec
  EXPECT_EQ(e3ga::fallback_total(), 1u);
  e3ga::reset_fallbacks();
}

}  // namespace
