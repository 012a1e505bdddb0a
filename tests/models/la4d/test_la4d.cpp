// The 4D LA model (raytracer/models/la4d.hpp) against the 3D LA baseline:
// every geometric computation on seeded random inputs, and the degenerate
// and near-degenerate cases, with the same verdicts.
//
// Tolerance, "relative": |a - b| <= tol * max(|b|, s), where s is the size of
// the inputs: 10 for coordinates, parameters and distances (the inputs are
// drawn in [-10, 10]^3), 1 for unit directions, cosines and barycentric
// weights. tol = 1e-9 in double (measured worst: 3e-13, the barycentric
// weights of sliver triangles); in float tol = 2e-4 (measured worst: 6e-5,
// the same weights; float's unit round-off is 6e-8 and both models lose up
// to ~10^3 of it on these inputs). Each test prints its worst case.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "../traversal_checks.hpp"
#include "../motion_chains.hpp"
#include "core/model.hpp"
#include "models/la3d.hpp"
#include "models/la4d.hpp"

namespace {

static_assert(rt::Model<rt::LA4D<double>>);
static_assert(rt::Model<rt::LA4D<float>>);

template <class F>
struct Fixture : ::testing::Test {
  using LA3 = rt::LA3D<F>;
  using LA4 = rt::LA4D<F>;
  static constexpr double tol = sizeof(F) >= 8 ? 1e-9 : 2e-4;
  static constexpr double S = 10;  // size of coordinates
  std::mt19937_64 rng{20031205};

