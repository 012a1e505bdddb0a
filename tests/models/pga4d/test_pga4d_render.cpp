// Whole renders of tests/raytracer/data/small.scene by the 3D projective GA model, in
// both implementations, against 3D LA's (the "identical images"
// criteria, measured by rt_image_compare), and no generic fallback in the
// specialized implementation.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "assets/image.hpp"
#include "core/render.hpp"
#include "core/scene.hpp"
#include "models/pga4d.hpp"
#include "models/la3d.hpp"
#include "tools/image_compare.hpp"

namespace {

const rt::LoadedScene& scene() {
  static rt::LoadedScene s = rt::load_scene(rt::parse_scene_file(std::string(RT_TEST_DATA_DIR) + "/small.scene"));
  return s;
}

template <class M>
rt::Renderer<M> make() {
  rt::RenderSettings rs;
  rs.width = scene().desc.width;
  rs.height = scene().desc.height;
  rs.max_depth = scene().desc.max_depth;
  return rt::Renderer<M>(scene(), rs);
}

template <class M>
rt::Image render(int threads = 2) {
  rt::Image img;
  make<M>().render(img, threads);
  return img;
}

const rt::Image& la_double() {
  static rt::Image img = render<rt::LA3D<double>>();
  return img;
}

// The image criteria: no pixel NaN or black where 3dla's is not, fewer than
// 0.05% of the pixels off by more than 2/255 in any channel, mean absolute
// difference below 0.1/255.
void expect_identical_images(const rt::Image& ref, const rt::Image& img) {
  constexpr double over2 = 0.0005, mean = 0.1;
  rt::ImageDiff d = rt::compare_images(ref, img);
  std::printf(
      "  pixels %zu, NaN/black where 3dla is not %zu, over 2/255 %zu (%.4f%%), mean |diff| %.5f/255, max %.0f/255\n",
      d.pixels, d.nan_or_black_where_reference_is_not, d.pixels_over_2_of_255, 100 * d.fraction_over_2_of_255(),
      d.mean_abs_diff, d.max_abs_diff);
  EXPECT_EQ(d.nan_or_black_where_reference_is_not, 0u);
  EXPECT_LT(d.fraction_over_2_of_255(), over2);
  EXPECT_LT(d.mean_abs_diff, mean);
}

using SpecD = rt::PGA4D<double, p3ga::impl<double>::specialized>;
using GenD = rt::PGA4D<double, p3ga::impl<double>::generic>;
using SpecF = rt::PGA4D<float, p3ga::impl<float>::specialized>;
using GenF = rt::PGA4D<float, p3ga::impl<float>::generic>;

TEST(PGA4DRender, SpecializedDoubleMatches3DLA) { expect_identical_images(la_double(), render<SpecD>()); }
TEST(PGA4DRender, GenericDoubleMatches3DLA) { expect_identical_images(la_double(), render<GenD>()); }

// Float against 3dla in float, with the same criteria (small.scene has no
// coplanar faces, so no first hit is a tie decided by the last bit; measured:
// not one pixel off by more than 2/255).
const rt::Image& la_float() {
  static rt::Image img = render<rt::LA3D<float>>();
  return img;
}
TEST(PGA4DRender, SpecializedFloatMatches3DLAFloat) { expect_identical_images(la_float(), render<SpecF>()); }
TEST(PGA4DRender, GenericFloatMatches3DLAFloat) { expect_identical_images(la_float(), render<GenF>()); }

// The prepass replays to the identical image (the same function on the same line).
TEST(PGA4DRender, PrepassGivesTheIdenticalImage) {
  auto r = make<SpecD>();
  rt::Image direct, replayed;
  r.render(direct, 2);
  r.prepass(2);
  r.render(replayed, 2);
  EXPECT_EQ(direct.rgb, replayed.rgb);
}

// The specialized implementation renders without a single generic fallback
// (every function it calls is in algebras/p3ga.gaspec), in both float types,
// with and without the prepass.
TEST(PGA4DRender, SpecializedTakesNoFallback) {
  p3ga::reset_fallbacks();
  {
    auto r = make<SpecD>();
    rt::Image img;
    r.render(img, 2);
    r.prepass(2);
    r.render(img, 2);
    render<SpecF>();
    // and every function of the model once more, including those the core
    // does not call (apply to a plane)
    using M = SpecD;
    auto T = M::transform(rt::Motion::rotation({1, 2, 3}, 0.7));
    auto a = M::apply(T, M::point(1, 2, 3)), b = M::point(-1, 0.5, 2), c = M::point(0, -1, 1);
    auto p = M::apply(T, M::plane(a, M::rotate(T, M::direction(0, 0, 1))));
    auto l = M::apply(T, M::line(b, a));
    auto tri = M::triangle(a, b, c);
    rt::TriangleHit<M> h;
    double t0, t1;
    M::Line out;
    (void)M::cross(l, p), (void)M::intersect(l, tri, 0, 1e30, h), (void)M::intersect(l, M::sphere(c, 2), t0, t1);
    (void)M::reflect(l, p, a), (void)M::refract(l, M::plane_of(tri), a, 1.3, out);
    (void)M::cos_angle(l, p), (void)M::cos_angle(l, l), (void)M::distance(a, b), (void)M::signed_distance(c, p);
    (void)M::blend(M::direction(1, 0, 0), M::direction(0, 1, 0), M::direction(0, 0, 1), 1, 2, 3);
  }
  for (const auto& f : p3ga::fallback_report())
    EXPECT_EQ(f.count, 0u) << f.function << "(" << f.arguments << ") fell back " << f.count << " times";
  EXPECT_EQ(p3ga::fallback_total(), 0u);
  // ... while the generic implementation is, by construction, all generic
  // (its calls are on mv and are not fallbacks either).
  render<GenD>();
  EXPECT_EQ(p3ga::fallback_total(), 0u);
}

}  // namespace
