#pragma once
// What the models' render tests share: tests/raytracer/data/small.scene
// rendered by a model (with or without the prepass), 3D LA's image of it in
// each float type, the "identical images" criteria (rt_image_compare), and
// the check that a specialized implementation takes no generic fallback.
//
// small.scene has no coplanar faces: the glass and the teapot stand 1 mm off
// the table top, so no first hit is a tie between two faces (which the tree
// would resolve the same in every model anyway: core/bsp.hpp, replaces()).
// The criteria hold as stated, in double and in float (measured: not one
// pixel off by more than 2/255; in double the 8-bit images are identical).
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "assets/image.hpp"
#include "core/model.hpp"
#include "core/motion.hpp"
#include "core/render.hpp"
#include "core/scene.hpp"
#include "instances/3dla.hpp"
#include "tools/image_compare.hpp"

namespace rt::test {

inline const LoadedScene& small_scene() {
  static const LoadedScene s = load_scene(parse_scene_file(std::string(RT_TEST_DATA_DIR) + "/small.scene"));
  return s;
}

template <Model M>
Renderer<M> small_renderer() {
  RenderSettings rs;
  rs.width = small_scene().desc.width;
  rs.height = small_scene().desc.height;
  rs.max_depth = small_scene().desc.max_depth;
  return Renderer<M>(small_scene(), rs);
}

// The scene rendered by M on two threads, after the prepass if asked (which
// the render then replays, without the tree).
template <Model M>
Image render_small(bool prepass = false) {
  Renderer<M> r = small_renderer<M>();
  if (prepass) r.prepass(2);
  Image img;
  r.render(img, 2);
  return img;
}

// 3D LA's image in float type F, rendered once.
template <class F>
const Image& la3d_small() {
  static const Image img = render_small<LA3D<F>>();
  return img;
}

// The image criteria: no pixel NaN or black where 3dla's is not, fewer than
// 0.05% of the pixels off by more than 2/255 in any channel, mean absolute
// difference below 0.1/255.
inline void expect_identical_images(const Image& ref, const Image& img) {
  ImageDiff d = compare_images(ref, img);
  std::printf(
      "  pixels %zu, NaN/black where 3dla is not %zu, over 2/255 %zu (%.4f%%), mean |diff| %.5f/255, max %.0f/255\n",
      d.pixels, d.nan_or_black_where_reference_is_not, d.pixels_over_2_of_255, 100 * d.fraction_over_2_of_255(),
      d.mean_abs_diff, d.max_abs_diff);
  EXPECT_EQ(d.nan_or_black_where_reference_is_not, 0u);
  EXPECT_LT(d.fraction_over_2_of_255(), 0.0005);
  EXPECT_LT(d.mean_abs_diff, 0.1);
}

// M's image equals 3D LA's in M's float type by the criteria.
template <Model M>
void expect_matches_la3d() {
  expect_identical_images(la3d_small<typename M::Scalar>(), render_small<M>());
}

// The prepass replays to the identical image (the same function on the same line).
template <Model M>
void expect_prepass_identical() {
  Renderer<M> r = small_renderer<M>();
  Image direct, replayed;
  r.render(direct, 2);
  r.prepass(2);
  r.render(replayed, 2);
  EXPECT_EQ(direct.rgb, replayed.rgb);
}

// Every function of the Model concept once, including those the core does
// not call on small.scene (apply to a plane).
template <Model M>
void call_every_model_function() {
  auto T = M::transform(Motion::rotation({1, 2, 3}, 0.7));
  auto a = M::apply(T, M::point(1, 2, 3)), b = M::point(-1, 0.5, 2), c = M::point(0, -1, 1);
  auto p = M::apply(T, M::plane(a, M::rotate(T, M::direction(0, 0, 1))));
  auto l = M::apply(T, M::line(b, a));
  auto tri = M::triangle(a, b, c);
  TriangleHit<M> h;
  typename M::Scalar t0, t1;
  typename M::Line out;
  (void)M::cross(l, p), (void)M::intersect(l, tri, 0, 1e30, h), (void)M::intersect(l, M::sphere(c, 2), t0, t1);
  (void)M::reflect(l, p, a), (void)M::refract(l, M::plane_of(tri), a, 1.3, out);
  (void)M::cos_angle(l, p), (void)M::cos_angle(l, l), (void)M::distance(a, b), (void)M::signed_distance(c, p);
  (void)M::blend(M::direction(1, 0, 0), M::direction(0, 1, 0), M::direction(0, 0, 1), 1, 2, 3);
}

// The specialized implementations Ms of one algebra render (with and without
// the prepass) and run every model function without a single generic
// fallback: reset, total and report are the algebra's fallback counters
// (ALGEBRA::reset_fallbacks, fallback_total, fallback_report).
template <Model... Ms, class Reset, class Total, class Report>
void expect_no_fallbacks(Reset reset, Total total, Report report) {
  reset();
  ((render_small<Ms>(), render_small<Ms>(true), call_every_model_function<Ms>()), ...);
  for (const auto& f : report())
    EXPECT_EQ(f.count, 0u) << f.function << "(" << f.arguments << ") fell back " << f.count << " times";
  EXPECT_EQ(total(), 0u);
}

}  // namespace rt::test
