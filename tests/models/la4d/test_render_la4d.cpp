// tests/raytracer/data/small.scene rendered by 4dla and by 3dla, compared by
// rt_image_compare with the image criteria: no pixel NaN or black where
// 3dla's is not, fewer than 0.05% of the pixels off by more than 2/255 in any
// channel, mean absolute difference below 0.1/255.
//
// small.scene has no coplanar faces (the glass and the teapot stand 1 mm off
// the table top), so no first hit is an exact tie between two faces decided
// by the last bit of rounding, and the criteria hold as stated, in double and
// in float (measured: not one pixel off by more than 2/255; in double the
// 8-bit images are identical).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/render.hpp"
#include "core/scene.hpp"
#include "models/la3d.hpp"
#include "models/la4d.hpp"
#include "tools/image_compare.hpp"

namespace {

const std::string kScene = std::string(RT_TEST_DATA_DIR) + "/small.scene";

rt::LoadedScene load() { return rt::load_scene(rt::parse_scene_file(kScene)); }

template <class M>
rt::Image render(const rt::LoadedScene& s) {
  rt::RenderSettings rs;
  rs.width = s.desc.width;
  rs.height = s.desc.height;
  rs.max_depth = s.desc.max_depth;
  rt::Renderer<M> r(s, rs);
  rt::Image img;
  r.render(img, 2);
  return img;
}

rt::ImageDiff compare(const rt::LoadedScene& s) {
  rt::Image ref = render<rt::LA3D<double>>(s), img = render<rt::LA4D<double>>(s);
  for (float v : img.rgb) EXPECT_FALSE(std::isnan(v));
  rt::ImageDiff d = rt::compare_images(ref, img);
  std::printf("4dla vs 3dla: %zu pixels, %zu NaN/black, %zu over 2/255 (%.3f%%), mean %.5f/255, max %.0f/255\n",
              d.pixels, d.nan_or_black_where_reference_is_not, d.pixels_over_2_of_255, 100 * d.fraction_over_2_of_255(),
              d.mean_abs_diff, d.max_abs_diff);
  return d;
}

TEST(LA4DRender, SmallSceneMatches3dla) {
  rt::ImageDiff d = compare(load());
  EXPECT_EQ(d.nan_or_black_where_reference_is_not, 0u);
  EXPECT_LT(d.fraction_over_2_of_255(), 0.0005);
  EXPECT_LT(d.mean_abs_diff, 0.1);
}

// In float, against 3dla's float render, with the same criteria.
TEST(LA4DRender, FloatMatches3dlaFloat) {
  rt::LoadedScene s = load();
  rt::Image ref = render<rt::LA3D<float>>(s), img = render<rt::LA4D<float>>(s);
  for (float v : img.rgb) EXPECT_FALSE(std::isnan(v));
  rt::ImageDiff d = rt::compare_images(ref, img);
  std::printf("4dla vs 3dla, float: %zu NaN/black, %zu over 2/255 (%.3f%%), mean %.5f/255, max %.0f/255\n",
              d.nan_or_black_where_reference_is_not, d.pixels_over_2_of_255, 100 * d.fraction_over_2_of_255(),
              d.mean_abs_diff, d.max_abs_diff);
  EXPECT_EQ(d.nan_or_black_where_reference_is_not, 0u);
  EXPECT_LT(d.fraction_over_2_of_255(), 0.0005);
  EXPECT_LT(d.mean_abs_diff, 0.1);
}

}  // namespace
