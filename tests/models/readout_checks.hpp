#pragma once
// A model against 3D LA, computation by computation, through a readout:
// typed tests on seeded random inputs, for every configuration a model's
// test file lists; and the degenerate cases, where both must give the same
// verdict. The test file specializes Readout for its model and instantiates
// the suite with its configurations:
//   INSTANTIATE_TYPED_TEST_SUITE_P(NAME, ByReadout, Configurations);  // in rt::test
//
// Tolerances: relative to max(1, |value|) (the scenes' coordinates are of
// order 1-10), 1e-9 in double; in float 2e-4 for the primitives and the
// transformations and 1e-3 for the derived quantities (parameters,
// barycentrics, reflected and refracted lines), measured against 3D LA in
// double on the same (float-representable) inputs.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <type_traits>

#include "assets/detail/vec_ops.hpp"
#include "core/model.hpp"
#include "models/la3d.hpp"
#include "traversal_checks.hpp"

namespace rt::test {

// Plain numbers out of a model's values, for comparison only: p (a point),
// d (a direction), n and delta (a plane's unit normal and distance, n . x =
// delta), u and m (a line's unit direction and its moment r x u).
template <class M>
struct Readout;

using V3 = Vec3d;
using detail::cross;
using detail::length;
using LA = LA3D<double>;

inline V3 la(const LA::Vec& v) { return {v.x, v.y, v.z}; }

template <class M>
struct ByReadout : ::testing::Test {
  using Scalar = typename M::Scalar;
  static constexpr bool is_double = std::is_same_v<Scalar, double>;
  static constexpr double tol = is_double ? 1e-9 : 2e-4;   // primitives, transformations
  static constexpr double tol2 = is_double ? 1e-9 : 1e-3;  // derived quantities
  std::mt19937 rng{12345};
  double uni(double lo, double hi) { return double(Scalar(std::uniform_real_distribution<double>(lo, hi)(rng))); }
  V3 rnd(double r = 10) { return {uni(-r, r), uni(-r, r), uni(-r, r)}; }
  V3 rnd_unit() {
    for (;;) {
      V3 v = rnd(1);
      double n = length(v);
      if (n > 0.1 && n < 1) return {double(Scalar(v[0] / n)), double(Scalar(v[1] / n)), double(Scalar(v[2] / n))};
    }
  }
  static typename M::Point gp(const V3& v) { return M::point(Scalar(v[0]), Scalar(v[1]), Scalar(v[2])); }
  static typename M::Direction gd(const V3& v) { return M::direction(Scalar(v[0]), Scalar(v[1]), Scalar(v[2])); }
  static LA::Vec lv(const V3& v) { return {v[0], v[1], v[2]}; }
  static void near(double a, double b, double t, const char* what) {
    EXPECT_LE(std::abs(a - b), t * std::max(1.0, std::abs(b))) << what << ": " << a << " vs " << b;
  }
  static void near(const V3& a, const V3& b, double t, const char* what) {
    for (int k = 0; k < 3; ++k) near(a[k], b[k], t, what);
  }
  // A model line against an LA line: the same reference point, the same unit
  // direction, and a moment r x u.
  static void near_line(const typename M::Line& g, const LA::Line& l, double t, const char* what) {
    near(Readout<M>::p(g.r), la(l.q), t, what);
    near(Readout<M>::u(g), la(l.u), t, what);
    near(Readout<M>::m(g), cross(la(l.q), la(l.u)), t * 10, what);
  }
  static void near_plane(const typename M::Plane& g, const LA::Plane& p, double t, const char* what) {
    near(Readout<M>::n(g), la(p.n), t, what);
    near(Readout<M>::delta(g), p.delta, t, what);
  }
  rt::Motion motion() {
    V3 axis = rnd(1);
    rt::Motion m = rt::Motion::rotation({axis[0], axis[1], axis[2]}, uni(-3, 3));
    V3 t = rnd(5);
    m.t = {t[0], t[1], t[2]};
    return m;
  }
};

TYPED_TEST_SUITE_P(ByReadout);

TYPED_TEST_P(ByReadout, IsAModel) { static_assert(rt::Model<TypeParam>); }

TYPED_TEST_P(ByReadout, Primitives) {
  using M = TypeParam;
  for (int i = 0; i < 100; ++i) {
    V3 a = this->rnd(), b = this->rnd(), n = this->rnd(1);
    this->near(Readout<M>::p(M::point(a[0], a[1], a[2])), a, 0, "point");
    this->near_line(M::line(this->gp(a), this->gp(b)), LA::line(this->lv(a), this->lv(b)), this->tol, "line");
    this->near_plane(M::plane(this->gp(a), this->gd(n)), LA::plane(this->lv(a), this->lv(n)), this->tol, "plane");
    V3 c = this->rnd();
    auto gt = M::triangle(this->gp(a), this->gp(b), this->gp(c));
    auto lt = LA::triangle(this->lv(a), this->lv(b), this->lv(c));
    this->near_plane(M::plane_of(gt), LA::plane_of(lt), this->tol2, "plane_of(triangle)");
    V3 d1 = this->rnd(1), d2 = this->rnd(1), d3 = this->rnd(1);
    double wa = this->uni(-1, 1), wb = this->uni(-1, 1), wc = this->uni(-1, 1);
    this->near(Readout<M>::d(M::blend(this->gd(d1), this->gd(d2), this->gd(d3), wa, wb, wc)),
               la(LA::blend(this->lv(d1), this->lv(d2), this->lv(d3), wa, wb, wc)), this->tol, "blend");
  }
}

TYPED_TEST_P(ByReadout, RotationAndTranslation) {
  using M = TypeParam;
  for (int i = 0; i < 100; ++i) {
    rt::Motion mo = this->motion();
    auto T = M::transform(mo);
    auto L = LA::transform(mo);
    V3 a = this->rnd(), b = this->rnd(), n = this->rnd(1);
    this->near(Readout<M>::p(M::apply(T, this->gp(a))), la(LA::apply(L, this->lv(a))), this->tol, "point");
    this->near(Readout<M>::d(M::rotate(T, this->gd(n))), la(LA::rotate(L, this->lv(n))), this->tol, "direction");
    this->near_line(M::apply(T, M::line(this->gp(a), this->gp(b))), LA::apply(L, LA::line(this->lv(a), this->lv(b))),
                    this->tol, "line");
    this->near_plane(M::apply(T, M::plane(this->gp(a), this->gd(n))), LA::apply(L, LA::plane(this->lv(a), this->lv(n))),
                     this->tol, "plane");
  }
}

TYPED_TEST_P(ByReadout, LinePlaneCrossing) {
  using M = TypeParam;
  for (int i = 0; i < 200; ++i) {
    V3 a = this->rnd(), b = this->rnd(), q = this->rnd(), n = this->rnd(1);
    auto g = M::cross(M::line(this->gp(a), this->gp(b)), M::plane(this->gp(q), this->gd(n)));
    auto l = LA::cross(LA::line(this->lv(a), this->lv(b)), LA::plane(this->lv(q), this->lv(n)));
    EXPECT_EQ(g.positive_first, l.positive_first);
    this->near(double(g.t), l.t, this->tol2 * 10, "crossing t");
  }
}

TYPED_TEST_P(ByReadout, LineTriangle) {
  using M = TypeParam;
  using F = typename M::Scalar;
  int hits = 0, compared = 0;
  for (int i = 0; i < 400; ++i) {
    V3 a = this->rnd(), b = this->rnd(), c = this->rnd();
    // A line from a random point through a random point near the triangle.
    double w1 = this->uni(-0.3, 1), w2 = this->uni(-0.3, 1);
    V3 target{a[0] + w1 * (b[0] - a[0]) + w2 * (c[0] - a[0]), a[1] + w1 * (b[1] - a[1]) + w2 * (c[1] - a[1]),
              a[2] + w1 * (b[2] - a[2]) + w2 * (c[2] - a[2])};
    V3 o = this->rnd(20);
    auto gl = M::line(this->gp(o), this->gp(target));
    auto ll = LA::line(this->lv(o), this->lv(target));
    auto gt = M::triangle(this->gp(a), this->gp(b), this->gp(c));
    auto lt = LA::triangle(this->lv(a), this->lv(b), this->lv(c));
    rt::TriangleHit<M> gh;
    rt::TriangleHit<LA> lh;
    bool lhit = LA::intersect(ll, lt, 0, 1e30, lh);
    // Compare only away from the edges (where rounding may decide either way).
    double margin = this->is_double ? 1e-7 : 1e-2;
    LA::Vec qi = LA::madd(ll.q, -(LA::dot(ll.q, lt.p.n) - lt.p.delta) / LA::dot(ll.u, lt.p.n), ll.u);
    double b1 = LA::dot(lt.m1, qi) - lt.d1, b2 = LA::dot(lt.m2, qi) - lt.d2;
    if (std::abs(b1) < margin || std::abs(b2) < margin || std::abs(1 - b1 - b2) < margin) continue;
    ++compared;
    bool ghit = M::intersect(gl, gt, 0, 1e30, gh);
    ASSERT_EQ(ghit, lhit) << i << ": b1 " << b1 << " b2 " << b2 << " t " << lh.t;
    if (!lhit) continue;
    ++hits;
    this->near(double(gh.t), lh.t, this->tol2 * 10, "t");
    this->near(double(gh.b1), lh.b1, this->tol2 * 10, "b1");
    this->near(double(gh.b2), lh.b2, this->tol2 * 10, "b2");
    this->near(Readout<M>::p(gh.point), la(lh.point), this->tol2 * 10, "point");
    // tmin / tmax bound the hit
    EXPECT_FALSE(M::intersect(gl, gt, F(gh.t) * F(1.001), 1e30, gh));
    EXPECT_FALSE(M::intersect(gl, gt, 0, F(lh.t) * F(0.999), gh));
  }
  EXPECT_GT(hits, 50);
  EXPECT_GT(compared, 300);
}

TYPED_TEST_P(ByReadout, LineSphere) {
  using M = TypeParam;
  int hits = 0;
  for (int i = 0; i < 300; ++i) {
    V3 a = this->rnd(), b = this->rnd(), c = this->rnd(5);
    double rho = this->uni(0.5, 6);
    auto gl = M::line(this->gp(a), this->gp(b));
    auto ll = LA::line(this->lv(a), this->lv(b));
    typename M::Scalar g0 = 0, g1 = 0;
    double l0 = 0, l1 = 0;
    bool lhit = LA::intersect(ll, LA::sphere(this->lv(c), rho), l0, l1);
    bool ghit = M::intersect(gl, M::sphere(this->gp(c), typename M::Scalar(rho)), g0, g1);
    if (std::abs(l1 - l0) < (this->is_double ? 1e-6 : 0.05)) continue;  // near-tangent: either verdict
    ASSERT_EQ(ghit, lhit) << i;
    if (!lhit) continue;
    ++hits;
    this->near(double(g0), l0, this->tol2 * 10, "t0");
    this->near(double(g1), l1, this->tol2 * 10, "t1");
  }
  EXPECT_GT(hits, 50);
}

TYPED_TEST_P(ByReadout, ReflectionAndRefraction) {
  using M = TypeParam;
  using F = typename M::Scalar;
  int refracted = 0, total = 0;
  for (int i = 0; i < 300; ++i) {
    V3 o = this->rnd(), q = this->rnd(), n = this->rnd_unit();
    // The hit point: where the line from o through q meets the plane through q.
    auto gl = M::line(this->gp(o), this->gp(q));
    auto ll = LA::line(this->lv(o), this->lv(q));
    auto gp = M::plane(this->gp(q), this->gd(n));
    auto lp = LA::plane(this->lv(q), this->lv(n));
    this->near_line(M::reflect(gl, gp, this->gp(q)), LA::reflect(ll, lp, this->lv(q)), this->tol2, "reflected");
    for (double eta : {1 / 1.5, 1.5, 1.0, 2.4}) {
      typename M::Line gout{};
      LA::Line lout;
      bool lok = LA::refract(ll, lp, this->lv(q), eta, lout);
      double k = 1 - eta * eta + std::pow(LA::dot(lp.n, ll.u), 2) * eta * eta;
      if (std::abs(k) < (this->is_double ? 1e-9 : 1e-3)) continue;  // grazing: either verdict
      bool gok = M::refract(gl, gp, this->gp(q), F(eta), gout);
      ASSERT_EQ(gok, lok) << i << " eta " << eta;
      ++total;
      if (!lok) continue;
      ++refracted;
      this->near_line(gout, lout, this->tol2, "refracted");
    }
  }
  EXPECT_GT(refracted, 300);
  EXPECT_GT(total - refracted, 30);  // total internal reflection is exercised
}

TYPED_TEST_P(ByReadout, AnglesAndDistances) {
  using M = TypeParam;
  for (int i = 0; i < 200; ++i) {
    V3 a = this->rnd(), b = this->rnd(), c = this->rnd(), d = this->rnd(), n = this->rnd(1);
    auto gl = M::line(this->gp(a), this->gp(b)), gm = M::line(this->gp(c), this->gp(d));
    auto ll = LA::line(this->lv(a), this->lv(b)), lm = LA::line(this->lv(c), this->lv(d));
    auto gp = M::plane(this->gp(c), this->gd(n));
    auto lp = LA::plane(this->lv(c), this->lv(n));
    this->near(double(M::cos_angle(gl, gp)), LA::cos_angle(ll, lp), this->tol, "cos_angle(line, plane)");
    this->near(double(M::cos_angle(gl, gm)), LA::cos_angle(ll, lm), this->tol, "cos_angle(line, line)");
    this->near(double(M::distance(this->gp(a), this->gp(b))), LA::distance(this->lv(a), this->lv(b)), this->tol,
               "distance");
    this->near(double(M::signed_distance(this->gp(a), gp)), LA::signed_distance(this->lv(a), lp), this->tol,
               "signed distance");
  }
}

// ---- the degenerate and near-degenerate cases: the same verdict as 3D LA ----

TYPED_TEST_P(ByReadout, LineParallelToAPlane) {
  using M = TypeParam;
  using F = typename M::Scalar;
  for (double y : {1.0, -1.0}) {
    auto g = M::cross(M::line(M::point(0, F(y), 0), M::point(3, F(y), 1)),
                      M::plane(M::point(5, 0, 2), M::direction(0, 2, 0)));
    auto l = LA::cross(LA::line({0, y, 0}, {3, y, 1}), LA::plane({5, 0, 2}, {0, 2, 0}));
    EXPECT_EQ(g.t, std::numeric_limits<F>::infinity());
    EXPECT_EQ(l.t, std::numeric_limits<double>::infinity());
    EXPECT_EQ(g.positive_first, l.positive_first);
    EXPECT_EQ(g.positive_first, y > 0);
  }
  // in the plane of a triangle: no hit, no NaN
  auto tri = M::triangle(M::point(0, 0, 0), M::point(1, 0, 0), M::point(0, 1, 0));
  rt::TriangleHit<M> h;
  EXPECT_FALSE(M::intersect(M::line(M::point(-1, 0.2f, 0), M::point(2, 0.2f, 0)), tri, 0, 1e30f, h));
  EXPECT_FALSE(M::intersect(M::line(M::point(-1, 0.2f, 1), M::point(2, 0.2f, 1)), tri, 0, 1e30f, h));
}

TYPED_TEST_P(ByReadout, LineTangentToAndMissingASphere) {
  using M = TypeParam;
  using F = typename M::Scalar;
  auto s = M::sphere(M::point(1, 2, 3), 2);
  F t0 = 0, t1 = 0;
  // tangent: touches at (1, 4, 3)
  ASSERT_TRUE(M::intersect(M::line(M::point(-4, 4, 3), M::point(6, 4, 3)), s, t0, t1));
  double l0, l1;
  ASSERT_TRUE(LA::intersect(LA::line({-4, 4, 3}, {6, 4, 3}), LA::sphere({1, 2, 3}, 2), l0, l1));
  EXPECT_NEAR(double(t0), 5, this->is_double ? 1e-9 : 1e-5);
  EXPECT_NEAR(double(t1), 5, this->is_double ? 1e-9 : 1e-5);
  // missing, by a little and by a lot
  for (double y : {4.001, 40.0}) {
    EXPECT_FALSE(M::intersect(M::line(M::point(-4, F(y), 3), M::point(6, F(y), 3)), s, t0, t1));
    EXPECT_FALSE(LA::intersect(LA::line({-4, y, 3}, {6, y, 3}), LA::sphere({1, 2, 3}, 2), l0, l1));
  }
  // through the centre
  ASSERT_TRUE(M::intersect(M::line(M::point(1, 2, -7), M::point(1, 2, 8)), s, t0, t1));
  EXPECT_NEAR(double(t0), 8, 1e-5);
  EXPECT_NEAR(double(t1), 12, 1e-5);
}

TYPED_TEST_P(ByReadout, TotalInternalReflection) {
  using M = TypeParam;
  using F = typename M::Scalar;
  // leaving glass (eta = 1.5) at 60 degrees from the normal: sin 60 * 1.5 > 1
  F s = F(std::sin(60 * std::numbers::pi / 180)), c = F(std::cos(60 * std::numbers::pi / 180));
  auto at = M::point(0, 0, 0);
  auto p = M::plane(at, M::direction(0, 0, 1));
  auto l = M::line(M::point(-s, 0, c), at);
  typename M::Line out;
  out.r = M::point(7, 7, 7);
  EXPECT_FALSE(M::refract(l, p, at, F(1.5), out));
  EXPECT_EQ(M::coordinates(out.r)[0], 7);  // untouched
  LA::Line lout;
  EXPECT_FALSE(LA::refract(LA::line({-double(s), 0, double(c)}, {0, 0, 0}), LA::plane({0, 0, 0}, {0, 0, 1}), {0, 0, 0},
                           1.5, lout));
  // at 30 degrees it refracts, away from the normal
  auto l30 = M::line(M::point(-F(0.5), 0, F(std::cos(std::numbers::pi / 6))), at);
  ASSERT_TRUE(M::refract(l30, p, at, F(1.5), out));
  V3 u = Readout<M>::u(out);
  EXPECT_NEAR(u[0], 0.75, 1e-5);
  EXPECT_NEAR(u[2], -std::sqrt(1 - 0.75 * 0.75), 1e-5);
}

TYPED_TEST_P(ByReadout, DegenerateTriangles) {
  using M = TypeParam;
  using F = typename M::Scalar;
  auto collinear = M::triangle(M::point(0.5, 1, 0), M::point(1, 2, 0), M::point(1.5, 3, 0));
  auto point = M::triangle(M::point(1, 1, 1), M::point(1, 1, 1), M::point(1, 1, 1));
  rt::TriangleHit<M> h;
  h.t = 42;
  for (int i = 0; i < 50; ++i) {
    V3 a = this->rnd(), b = this->rnd();
    auto l = M::line(this->gp(a), this->gp(b));
    EXPECT_FALSE(M::intersect(l, collinear, -F(1e30), F(1e30), h));
    EXPECT_FALSE(M::intersect(l, point, -F(1e30), F(1e30), h));
  }
  // and through the degenerate triangle itself
  EXPECT_FALSE(M::intersect(M::line(M::point(1, 2, -1), M::point(1, 2, 1)), collinear, -F(1e30), F(1e30), h));
  EXPECT_EQ(h.t, 42);
  for (double v : Readout<M>::n(M::plane_of(collinear))) EXPECT_FALSE(std::isnan(v));
}

// The traversal form and the axis-plane crossing against 3D LA's,
// and watertightness through shared edges and vertices (traversal_checks.hpp).
TYPED_TEST_P(ByReadout, AxisCrossings) { expect_axis_crossings_match_la3d<TypeParam>(10, TestFixture::tol2); }
TYPED_TEST_P(ByReadout, Lanes) { expect_lanes_keep_every_hit<TypeParam>(12, TestFixture::tol2); }
TYPED_TEST_P(ByReadout, CoincidentFaces) { expect_coincident_faces_take_the_lower<TypeParam>(13); }
TYPED_TEST_P(ByReadout, Watertight) {
  expect_watertight<TypeParam>(11, watertight_jitters<typename TypeParam::Scalar>());
}

REGISTER_TYPED_TEST_SUITE_P(ByReadout, IsAModel, Primitives, RotationAndTranslation, LinePlaneCrossing, LineTriangle,
                            LineSphere, ReflectionAndRefraction, AnglesAndDistances, LineParallelToAPlane,
                            LineTangentToAndMissingASphere, TotalInternalReflection, DegenerateTriangles, AxisCrossings,
                            Lanes, CoincidentFaces, Watertight);

}  // namespace rt::test
