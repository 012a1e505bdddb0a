// Whole renders of tests/raytracer/data/small.scene: the prepass gives the
// identical image, 1 and 2 threads give the identical image, the image
// matches the stored reference, and a cancelled tile stops.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "assets/image.hpp"
#include "core/render.hpp"
#include "core/scene.hpp"
#include "instances/3dla.hpp"

namespace {

const std::string kScene = std::string(RT_TEST_DATA_DIR) + "/small.scene";

const rt::LoadedScene& scene() {
  static rt::LoadedScene s = rt::load_scene(rt::parse_scene_file(kScene));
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

bool same(const rt::Image& a, const rt::Image& b) {
  return a.width == b.width && a.height == b.height && a.rgb == b.rgb;  // bit for bit
}

TEST(Render, PrepassGivesTheIdenticalImage) {
  using M = rt::LA3D<double>;
  auto r = make<M>();
  rt::Image direct, replayed;
  rt::RayCounts c1 = r.render(direct, 2);
  rt::RayCounts c0 = r.prepass(2);
  ASSERT_TRUE(r.has_prepass());
  rt::RayCounts c2 = r.render(replayed, 2);
  EXPECT_TRUE(same(direct, replayed));
  EXPECT_EQ(c1.total(), c2.total());
  EXPECT_EQ(c0.total(), c2.total());
  EXPECT_EQ(c1.shadow, c2.shadow);
  EXPECT_GT(c1.refracted, 0u);
  EXPECT_GT(c1.reflected, 0u);
}

TEST(Render, PrepassGivesTheIdenticalImageInFloat) {
  using M = rt::LA3D<float>;
  auto r = make<M>();
  rt::Image direct, replayed;
  r.render(direct, 2);
  r.prepass(1);
  r.render(replayed, 2);
  EXPECT_TRUE(same(direct, replayed));
}

TEST(Render, OneAndTwoThreadsGiveTheIdenticalImage) {
  using M = rt::LA3D<double>;
  auto r = make<M>();
  rt::Image one, two, three;
  r.render(one, 1);
  r.render(two, 2);
  r.render(three, 3);
  EXPECT_TRUE(same(one, two));
  EXPECT_TRUE(same(one, three));
}

TEST(Render, TileByTileWithCancel) {
  using M = rt::LA3D<double>;
  auto r = make<M>();
  rt::Image full, tiles = rt::make_image(r.settings().width, r.settings().height);
  r.render(full, 1);
  std::atomic<bool> cancel{false};
  rt::RayCounts c;
  for (const auto& t : r.tiles()) ASSERT_TRUE(r.render_tile(t, tiles, &cancel, c));
  EXPECT_TRUE(same(full, tiles));
  cancel = true;
  EXPECT_FALSE(r.render_tile(r.tiles()[0], tiles, &cancel, c));
}

// Stated tolerance against the stored reference (rendered by 3dla, double):
// every channel within 3/255, and at most 1% of the pixels off by more than
// 1/255 (room for another compiler's or libm's last bits).
TEST(Render, MatchesTheStoredReference) {
  using M = rt::LA3D<double>;
  auto r = make<M>();
  rt::Image img;
  r.render(img, 2);
  if (const char* out = std::getenv("RT_WRITE_REFERENCE")) rt::write_png(out, img);
  rt::Image ref = rt::read_png(std::string(RT_TEST_DATA_DIR) + "/small-3dla.png");
  ASSERT_EQ(ref.width, img.width);
  ASSERT_EQ(ref.height, img.height);
  int off = 0;
  double worst = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      double d = 0;
      for (int k = 0; k < 3; ++k) {
        ASSERT_FALSE(std::isnan(img.at(x, y)[k]));
        double v = std::floor(std::clamp(img.at(x, y)[k], 0.f, 1.f) * 255 + 0.5f) / 255;
        d = std::max(d, std::abs(v - ref.at(x, y)[k]));
      }
      worst = std::max(worst, d);
      if (d > 1.5 / 255) ++off;
    }
  EXPECT_LE(worst, 3.5 / 255);
  EXPECT_LE(off, img.width * img.height / 100);
}

TEST(Render, FloatIsCloseToDouble) {
  rt::Image d, f;
  make<rt::LA3D<double>>().render(d, 2);
  make<rt::LA3D<float>>().render(f, 2);
  int off = 0;
  for (std::size_t i = 0; i < d.rgb.size(); ++i) {
    ASSERT_FALSE(std::isnan(f.rgb[i]));
    if (std::abs(d.rgb[i] - f.rgb[i]) > 2.0 / 255) ++off;
  }
  EXPECT_LE(off, int(d.rgb.size() / 50));
}

}  // namespace

namespace {

// Degenerate triangles (the teapot's poles) are dropped at load and counted;
// none is left to be hit, and no render pixel is NaN.
TEST(Render, DegenerateTrianglesAreDroppedAndNeverHit) {
  const rt::LoadedScene& s = scene();
  EXPECT_EQ(s.dropped_total(), 8u * 3u);  // teapot at 3 subdivisions: 8 per subdivision
  for (const rt::Mesh& m : s.meshes)
    for (const auto& t : m.triangles) EXPECT_GT(rt::triangle_double_area(m, t), 0);
  // A degenerate triangle kept on purpose is never hit by any primary ray.
  using M = rt::LA3D<double>;
  auto r = make<M>();
  M::Point p = M::point(0.5, 1, 0);
  M::Triangle degenerate = M::triangle(p, M::point(1, 2, 0), M::point(1.5, 3, 0));  // collinear
  rt::TriangleHit<M> h;
  for (int y = 0; y < r.settings().height; ++y)
    for (int x = 0; x < r.settings().width; ++x)
      ASSERT_FALSE(M::intersect(r.primary_ray(x, y), degenerate, 0, 1e30, h));
}

}  // namespace

namespace {

// A camera up vector too small to square (denormal) still gives its direction.
TEST(Render, DenormalCameraUpIsADirection) {
  using M = rt::LA3D<double>;
  auto render_with_up = [](rt::Vec3d up) {
    rt::SceneDesc d = scene().desc;
    d.camera.up = up;
    rt::LoadedScene s = scene();
    s.desc = d;
    rt::RenderSettings rs;
    rs.width = 32, rs.height = 24, rs.max_depth = 2;
    rt::Renderer<M> r(s, rs);
    rt::Image image;
    r.render(image, 1);
    return image;
  };
  rt::Image tiny = render_with_up({1e-320, 0, 0}), unit = render_with_up({1, 0, 0});
  EXPECT_TRUE(same(tiny, unit));
  const rt::CameraFrame f = rt::camera_frame(scene().desc.camera);
  EXPECT_NEAR(f.up[1], 1, 0.1);
}

}  // namespace
