// tests/raytracer/data/small.scene rendered by 4dla and by 3dla, compared by
// the "identical images" criteria (tests/models/render_checks.hpp), in
// double and in float; and no NaN in 4dla's image.
#include <gtest/gtest.h>

#include <cmath>

#include "../render_checks.hpp"
#include "instances/4dla.hpp"

namespace {

template <class F>
void expect_4dla_matches() {
  rt::Image img = rt::test::render_small<rt::LA4D<F>>();
  for (float v : img.rgb) EXPECT_FALSE(std::isnan(v));
  rt::test::expect_identical_images(rt::test::la3d_small<F>(), img);
}

TEST(LA4DRender, SmallSceneMatches3dla) { expect_4dla_matches<double>(); }
TEST(LA4DRender, FloatMatches3dlaFloat) { expect_4dla_matches<float>(); }
TEST(LA4DRender, PrepassGivesTheIdenticalImage) { rt::test::expect_prepass_identical<rt::LA4D<double>>(); }

}  // namespace
