// Our side of bench_klein (bench/klein/), without klein: every function of
// bench/klein/pga_klein.gaspec in float, specialized and generic, against
// the brute-force reference built from the metric alone; and the
// operations of bench/klein/ours.hpp that compose them (the meet of three
// planes, a point's projection on a plane, the join of two points) against
// 3D linear algebra, on seeded random inputs.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "generated_checks.hpp"
#include "ours.hpp"
#include "pga_klein_testing.hpp"

namespace {

namespace o = klein_bench::ours;

struct Tables {
  static constexpr int dimension = pga_klein::dimension;
  static constexpr const int* blade_at = pga_klein::blade_at;
};

TEST(klein_ours, EveryFunctionMatchesTheReference) {
  const checks::Ref ref({{0, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}});
  checks::check_all_functions<Tables, pga_klein::f32::mv, float>(ref, pga_klein::f32::testing::entries, 5e-4);
}

struct Vec {
  double x, y, z;
};
double dot(Vec a, Vec b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec cross(Vec a, Vec b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
// A point's Euclidean position, a plane's normal n and offset d (n . x + d = 0).
Vec position(const o::point& p) { return {p.e0_e3_e2 / p.e1_e2_e3, p.e0_e1_e3 / p.e1_e2_e3, p.e0_e2_e1 / p.e1_e2_e3}; }
Vec normal(const o::plane& p) { return {p.e1, p.e2, p.e3}; }

struct Random {
  std::mt19937 rng{2024};
  std::uniform_real_distribution<float> u{-1, 1};
  o::point point() { return {u(rng), u(rng), u(rng), 1}; }
  o::plane plane() { return {u(rng), u(rng), u(rng), u(rng)}; }
};

// The meet of three planes: the point on all three (their equations hold),
// where they are far from parallel.
TEST(klein_ours, MeetOfThreePlanesIsOnEach) {
  Random r;
  int checked = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const o::plane a = r.plane(), b = r.plane(), c = r.plane();
    const double volume = std::abs(dot(normal(a), cross(normal(b), normal(c))));
    if (volume < 0.1) continue;
    const Vec x = position(o::meet(a, b, c));
    for (const o::plane& p : {a, b, c}) EXPECT_NEAR(dot(normal(p), x) + p.e0, 0, 1e-4 / volume) << trial;
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

// The projection of x on plane p: x - (n . x + d) n / |n|^2.
TEST(klein_ours, ProjectionIsTheNearestPointOfThePlane) {
  Random r;
  for (int trial = 0; trial < 200; ++trial) {
    const o::point x = r.point();
    const o::plane p = r.plane();
    const Vec n = normal(p), px = position(x);
    if (dot(n, n) < 0.1) continue;
    const double t = (dot(n, px) + p.e0) / dot(n, n);
    const Vec got = position(o::project(x, p)), expected{px.x - t * n.x, px.y - t * n.y, px.z - t * n.z};
    EXPECT_NEAR(got.x, expected.x, 1e-5) << trial;
    EXPECT_NEAR(got.y, expected.y, 1e-5) << trial;
    EXPECT_NEAR(got.z, expected.z, 1e-5) << trial;
  }
}

// The join of points a and b: direction b - a on (e23, e31, e12) and moment
// a x b on (e01, e02, e03), klein's orientation (docs/spec-format.md, rp).
TEST(klein_ours, JoinOfTwoPointsIsTheirLine) {
  Random r;
  for (int trial = 0; trial < 200; ++trial) {
    const o::point a = r.point(), b = r.point();
    const Vec pa = position(a), pb = position(b), m = cross(pa, pb);
    const o::line l = o::join(a, b);
    EXPECT_NEAR(l.e2_e3, pb.x - pa.x, 1e-6);
    EXPECT_NEAR(l.e3_e1, pb.y - pa.y, 1e-6);
    EXPECT_NEAR(l.e1_e2, pb.z - pa.z, 1e-6);
    EXPECT_NEAR(l.e0_e1, m.x, 1e-6);
    EXPECT_NEAR(l.e0_e2, m.y, 1e-6);
    EXPECT_NEAR(l.e0_e3, m.z, 1e-6);
  }
}

}  // namespace