  double uni(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  std::array<F, 3> coords(double r = 10) { return {F(uni(-r, r)), F(uni(-r, r)), F(uni(-r, r))}; }
  std::array<F, 3> unit_coords() {
    for (;;) {
      auto c = coords(1);
      double n = std::sqrt(double(c[0]) * c[0] + double(c[1]) * c[1] + double(c[2]) * c[2]);
      if (n > 0.1 && n <= 1) return {F(c[0] / n), F(c[1] / n), F(c[2] / n)};
    }
  }
  rt::Motion motion() {
    auto a = unit_coords();
    rt::Motion r = rt::Motion::rotation({a[0], a[1], a[2]}, uni(-3.2, 3.2));
    r.t = {uni(-10, 10), uni(-10, 10), uni(-10, 10)};
    return r;
  }

  // The same primitive in both models.
  struct Pt {
    typename LA3::Point p3;
    typename LA4::Point p4;
  };
  struct Ln {
    typename LA3::Line l3;
    typename LA4::Line l4;
  };
  struct Pl {
    typename LA3::Plane p3;
    typename LA4::Plane p4;
  };
  Pt point(const std::array<F, 3>& c) { return {LA3::point(c[0], c[1], c[2]), LA4::point(c[0], c[1], c[2])}; }
  Pt point() { return point(coords()); }
  Ln line(const Pt& a, const Pt& b) { return {LA3::line(a.p3, b.p3), LA4::line(a.p4, b.p4)}; }
  Ln line() {
    for (;;) {
      Pt a = point(), b = point();
      if (LA3::distance(a.p3, b.p3) > 0.5) return line(a, b);
    }
  }
  Pl plane(const Pt& at, const std::array<F, 3>& n) {
    return {LA3::plane(at.p3, LA3::direction(n[0], n[1], n[2])), LA4::plane(at.p4, LA4::direction(n[0], n[1], n[2]))};
  }
  Pl plane() { return plane(point(), unit_coords()); }

  // ---- comparisons ----
  double worst = 0;  // largest relative difference seen, printed after each test
  void TearDown() override { std::printf("  worst relative difference %.3g (tolerance %.0e)\n", worst, tol); }
  void close(double a, double b, double s, const char* what) {
    double rel = std::abs(a - b) / std::max(std::abs(b), s);
    worst = std::max(worst, rel);
    EXPECT_LE(rel, tol) << what << ": " << a << " vs " << b;
  }
  void close(const typename LA4::Vec3& a, const typename LA3::Vec& b, double s, const char* what) {
    close(a.x, b.x, s, what), close(a.y, b.y, s, what), close(a.z, b.z, s, what);
  }
  void same_point(const typename LA4::Point& a, const typename LA3::Point& b, const char* what) {
    EXPECT_EQ(a.w, F(1)) << what;
    close(a.xyz, b, S, what);
  }
  void same_direction(const typename LA4::Direction& a, const typename LA3::Direction& b, const char* what) {
    EXPECT_EQ(a.w, F(0)) << what;
    close(a.xyz, b, 1, what);
  }
  // Same direction, same reference point, and consistent Plücker coordinates.
  void same_line(const typename LA4::Line& a, const typename LA3::Line& b, const char* what) {
    close(a.u, b.u, 1, what);
    same_point(a.q, b.q, what);
    auto m = LA4::cross_product(a.u, a.q.xyz);
    close(a.v.x, m.x, S, what), close(a.v.y, m.y, S, what), close(a.v.z, m.z, S, what);
  }
  void same_plane(const typename LA4::Plane& a, const typename LA3::Plane& b, const char* what) {
    close(a.n, b.n, 1, what);
    close(a.delta, b.delta, S, what);
  }
};

using Precisions = ::testing::Types<double, float>;
template <class F>
using LA4D = Fixture<F>;
TYPED_TEST_SUITE(LA4D, Precisions);

constexpr int kRuns = 2000;

TYPED_TEST(LA4D, Primitives) {
  using L3 = typename TestFixture::LA3;
  using L4 = typename TestFixture::LA4;
  using F = TypeParam;
  for (int i = 0; i < kRuns; ++i) {
    auto a = this->point(), b = this->point(), c = this->point();
    this->same_point(a.p4, a.p3, "point");
    auto co4 = L4::coordinates(a.p4), co3 = L3::coordinates(a.p3);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(co4[k], co3[k]);
    auto l = this->line(a, b);
    this->same_line(l.l4, l.l3, "line(a, b)");
    auto p = this->plane();
    this->same_plane(p.p4, p.p3, "plane(at, n)");
    auto t3 = L3::triangle(a.p3, b.p3, c.p3);
    auto t4 = L4::triangle(a.p4, b.p4, c.p4);
    if (L3::plane_of(t3).n.x == L3::plane_of(t3).n.x) this->same_plane(L4::plane_of(t4), L3::plane_of(t3), "plane_of");
    auto d = this->unit_coords(), e = this->unit_coords(), f = this->unit_coords();
    F w[3] = {F(this->uni(-2, 2)), F(this->uni(-2, 2)), F(this->uni(-2, 2))};
    this->same_direction(L4::blend(L4::direction(d[0], d[1], d[2]), L4::direction(e[0], e[1], e[2]),
                                   L4::direction(f[0], f[1], f[2]), w[0], w[1], w[2]),
                         L3::blend(L3::direction(d[0], d[1], d[2]), L3::direction(e[0], e[1], e[2]),
                                   L3::direction(f[0], f[1], f[2]), w[0], w[1], w[2]),
                         "blend");
  }
}

TYPED_TEST(LA4D, RotationAndTranslation) {
  using L3 = typename TestFixture::LA3;
  using L4 = typename TestFixture::LA4;
  for (int i = 0; i < kRuns; ++i) {
    rt::Motion m = this->motion();
    auto T3 = L3::transform(m);
    auto T4 = L4::transform(m);
    auto q = this->point();
    this->same_point(L4::apply(T4, q.p4), L3::apply(T3, q.p3), "apply(T, point)");
    auto d = this->unit_coords();
    this->same_direction(L4::rotate(T4, L4::direction(d[0], d[1], d[2])),
                         L3::rotate(T3, L3::direction(d[0], d[1], d[2])), "rotate(T, direction)");
    auto l = this->line();
    this->same_line(L4::apply(T4, l.l4), L3::apply(T3, l.l3), "apply(T, line)");
    auto p = this->plane();
    auto p4 = L4::apply(T4, p.p4);
    this->same_plane(p4, L3::apply(T3, p.p3), "apply(T, plane)");
    // M^-T keeps incidence: signed distances are invariant.
    this->close(L4::signed_distance(L4::apply(T4, q.p4), p4), L4::signed_distance(q.p4, p.p4), TestFixture::S,
                "incidence under M, M^-T");
  }
}

TYPED_TEST(LA4D, CrossingParameters) {
  using L3 = typename TestFixture::LA3;
  using L4 = typename TestFixture::LA4;
  using F = TypeParam;
  for (int i = 0; i < kRuns; ++i) {
    auto l = this->line();
    // Random planes, and axis-aligned ones as the BSP makes them.
    auto n = this->unit_coords();
    if (i % 2) n = {F(i % 6 == 1), F(i % 6 == 3), F(i % 6 == 5)};
    auto p = this->plane(this->point(), n);
    auto c3 = L3::cross(l.l3, p.p3);
    auto c4 = L4::cross(l.l4, p.p4);
    double un = L3::cos_angle(l.l3, p.p3);
    if (std::abs(un) < 1e-3) continue;  // ill-conditioned; see the degenerate tests
    this->close(c4.t, c3.t, TestFixture::S, "cross t");
    EXPECT_EQ(c4.positive_first, c3.positive_first);
  }
}

TYPED_TEST(LA4D, TriangleHits) {
  using L3 = typename TestFixture::LA3;
  using L4 = typename TestFixture::LA4;
  using F = TypeParam;
  int hits = 0, compared = 0;
  for (int i = 0; i < 4 * kRuns; ++i) {
    auto a = this->point(), b = this->point(), c = this->point();
    auto t3 = L3::triangle(a.p3, b.p3, c.p3);
    auto t4 = L4::triangle(a.p4, b.p4, c.p4);
    // Aim at a point of the plane with barycentric weights in [-0.2, 1.2].
    double w1 = this->uni(-0.2, 1.2), w2 = this->uni(-0.2, 1.2) * (1 - w1 / 2), w0 = 1 - w1 - w2;
    auto ac = L3::coordinates(a.p3), bc = L3::coordinates(b.p3), cc = L3::coordinates(c.p3);
    std::array<F, 3> aim;
    for (int k = 0; k < 3; ++k) aim[k] = F(w0 * ac[k] + w1 * bc[k] + w2 * cc[k]);
    auto from = this->point();
    if (L3::distance(from.p3, this->point(aim).p3) < 0.5) continue;
    auto l = this->line(from, this->point(aim));
    if (std::abs(L3::cos_angle(l.l3, L3::plane_of(t3))) < 0.05) continue;  // grazing: ill-conditioned
    double margin = std::min({w0, w1, w2});
    if (std::abs(margin) < (sizeof(F) >= 8 ? 1e-6 : 1e-2)) continue;  // on an edge: either verdict
    F tmin = F(0.01), tmax = i % 4 == 0 ? F(this->uni(0, 20)) : std::numeric_limits<F>::infinity();
    rt::TriangleHit<L3> h3;
    rt::TriangleHit<L4> h4;
    bool r3 = L3::intersect(l.l3, t3, tmin, tmax, h3);
    bool r4 = L4::intersect(l.l4, t4, tmin, tmax, h4);
    double tt = L3::cross(l.l3, L3::plane_of(t3)).t;
    if (std::abs(tt - tmin) < 1e-3 || std::abs(tt - tmax) < 1e-3) continue;  // at the range's ends
    ++compared;
    ASSERT_EQ(r4, r3) << "triangle verdict, run " << i;
    if (!r3) continue;
    ++hits;
    this->close(h4.t, h3.t, TestFixture::S, "hit t");
    this->close(h4.b1, h3.b1, 1, "hit b1");
    this->close(h4.b2, h3.b2, 1, "hit b2");
    this->same_point(h4.point, h3.point, "hit point");
  }
  EXPECT_GT(hits, kRuns / 2);
  EXPECT_GT(compared, 2 * kRuns);
}

TYPED_TEST(LA4D, SphereIntervals) {
  using L3 = typename TestFixture::LA3;
  using L4 = typename TestFixture::LA4;
  using F = TypeParam;
  int hits = 0;
  for (int i = 0; i < 2 * kRuns; ++i) {
    auto c = this->point();
    double rho = this->uni(0.3, 6);
    auto s3 = L3::sphere(c.p3, typename TestFixture::LA3::Scalar(rho));
    auto s4 = L4::sphere(c.p4, typename TestFixture::LA4::Scalar(rho));
    // Half the lines aimed within 1.5 radii of the centre.
    auto l = this->line();
    if (i % 2) {
      auto qc = L3::coordinates(c.p3);
      auto o = this->unit_coords();
      double r = this->uni(0, 1.5 * rho);
      auto from = this->point();
      auto to = this->point({F(qc[0] + r * o[0]), F(qc[1] + r * o[1]), F(qc[2] + r * o[2])});
      if (L3::distance(from.p3, to.p3) < 0.5) continue;
      l = this->line(from, to);
    }
    // Closest approach of the line to the centre, by plain numbers.
    auto qc = L3::coordinates(c.p3);
    auto ql = L3::coordinates(l.l3.q);
    double d[3] = {qc[0] - ql[0], qc[1] - ql[1], qc[2] - ql[2]};
    double along = d[0] * l.l3.u.x + d[1] * l.l3.u.y + d[2] * l.l3.u.z;
    double dn2 = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - along * along) / (rho * rho);
    if (std::abs(dn2 - 1) < 1e-3) continue;  // near tangent: see the degenerate tests
    typename L3::Scalar a0 = 0, a1 = 0;
    typename L4::Scalar b0 = 0, b1 = 0;
    bool r3 = L3::intersect(l.l3, s3, a0, a1);
    bool r4 = L4::intersect(l.l4, s4, b0, b1);
    ASSERT_EQ(r4, r3) << "sphere verdict, run " << i;
    if (!r3) continue;
    ++hits;
    this->close(b0, a0, TestFixture::S, "sphere t0");
    this->close(b1, a1, TestFixture::S, "sphere t1");
  }
  EXPECT_GT(hits, kRuns / 4);
}

TYPED_TEST(LA4D, ReflectionAndRefraction) {
  using L3 = typename TestFixture::LA3;
  using L4 = typename TestFixture::LA4;
  using F = TypeParam;
  const F etas[] = {F(1 / 1.5), F(1.5), F(1 / 1.33), F(1.33), F(1)};
  int refracted = 0, tir = 0;
  for (int i = 0; i < kRuns; ++i) {
    auto l = this->line();
    auto p = this->plane();
    auto c = L3::cross(l.l3, p.p3);
    if (!(std::abs(c.t) < 100)) continue;
    // The point where l meets p, as the core would pass it (same coordinates to both).
    auto at3 = L3::madd(l.l3.q, c.t, l.l3.u);
    auto at = this->point({at3.x, at3.y, at3.z});
    this->same_line(L4::reflect(l.l4, p.p4, at.p4), L3::reflect(l.l3, p.p3, at.p3), "reflect");
    F eta = etas[i % 5];
    double nu = L3::cos_angle(l.l3, p.p3);
    double k = 1 - eta * eta + nu * nu * eta * eta;
    if (std::abs(k) < 1e-3) continue;  // near the critical angle: see the degenerate tests
    typename L3::Line o3;
    typename L4::Line o4;
    bool r3 = L3::refract(l.l3, p.p3, at.p3, eta, o3);
    bool r4 = L4::refract(l.l4, p.p4, at.p4, eta, o4);
    ASSERT_EQ(r4, r3) << "refraction verdict, run " << i;
    if (!r3) {
      ++tir;
      continue;
    }
    ++refracted;
    this->same_line(o4, o3, "refract");
  }
  EXPECT_GT(refracted, kRuns / 2);
  EXPECT_GT(tir, kRuns / 50);
}

TYPED_TEST(LA4D, AnglesAndDistances) {
  using L3 = typename TestFixture::LA3;
  using L4 = typename TestFixture::LA4;
  for (int i = 0; i < kRuns; ++i) {
    auto l = this->line(), m = this->line();
    auto p = this->plane();
    auto a = this->point(), b = this->point();
    this->close(L4::cos_angle(l.l4, p.p4), L3::cos_angle(l.l3, p.p3), 1, "cos_angle(line, plane)");
    this->close(L4::cos_angle(l.l4, m.l4), L3::cos_angle(l.l3, m.l3), 1, "cos_angle(line, line)");
    this->close(L4::distance(a.p4, b.p4), L3::distance(a.p3, b.p3), TestFixture::S, "distance");
    this->close(L4::signed_distance(a.p4, p.p4), L3::signed_distance(a.p3, p.p3), TestFixture::S, "signed_distance");
  }
}

// ---- degenerate and near-degenerate cases: the same verdict as 3D LA ----

TYPED_TEST(LA4D, LineParallelToAPlane) {
  using L3 = typename TestFixture::LA3;
  using L4 = typename TestFixture::LA4;
  using F = TypeParam;
  const F inf = std::numeric_limits<F>::infinity();
  for (F y : {F(2), F(-2), F(0)}) {  // above, below, in the plane
    auto l = this->line(this->point({-3, y, 1}), this->point({4, y, -2}));
    auto p = this->plane(this->point({1, 0, 5}), {0, 1, 0});
    auto c3 = L3::cross(l.l3, p.p3);
    auto c4 = L4::cross(l.l4, p.p4);
    EXPECT_EQ(c3.t, inf);
    EXPECT_EQ(c4.t, inf);
    EXPECT_EQ(c4.positive_first, c3.positive_first) << "y = " << y;
    // A triangle in that plane is never hit by the parallel line, not even the one in it.
    auto a = this->point({-5, 0, -5}), b = this->point({5, 0, -5}), c = this->point({0, 0, 5});
    rt::TriangleHit<L3> h3;
    rt::TriangleHit<L4> h4;
    EXPECT_FALSE(L3::intersect(l.l3, L3::triangle(a.p3, b.p3, c.p3), F(-100), inf, h3));
    EXPECT_FALSE(L4::intersect(l.l4, L4::triangle(a.p4, b.p4, c.p4), F(-100), inf, h4));
  }
  // Nearly parallel: a far crossing, on the same side, in both.
  for (double slope : {1e-4, -1e-4, 1e-6, -1e-6}) {
    auto l = this->line(this->point({-3, 1, 0}), this->point({4, F(1 + 7 * slope), 0}));
    auto p = this->plane(this->point({0, 0, 0}), {0, 1, 0});
    auto c3 = L3::cross(l.l3, p.p3);
    auto c4 = L4::cross(l.l4, p.p4);
    EXPECT_EQ(c4.positive_first, c3.positive_first);
    EXPECT_EQ(c4.t > 0, c3.t > 0);
    EXPECT_NEAR(c4.t / c3.t, 1, sizeof(F) >= 8 ? 1e-6 : 0.5);
  }
}

TYPED_TEST(LA4D, LineTangentToOrMissingASphere) {
  using L3 = typename TestFixture::LA3;
  using L4 = typename TestFixture::LA4;
  using F = TypeParam;
  auto c = this->point({1, 2, 3});
  auto s3 = L3::sphere(c.p3, F(2));
  auto s4 = L4::sphere(c.p4, F(2));
  // Distance of the line to the centre, in units of the radius: tangent,
  // just inside, just outside, clearly outside.
  const double e = sizeof(F) >= 8 ? 1e-9 : 1e-3;
  for (double d : {1.0, 1 - e, 1 + e, 1.5, 0.0}) {
    F off = F(2 * d);
    auto l = this->line(this->point({F(1 + off), 2, -7}), this->point({F(1 + off), 2, 9}));
    F a0 = 0, a1 = 0, b0 = 0, b1 = 0;
    bool r3 = L3::intersect(l.l3, s3, a0, a1);
    bool r4 = L4::intersect(l.l4, s4, b0, b1);
    EXPECT_EQ(r4, r3) << "distance " << d;
    EXPECT_EQ(r3, d <= 1) << "distance " << d;
    if (r3 && r4) {
      EXPECT_NEAR(b0, a0, 1e-3);
      EXPECT_NEAR(b1, a1, 1e-3);
      EXPECT_LE(b0, b1);
      EXPECT_FALSE(std::isnan(b0) || std::isnan(b1));
    }
  }
}

TYPED_TEST(LA4D, TotalInternalReflection) {
  using L3 = typename TestFixture::LA3;
  using L4 = typename TestFixture::LA4;
  using F = TypeParam;
  auto p = this->plane(this->point({0, 0, 0}), {0, 0, 1});
  auto at = this->point({0, 0, 0});
  const F eta = F(1.5);  // leaving glass: critical angle asin(1/1.5)
  const double crit = std::asin(1 / 1.5);
  const double e = sizeof(F) >= 8 ? 1e-9 : 1e-4;
  for (double angle : {0.3, crit - e, crit + e, 1.2, 1.55}) {
    auto l = this->line(this->point({F(-std::sin(angle)), 0, F(std::cos(angle))}), at);
    typename L3::Line o3;
    typename L4::Line o4, untouched;
    untouched.u = {7, 7, 7};
    o4 = untouched;
    bool r3 = L3::refract(l.l3, p.p3, at.p3, eta, o3);
    bool r4 = L4::refract(l.l4, p.p4, at.p4, eta, o4);
    EXPECT_EQ(r4, r3) << "angle " << angle;
    EXPECT_EQ(r3, angle < crit) << "angle " << angle;
    if (!r4) {
      EXPECT_EQ(o4.u.x, F(7)) << "out must be untouched on total internal reflection";
    }
  }
}

TYPED_TEST(LA4D, DegenerateTriangles) {
  using L3 = typename TestFixture::LA3;
  using L4 = typename TestFixture::LA4;
  using F = TypeParam;
  const F inf = std::numeric_limits<F>::infinity();
  std::array<F, 3> corners[][3] = {
      {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}},      // collinear
      {{1, 2, 3}, {1, 2, 3}, {4, 0, 1}},      // two corners coincide
      {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}},      // a point
      {{0, 0, 0}, {1, 0, 0}, {1e30f, 0, 0}},  // collinear and huge
  };
  for (auto& tc : corners) {
    auto a = this->point(tc[0]), b = this->point(tc[1]), c = this->point(tc[2]);
    auto t3 = L3::triangle(a.p3, b.p3, c.p3);
    auto t4 = L4::triangle(a.p4, b.p4, c.p4);
    for (int i = 0; i < 50; ++i) {
      auto l = i == 0 ? this->line(this->point({F(0.5), F(0.5), -5}), this->point({F(0.5), F(0.5), 5})) : this->line();
      rt::TriangleHit<L3> h3;
      rt::TriangleHit<L4> h4;
      h4.t = 42;
      EXPECT_FALSE(L3::intersect(l.l3, t3, -inf, inf, h3));
      EXPECT_FALSE(L4::intersect(l.l4, t4, -inf, inf, h4));
      EXPECT_EQ(h4.t, 42);  // untouched: no NaN
    }
  }
}

// compose and renormalize: M_B M_A, M_B^-T M_A^-T, and
// Gram-Schmidt of the rotation block.
TYPED_TEST(LA4D, ComposedAndRenormalizedMotions) {
  rt::test::expect_motion_chains<typename TestFixture::LA4, typename TestFixture::LA3>(TestFixture::tol);
}

}  // namespace

// The traversal form and the axis-plane crossing against 3D LA's,
// and watertightness through shared edges and vertices (../traversal_checks.hpp).
TYPED_TEST(LA4D, AxisCrossings) {
  rt::test::expect_axis_crossings_match_la3d<typename TestFixture::LA4>(10, TestFixture::tol);
}
TYPED_TEST(LA4D, Lanes) { rt::test::expect_lanes_keep_every_hit<typename TestFixture::LA4>(12, TestFixture::tol); }
TYPED_TEST(LA4D, CoincidentFaces) { rt::test::expect_coincident_faces_take_the_lower<typename TestFixture::LA4>(13); }
TYPED_TEST(LA4D, Watertight) {
  rt::test::expect_watertight<typename TestFixture::LA4>(11, rt::test::watertight_jitters<TypeParam>());
}
