// Whole renders of tests/raytracer/data/small.scene by the 3D GA model, in
// both implementations, against 3D LA's (the "identical images"
// criteria of docs/models.md), and no generic fallback in the specialized implementation.
//
// small.scene has no coplanar faces: the glass and the teapot stand 1 mm off
// the table top, so no first hit is an exact tie between two faces decided
// by the last bit of rounding. The criteria hold as stated, in double and in
// float (measured: not one pixel off by more than 2/255; in double the 8-bit
// images are identical, in float the mean difference is below 0.001/255).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "assets/image.hpp"
#include "core/render.hpp"
#include "core/scene.hpp"
#include "models/ga3d.hpp"
#include "models/la3d.hpp"

namespace {

const std::string kSmall = std::string(RT_TEST_DATA_DIR) + "/small.scene";

const rt::LoadedScene& scene() {
  static rt::LoadedScene s = rt::load_scene(rt::parse_scene_file(kSmall));
  return s;
}

template <class M>
rt::Image render(const rt::LoadedScene& sc = scene(), int threads = 2) {
  rt::RenderSettings rs;
  rs.width = sc.desc.width;
  rs.height = sc.desc.height;
  rs.max_depth = sc.desc.max_depth;
  rt::Renderer<M> r(sc, rs);
  rt::Image img;
  r.render(img, threads);
  return img;
}

// The 8-bit value written to PNG (NaN as 0).
int byte(float v) { return std::isnan(v) ? 0 : int(std::floor(std::clamp(v, 0.f, 1.f) * 255 + 0.5f)); }

struct Diff {
  int pixels = 0, nan_or_black = 0, over2 = 0;
  double mean = 0;  // in 1/255
};

Diff compare(const rt::Image& ref, const rt::Image& img) {
  Diff d;
  EXPECT_EQ(ref.width, img.width);
  EXPECT_EQ(ref.height, img.height);
  if (ref.width != img.width || ref.height != img.height) return d;
  double sum = 0;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      const float *a = ref.at(x, y), *b = img.at(x, y);
      bool a_bad = std::isnan(a[0]) || std::isnan(a[1]) || std::isnan(a[2]) ||
                   (byte(a[0]) == 0 && byte(a[1]) == 0 && byte(a[2]) == 0);
      bool b_bad = std::isnan(b[0]) || std::isnan(b[1]) || std::isnan(b[2]) ||
                   (byte(b[0]) == 0 && byte(b[1]) == 0 && byte(b[2]) == 0);
      if (b_bad && !a_bad) ++d.nan_or_black;
      int worst = 0;
      for (int k = 0; k < 3; ++k) {
        int e = std::abs(byte(a[k]) - byte(b[k]));
        worst = std::max(worst, e);
        sum += e;
      }
      if (worst > 2) {
        ++d.over2;
        std::printf("  pixel (%d, %d) off by %d/255\n", x, y, worst);
      }
      ++d.pixels;
    }
  d.mean = sum / (3.0 * d.pixels);
  return d;
}

// The image criteria: no pixel NaN or black where 3dla's is not, fewer than
// 0.05% of the pixels off by more than 2/255 in any channel, mean absolute
// difference below 0.1/255.
void expect_identical_images(const rt::Image& ref, const rt::Image& img) {
  constexpr double over2_fraction = 0.0005, mean = 0.1;
  Diff d = compare(ref, img);
  std::printf("  pixels %d, NaN/black where 3dla is not %d, over 2/255 %d (%.4f%%), mean |diff| %.5f/255\n", d.pixels,
              d.nan_or_black, d.over2, 100.0 * d.over2 / d.pixels, d.mean);
  EXPECT_EQ(d.nan_or_black, 0);
  EXPECT_LT(d.over2, over2_fraction * d.pixels);
  EXPECT_LT(d.mean, mean);
}

using Spec = rt::GA3D<double, e3ga::impl<double>::specialized>;
using Gen = rt::GA3D<double, e3ga::impl<double>::generic>;
using SpecF = rt::GA3D<float, e3ga::impl<float>::specialized>;
using GenF = rt::GA3D<float, e3ga::impl<float>::generic>;

template <class M>
const rt::Image& la() {
  static rt::Image img = render<M>();
  return img;
}

TEST(GA3DRender, SpecializedDoubleMatches3DLA) { expect_identical_images(la<rt::LA3D<double>>(), render<Spec>()); }
TEST(GA3DRender, GenericDoubleMatches3DLA) { expect_identical_images(la<rt::LA3D<double>>(), render<Gen>()); }
// In float, against 3dla's float render, with the same criteria.
TEST(GA3DRender, SpecializedFloatMatches3DLAFloat) { expect_identical_images(la<rt::LA3D<float>>(), render<SpecF>()); }
TEST(GA3DRender, GenericFloatMatches3DLAFloat) { expect_identical_images(la<rt::LA3D<float>>(), render<GenF>()); }

// The prepass replays to the identical image in the model too.
TEST(GA3DRender, PrepassGivesTheIdenticalImage) {
  rt::RenderSettings rs;
  rs.width = scene().desc.width;
  rs.height = scene().desc.height;
  rs.max_depth = scene().desc.max_depth;
  rt::Renderer<Spec> r(scene(), rs);
  rt::Image direct, replayed;
  r.render(direct, 2);
  r.prepass(2);
  r.render(replayed, 2);
  EXPECT_TRUE(direct.rgb == replayed.rgb);
}

// The specialized implementation takes no generic fallback anywhere: scene
// set-up (transforms, triangles, BSP planes), BSP traversal, the prepass and
// the replayed render, in both float types.
template <class M>
void expect_no_fallbacks() {
  e3ga::reset_fallbacks();
  rt::RenderSettings rs;
  rs.width = scene().desc.width;
  rs.height = scene().desc.height;
  rs.max_depth = scene().desc.max_depth;
  rt::Renderer<M> r(scene(), rs);
  rt::Image img;
  r.render(img, 1);
  r.prepass(1);
  r.render(img, 1);
  EXPECT_EQ(e3ga::fallback_total(), 0u);
  for (const auto& f : e3ga::fallback_report())
    if (f.count) ADD_FAILURE() << "fallback " << f.function << "(" << f.arguments << ") x" << f.count;
}
TEST(GA3DRender, NoFallbacksInTheSpecializedDoubleRender) { expect_no_fallbacks<Spec>(); }
TEST(GA3DRender, NoFallbacksInTheSpecializedFloatRender) { expect_no_fallbacks<SpecF>(); }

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
