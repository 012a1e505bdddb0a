#include <gtest/gtest.h>

#include <cmath>

#include "assets/primitives.hpp"
#include "test_support.hpp"

namespace rt {
namespace {

TEST(Sphere, ClosedOutwardAndOnTheSurface) {
  const Mesh sphere = make_sphere(2.0, 12, 24);
  EXPECT_EQ(sphere.triangles.size(), 2u * 24 * (12 - 1));
  test::expect_well_formed(sphere);
  test::expect_closed(sphere);
  for (std::size_t v = 0; v < sphere.positions.size(); ++v) {
    const Vec3d& p = sphere.positions[v];
    EXPECT_NEAR(detail::length(p), 2.0, 1e-12);
    EXPECT_GT(detail::dot(sphere.normals[v], p), 0);
  }
  for (const auto& t : sphere.triangles) {
    const Vec3d& p = sphere.positions[t[0]];
    EXPECT_GT(detail::dot(test::face_normal(sphere, t), p), 0);
  }
}

TEST(Sphere, RejectsBadArguments) {
  EXPECT_THROW(make_sphere(0, 8, 8), std::invalid_argument);
  EXPECT_THROW(make_sphere(1, 1, 8), std::invalid_argument);
  EXPECT_THROW(make_sphere(1, 8, 2), std::invalid_argument);
}

TEST(Box, FlatShadedClosedAndOutward) {
  const Mesh box = make_box({1, 2, 3});
  EXPECT_EQ(box.positions.size(), 24u);
  EXPECT_EQ(box.triangles.size(), 12u);
  test::expect_well_formed(box);
  test::expect_closed(box);
  for (const auto& t : box.triangles) {
    const Vec3d n = test::face_normal(box, t);
    const Vec3d& p = box.positions[t[0]];
    EXPECT_GT(detail::dot(n, p), 0);
    for (uint32_t v : t) EXPECT_EQ(box.normals[v], box.normals[t[0]]);  // flat
  }
}

// A double-walled drinking glass: outer wall up, rim, inner wall down, inner
// bottom to the axis, then the axis stretch back to the outer bottom.
const std::vector<Vec2d> glass_profile = {
    {0.0, 0.0},  {1.0, 0.0},  {1.05, 1.0}, {1.1, 2.0}, {1.15, 3.0},  // outer bottom, outer wall
    {1.05, 3.0},                                                     // rim
    {1.0, 2.0},  {0.95, 1.0}, {0.9, 0.3},                            // inner wall
    {0.0, 0.3},                                                      // inner bottom
};

TEST(Lathe, GlassIsClosedWithOutwardNormals) {
  const Mesh glass = make_lathe(glass_profile, 32, true);
  test::expect_well_formed(glass);
  test::expect_closed(glass);
  // The outer wall's normals point away from the axis, the inner wall's toward it.
  for (std::size_t v = 0; v < glass.positions.size(); ++v) {
    const Vec3d& p = glass.positions[v];
    const double radial = p[0] * glass.normals[v][0] + p[2] * glass.normals[v][2];
    if (p[1] > 0.5 && p[1] < 2.5) {
      const double r = std::hypot(p[0], p[2]);
      if (r > 1.02) {
        EXPECT_GT(radial, 0) << "outer wall at height " << p[1];
      } else {
        EXPECT_LT(radial, 0) << "inner wall at height " << p[1];
      }
    }
  }
}

TEST(Lathe, ProfileDirectionDoesNotMatterWhenClosed) {
  std::vector<Vec2d> reversed(glass_profile.rbegin(), glass_profile.rend());
  const Mesh a = make_lathe(glass_profile, 16, true), b = make_lathe(reversed, 16, true);
  EXPECT_EQ(a.triangles.size(), b.triangles.size());
  test::expect_well_formed(b);
  test::expect_closed(b);
}

TEST(Lathe, OpenCylinderHasTwoBoundaryLoops) {
  const Mesh tube = make_lathe({{1, 0}, {1, 1}, {1, 2}}, 12, false);
  test::expect_well_formed(tube);
  int boundary = 0;
  for (const auto& [edge, count] : test::edge_use_by_position(tube)) boundary += count == 1;
  EXPECT_EQ(boundary, 2 * 12);
  for (std::size_t v = 0; v < tube.positions.size(); ++v)
    EXPECT_NEAR(tube.normals[v][0] * tube.positions[v][0] + tube.normals[v][2] * tube.positions[v][2], 1.0, 1e-12);
}

TEST(Lathe, SharpCornersGetCreasesSmoothBendsDoNot) {
  // Cylinder with flat caps: the 90 degree corners must not average normals.
  const Mesh can = make_lathe({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 8, false);
  test::expect_closed(can);
  for (std::size_t v = 0; v < can.normals.size(); ++v) {
    const Vec3d& n = can.normals[v];
    const bool axial = std::abs(std::abs(n[1]) - 1) < 1e-12, radial = std::abs(n[1]) < 1e-12;
    EXPECT_TRUE(axial || radial) << "normal (" << n[0] << ", " << n[1] << ", " << n[2] << ")";
  }
}

TEST(Lathe, RejectsBadProfiles) {
  EXPECT_THROW(make_lathe({{1, 0}}, 8, false), std::invalid_argument);
  EXPECT_THROW(make_lathe({{-1, 0}, {1, 1}}, 8, false), std::invalid_argument);
  EXPECT_THROW(make_lathe({{0, 0}, {0, 1}}, 8, false), std::invalid_argument);
  EXPECT_THROW(make_lathe({{1, 0}, {1, 1}}, 2, false), std::invalid_argument);
}

TEST(DegenerateTriangles, RepeatedIndicesAndCoincidentPointsAreDropped) {
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0}, {2, 0, 0}};
  mesh.normals.assign(5, {0, 0, 1});
  mesh.uvs.assign(5, {0, 0});
  mesh.triangles = {{0, 1, 2}, {0, 0, 1}, {0, 3, 1}, {0, 1, 4}};  // good, repeated, coincident, collinear
  EXPECT_EQ(drop_degenerate_triangles(mesh), 3u);
  ASSERT_EQ(mesh.triangles.size(), 1u);
  EXPECT_EQ(mesh.triangles[0], (std::array<uint32_t, 3>{0, 1, 2}));
}

}  // namespace
}  // namespace rt
