// Whole renders of tests/raytracer/data/small.scene by the 5D conformal model,
// in both implementations, against 3D LA's (the "identical images"
// criteria, by rt_image_compare), and no generic fallback in the specialized
// implementation over a whole render (world building included).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "assets/image.hpp"
#include "core/render.hpp"
#include "core/scene.hpp"
#include "models/ga5d.hpp"
#include "models/la3d.hpp"
#include "tools/image_compare.hpp"

namespace {

const rt::LoadedScene& scene() {
  static rt::LoadedScene s = rt::load_scene(rt::parse_scene_file(std::string(RT_TEST_DATA_DIR) + "/small.scene"));
  return s;
}

template <class M>
rt::Image render(bool prepass = false) {
  rt::RenderSettings rs;
  rs.width = scene().desc.width;
  rs.height = scene().desc.height;
  rs.max_depth = scene().desc.max_depth;
  rt::Renderer<M> r(scene(), rs);
  if (prepass) r.prepass(2);
  rt::Image img;
  r.render(img, 2);
  return img;
}

void expect_identical_images(const rt::Image& ref, const rt::Image& img) {
  rt::ImageDiff d = rt::compare_images(ref, img);
  std::printf(
      "  pixels %zu, NaN/black where 3dla is not %zu, over 2/255 %zu (%.4f%%), mean |diff| %.5f/255, max %.0f/255\n",
      d.pixels, d.nan_or_black_where_reference_is_not, d.pixels_over_2_of_255, 100 * d.fraction_over_2_of_255(),
      d.mean_abs_diff, d.max_abs_diff);
  EXPECT_EQ(d.nan_or_black_where_reference_is_not, 0u);
  EXPECT_LT(d.fraction_over_2_of_255(), 0.0005);
  EXPECT_LT(d.mean_abs_diff, 0.1);
}

using SpecD = rt::GA5D<double, c3ga::impl<double>::specialized>;
using GenD = rt::GA5D<double, c3ga::impl<double>::generic>;
using SpecF = rt::GA5D<float, c3ga::impl<float>::specialized>;

const rt::Image& la_double() {
  static rt::Image img = render<rt::LA3D<double>>();
  return img;
}

TEST(GA5DRender, SpecializedDoubleMatches3DLA) { expect_identical_images(la_double(), render<SpecD>()); }
TEST(GA5DRender, GenericDoubleMatches3DLA) { expect_identical_images(la_double(), render<GenD>()); }
TEST(GA5DRender, SpecializedFloatMatches3DLAFloat) {
  expect_identical_images(render<rt::LA3D<float>>(), render<SpecF>());
}
// The prepass replays the same faces: the image is unchanged.
TEST(GA5DRender, PrepassGivesTheSameImage) {
  rt::Image a = render<SpecD>(), b = render<SpecD>(true);
  EXPECT_EQ(a.rgb, b.rgb);
}

TEST(GA5DRender, SpecializedTakesNoFallback) {
  c3ga::reset_fallbacks();
  render<SpecD>();
  render<SpecF>();
  render<SpecD>(true);
  EXPECT_EQ(c3ga::fallback_total(), 0u);
  for (const auto& r : c3ga::fallback_report())
    if (r.count) ADD_FAILURE() << "fallback " << r.function << "(" << r.arguments << ") x" << r.count;
}

}  // namespace
