// The 5D conformal model's computations against 3D LA's, on seeded random
// inputs, in both generated implementations (specialized, generic) and both
// float types; and the degenerate cases, where GA5D must give 3D LA's
// verdict. The specialized implementation must take no generic fallback.
//
// Tolerance: |ga - la| <= tol * max(1, s), s the magnitude of the quantity or
// of what it is computed from (|q| / |u . n| for a crossing parameter, the
// condition of the face for barycentrics, ...), with tol = 1e-9 in double
// and 2e-4 in float (the conformal point carries 1/2 |q|^2, so in float a
// point's products lose a little more than 3D LA's). Both models get the same
// inputs, made from the same double numbers.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <type_traits>

#include "../traversal_checks.hpp"
#include "../motion_chains.hpp"
#include "../vs_la3d.hpp"
#include "assets/detail/vec_ops.hpp"
#include "models/ga5d.hpp"
#include "models/la3d.hpp"

namespace {

static_assert(rt::Model<rt::GA5D<double, c3ga::impl<double>::specialized>>);
static_assert(rt::Model<rt::GA5D<double, c3ga::impl<double>::generic>>);
static_assert(rt::Model<rt::GA5D<float, c3ga::impl<float>::specialized>>);
static_assert(rt::Model<rt::GA5D<float, c3ga::impl<float>::generic>>);

using V3 = rt::Vec3d;
using rt::detail::cross;
using rt::detail::dot;
using rt::detail::length;
using rt::detail::madd;
using rt::detail::normalized;
using rt::detail::scale;
using rt::detail::sub;

template <class F_, class A_, bool Specialized>
struct Config {
  using F = F_;
  using GA = rt::GA5D<F, A_>;
  using LA = rt::LA3D<F>;
  static constexpr bool specialized = Specialized;
  static constexpr double tol = std::is_same_v<F, double> ? 1e-9 : 2e-4;
};
using Configs = ::testing::Types<
    Config<double, c3ga::impl<double>::specialized, true>, Config<double, c3ga::impl<double>::generic, false>,
    Config<float, c3ga::impl<float>::specialized, true>, Config<float, c3ga::impl<float>::generic, false>>;

template <class C>
class GA5DvsLA3D : public rt::test::VsLA3D<C, 2003> {
 protected:
  using Base = rt::test::VsLA3D<C, 2003>;
  using typename Base::Model;
  using typename Base::Reference;

  void SetUp() override { c3ga::reset_fallbacks(); }
  void TearDown() override {
    if constexpr (C::specialized) {  // every computation of the specialized implementation is specialized
      EXPECT_EQ(c3ga::fallback_total(), 0u);
      for (const auto& r : c3ga::fallback_report())
        if (r.count) ADD_FAILURE() << "fallback " << r.function << "(" << r.arguments << ") x" << r.count;
    }
  }

  // Plain numbers out of the conformal objects (test only).
  // A free vector d ^ e_inf = d_i ni^e_i: its e_i^ni coordinates are -d_i.
  static V3 dir(const typename Model::Direction& d) {
    return {-double(d.get(c3ga::blade::e1_ni)), -double(d.get(c3ga::blade::e2_ni)), -double(d.get(c3ga::blade::e3_ni))};
  }
  // A unit line l = e0 ^ u ^ e_inf + q ^ u ^ e_inf: u on e0^e_i^e_inf = -no^e_i^ni, and
  // q ^ u ^ e_inf = -(q x u) . (e2^e3^ni, e3^e1^ni, e1^e2^ni).
  static V3 udir(const typename Model::Line& l) {
    return {-double(l.l.get(c3ga::blade::no_e1_ni)), -double(l.l.get(c3ga::blade::no_e2_ni)),
            -double(l.l.get(c3ga::blade::no_e3_ni))};
  }
  static V3 moment(const typename Model::Line& l) {  // u x q for any point q on the line
    return {double(l.l.get(c3ga::blade::e2_e3_ni)), -double(l.l.get(c3ga::blade::e1_e3_ni)),
            double(l.l.get(c3ga::blade::e1_e2_ni))};
  }
  static V3 normal(const typename Model::Plane& p) {
    return {double(p.dual.get(c3ga::blade::e1)), double(p.dual.get(c3ga::blade::e2)),
            double(p.dual.get(c3ga::blade::e3))};
  }
  static double delta(const typename Model::Plane& p) { return double(p.dual.get(c3ga::blade::ni)); }
  static V3 normal(const typename Reference::Plane& p) { return Reference::coordinates(p.n); }
  static double delta(const typename Reference::Plane& p) { return double(p.delta); }

  // The GA line is the LA line: same reference point, same unit direction,
  // and its blade is that of the line through the reference point.
  static void same_line(const typename Model::Line& lg, const typename Reference::Line& ll, double scale,
                        const char* what, int i) {
    V3 q = Reference::coordinates(ll.q), u = Reference::coordinates(ll.u);
    Base::near3(Model::coordinates(lg.q), q, scale, what, i);
    Base::near3(udir(lg), u, 1, what, i);
    Base::near3(moment(lg), cross(u, q), scale, what, i);
  }
};
TYPED_TEST_SUITE(GA5DvsLA3D, Configs, rt::test::ConfigNames);

// Equations (49), (50) and the planes, spheres, triangles and blends built from coordinates.
TYPED_TEST(GA5DvsLA3D, PrimitivesFromCoordinates) {
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  for (int i = 0; i < 2000; ++i) {
    V3 a = this->rpoint(), b = this->rpoint(), c = this->rpoint(), n = this->rpoint(2);
    this->near3(GA::coordinates(this->gP(a)), a, 5, "point", i);
    this->same_line(GA::line(this->gP(a), this->gP(b)), LA::line(this->lP(a), this->lP(b)), 5, "line", i);
    auto pg = GA::plane(this->gP(a), this->gD(n));
    auto pl = LA::plane(this->lP(a), this->lD(n));
    this->near3(this->normal(pg), this->normal(pl), 1, "plane normal", i);
    this->near(this->delta(pg), this->delta(pl), 10, "plane distance", i);
    auto tg = GA::triangle(this->gP(a), this->gP(b), this->gP(c));
    auto tl = LA::triangle(this->lP(a), this->lP(b), this->lP(c));
    double cond = length(sub(b, a)) * length(sub(c, a)) / length(cross(sub(b, a), sub(c, a)));
    this->near3(this->normal(GA::plane_of(tg)), this->normal(LA::plane_of(tl)), cond, "face normal", i);
    this->near(this->delta(GA::plane_of(tg)), this->delta(LA::plane_of(tl)), 10 * cond, "face distance", i);
    V3 w{this->uniform(-1, 1), this->uniform(-1, 1), this->uniform(-1, 1)};
    this->near3(this->dir(GA::blend(this->gD(a), this->gD(b), this->gD(c), w[0], w[1], w[2])),
                LA::coordinates(LA::blend(this->lD(a), this->lD(b), this->lD(c), w[0], w[1], w[2])), 10, "blend", i);
  }
}

// Equations (53)-(54): one versor V = T R moves points, directions, lines and planes.
TYPED_TEST(GA5DvsLA3D, TransformedPointsLinesPlanes) {
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  for (int i = 0; i < 2000; ++i) {
    rt::Motion m = this->rmotion();
    auto Tg = GA::transform(m);
    auto Tl = LA::transform(m);
    V3 q = this->rpoint(), a = this->rpoint(), b = this->rpoint(), n = this->runit();
    this->near3(GA::coordinates(GA::apply(Tg, this->gP(q))), LA::coordinates(LA::apply(Tl, this->lP(q))), 10, "point",
                i);
    this->near3(this->dir(GA::rotate(Tg, this->gD(n))), LA::coordinates(LA::rotate(Tl, this->lD(n))), 1, "direction",
                i);
    this->same_line(GA::apply(Tg, GA::line(this->gP(a), this->gP(b))),
                    LA::apply(Tl, LA::line(this->lP(a), this->lP(b))), 10, "line", i);
    auto pg = GA::apply(Tg, GA::plane(this->gP(q), this->gD(n)));
    auto pl = LA::apply(Tl, LA::plane(this->lP(q), this->lD(n)));
    this->near3(this->normal(pg), this->normal(pl), 1, "plane normal", i);
    this->near(this->delta(pg), this->delta(pl), 10, "plane distance", i);
    // The moved point is a normalized conformal point (no = 1, ni = 1/2 q^2).
    auto pt = GA::apply(Tg, this->gP(q));
    V3 x = GA::coordinates(pt);
    this->near(double(pt.get(c3ga::blade::no)), 1, 1, "weight of a moved point", i);
    this->near(double(pt.get(c3ga::blade::ni)), 0.5 * dot(x, x), 50, "ni of a moved point", i);
  }
  auto Tg = GA::transform(rt::Motion{});  // the identity
  V3 q{1.5, -2, 3};
  this->near3(GA::coordinates(GA::apply(Tg, this->gP(q))), q, 1, "identity", 0);
}

// Line-plane (56) as the BSP uses it: crossing parameter and side; the
// signed distance and the angle with the normal.
TYPED_TEST(GA5DvsLA3D, CrossingParameters) {
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  for (int i = 0; i < 5000; ++i) {
    V3 a = this->rpoint(), b = this->rpoint(), at = this->rpoint(), n = this->runit();
    auto lg = GA::line(this->gP(a), this->gP(b));
    auto ll = LA::line(this->lP(a), this->lP(b));
    auto pg = GA::plane(this->gP(at), this->gD(n));
    auto pl = LA::plane(this->lP(at), this->lD(n));
    double un = std::abs(dot(LA::coordinates(ll.u), n));
    this->near(GA::signed_distance(this->gP(b), pg), LA::signed_distance(this->lP(b), pl), 10, "signed distance", i);
    this->near(GA::cos_angle(lg, pg), LA::cos_angle(ll, pl), 1, "cos_angle(line, plane)", i);
    if (un < 1e-3) continue;  // ill-conditioned; the parallel case is tested below
    auto cg = GA::cross(lg, pg);
    auto cl = LA::cross(ll, pl);
    this->near(cg.t, cl.t, 20 / un, "crossing t", i);
    ASSERT_EQ(cg.positive_first, cl.positive_first) << i;
  }
}

// Line-triangle: the flat point (56)-(57) and the inside test by the edge planes.
TYPED_TEST(GA5DvsLA3D, TriangleHits) {
  using F = typename TypeParam::F;
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  int hits = 0, compared = 0;
  for (int i = 0; i < 5000; ++i) {
    V3 A = this->rpoint(), B = this->rpoint(), C = this->rpoint();
    V3 e1 = sub(B, A), e2 = sub(C, A);
    double area2 = length(cross(e1, e2));
    if (area2 < 0.5) continue;  // keep the inside test well conditioned
    double w1 = this->uniform(-0.2, 1.0), w2 = this->uniform(-0.2, 1.0);
    V3 target = madd(madd(A, w1, e1), w2, e2);
    V3 from = madd(target, this->uniform(2, 8), this->runit());
    auto tg = GA::triangle(this->gP(A), this->gP(B), this->gP(C));
    auto tl = LA::triangle(this->lP(A), this->lP(B), this->lP(C));
    auto lg = GA::line(this->gP(from), this->gP(target));
    auto ll = LA::line(this->lP(from), this->lP(target));
    double un = std::abs(dot(LA::coordinates(ll.u), this->normal(tl.p)));
    if (un < 0.05) continue;
    rt::TriangleHit<GA> hg;
    rt::TriangleHit<LA> hl;
    F tmax = F(this->uniform(0, 1) < 0.2 ? 3 : 100);  // sometimes the hit is beyond tmax
    bool g = GA::intersect(lg, tg, F(1e-3), tmax, hg), l = LA::intersect(ll, tl, F(1e-3), tmax, hl);
    // Skip verdicts decided by rounding: the weights near an edge, t near tmax.
    double margin = 1e-6 * (std::is_same_v<F, float> ? 1e4 : 1);
    double tl_exact = length(sub(target, from));
    bool edge = std::abs(w1) < margin || std::abs(w2) < margin || std::abs(1 - w1 - w2) < margin ||
                std::abs(tl_exact - double(tmax)) < margin * 10;
    if (edge) continue;
    ++compared;
    ASSERT_EQ(g, l) << "verdict, case " << i << " w1 " << w1 << " w2 " << w2;
    if (!g) continue;
    ++hits;
    double cond = length(e1) * length(e2) / area2;
    this->near(hg.t, hl.t, 10 / un, "t", i);
    this->near(hg.b1, hl.b1, 10 * cond / un, "b1", i);
    this->near(hg.b2, hl.b2, 10 * cond / un, "b2", i);
    this->near3(GA::coordinates(hg.point), LA::coordinates(hl.point), 10 / un, "point", i);
    this->near(double(hg.point.get(c3ga::blade::ni)), 0.5 * dot(GA::coordinates(hg.point), GA::coordinates(hg.point)),
               50, "the hit point is a conformal point", i);
  }
  EXPECT_GT(compared, 1500);
  EXPECT_GT(hits, 500);
}

// Line-sphere (61)-(63): the point pair's square decides, its points bound the interval.
TYPED_TEST(GA5DvsLA3D, SphereIntervals) {
  using F = typename TypeParam::F;
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  int hits = 0, misses = 0;
  for (int i = 0; i < 5000; ++i) {
    V3 c = this->rpoint(3), u = this->runit();
    double rho = this->uniform(0.2, 3);
    double d = this->uniform(0, 1.6) * rho;  // distance of the line from the centre
    V3 side = cross(u, this->runit());
    if (length(side) < 0.1) continue;
    side = normalized(side);
    V3 closest = madd(c, d, side);
    V3 from = madd(closest, -this->uniform(-6, 6), u);
    V3 to = madd(from, this->uniform(0.5, 3), u);
    auto sg = GA::sphere(this->gP(c), F(rho));
    auto sl = LA::sphere(this->lP(c), F(rho));
    auto lg = GA::line(this->gP(from), this->gP(to));
    auto ll = LA::line(this->lP(from), this->lP(to));
    F g0 = 0, g1 = 0, l0 = 0, l1 = 0;
    bool g = GA::intersect(lg, sg, g0, g1), l = LA::intersect(ll, sl, l0, l1);
    double dn = d / rho;
    if (std::abs(dn - 1) < (std::is_same_v<F, float> ? 1e-2 : 1e-6)) continue;  // near tangent: rounding decides
    ASSERT_EQ(g, l) << "verdict, case " << i << " d/rho " << dn;
    if (!g) {
      ++misses;
      continue;
    }
    ++hits;
    // The half chord h = rho sqrt(1 - dn^2) is ill-conditioned near the tangent: dh ~ eps S^2 / h.
    double S = length(sub(c, from)) + rho + 1, h = rho * std::sqrt(1 - dn * dn);
    this->near(g0, l0, S * S / h, "t0", i);
    this->near(g1, l1, S * S / h, "t1", i);
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(misses, 500);
}

// Reflection (64) of the line itself, and refraction (65)-(66) through the normal line.
TYPED_TEST(GA5DvsLA3D, ReflectedAndRefractedLines) {
  using F = typename TypeParam::F;
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  int refracted = 0, total_internal = 0;
  for (int i = 0; i < 5000; ++i) {
    V3 at = this->rpoint(), n = this->runit(), u = this->runit();
    if (std::abs(dot(u, n)) < 0.02) continue;
    V3 from = madd(at, -this->uniform(0.5, 6), u);
    auto pg = GA::plane(this->gP(at), this->gD(scale(n, this->uniform(0.5, 2))));  // n need not be unit
    auto pl = LA::plane(this->lP(at), this->lD(n));
    auto lg = GA::line(this->gP(from), this->gP(at));
    auto ll = LA::line(this->lP(from), this->lP(at));
    // The hit point as the core has it: LA's intersection, the same numbers for both.
    V3 hit = madd(LA::coordinates(ll.q), double(LA::cross(ll, pl).t), LA::coordinates(ll.u));
    this->same_line(GA::reflect(lg, pg, this->gP(hit)), LA::reflect(ll, pl, this->lP(hit)), 10, "reflected", i);
    double eta = this->uniform(0.6, 1.6);
    typename GA::Line og{};
    typename LA::Line ol;
    bool g = GA::refract(lg, pg, this->gP(hit), F(eta), og), l = LA::refract(ll, pl, this->lP(hit), F(eta), ol);
    double cu = dot(u, n), k = 1 - eta * eta + cu * cu * eta * eta;
    if (std::abs(k) < (std::is_same_v<F, float> ? 1e-3 : 1e-9)) continue;  // grazing refraction: rounding decides
    ASSERT_EQ(g, l) << "total internal reflection verdict, case " << i;
    if (!g) {
      ++total_internal;
      continue;
    }
    ++refracted;
    // The refracted direction depends on sqrt(k): dk ~ eps, du ~ eps / sqrt(k).
    this->same_line(og, ol, 10 / std::sqrt(k), "refracted", i);
  }
  EXPECT_GT(refracted, 1000);
  EXPECT_GT(total_internal, 100);
}

TYPED_TEST(GA5DvsLA3D, AnglesAndDistances) {
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  for (int i = 0; i < 5000; ++i) {
    V3 a = this->rpoint(), b = this->rpoint(), c = this->rpoint(), d = this->rpoint();
    auto lg = GA::line(this->gP(a), this->gP(b)), mg = GA::line(this->gP(c), this->gP(d));
    auto ll = LA::line(this->lP(a), this->lP(b)), ml = LA::line(this->lP(c), this->lP(d));
    this->near(GA::cos_angle(lg, mg), LA::cos_angle(ll, ml), 1, "cos_angle(line, line)", i);
    // -2 X . Y = |x|^2 + |y|^2 - 2 x . y loses (|x|^2 + |y|^2) / d^2 in relative precision.
    double dist = length(sub(a, b));
    this->near(GA::distance(this->gP(a), this->gP(b)), LA::distance(this->lP(a), this->lP(b)),
               (dot(a, a) + dot(b, b)) / (dist * dist), "distance", i);
  }
}

// ---- degenerate and near-degenerate cases: the same verdict as 3D LA ----

TYPED_TEST(GA5DvsLA3D, LineParallelToAPlane) {
  using F = typename TypeParam::F;
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  // Planes z = 1 (normal +z) and lines in z = const, directions in the xy plane.
  for (double z : {0.0, 0.5, 1.0, 2.0, -3.0}) {
    for (int i = 0; i < 50; ++i) {
      double phi = this->uniform(0, 6.3);
      V3 a{this->uniform(-3, 3), this->uniform(-3, 3), z},
          b = madd(a, this->uniform(0.5, 4), {std::cos(phi), std::sin(phi), 0});
      b[2] = z;  // exactly parallel
      auto pg = GA::plane(this->gP({0, 0, 1}), this->gD({0, 0, 1}));
      auto pl = LA::plane(this->lP({0, 0, 1}), this->lD({0, 0, 1}));
      auto cg = GA::cross(GA::line(this->gP(a), this->gP(b)), pg);
      auto cl = LA::cross(LA::line(this->lP(a), this->lP(b)), pl);
      EXPECT_EQ(cg.t, std::numeric_limits<F>::infinity()) << z;
      EXPECT_EQ(cl.t, std::numeric_limits<F>::infinity()) << z;
      EXPECT_EQ(cg.positive_first, cl.positive_first) << z;
      // A triangle in that plane is never hit by the parallel line.
      auto tg = GA::triangle(this->gP({-5, -5, 1}), this->gP({5, -5, 1}), this->gP({0, 5, 1}));
      rt::TriangleHit<GA> h;
      EXPECT_FALSE(GA::intersect(GA::line(this->gP(a), this->gP(b)), tg, F(-100), F(100), h)) << z;
      EXPECT_NEAR(double(GA::cos_angle(GA::line(this->gP(a), this->gP(b)), pg)), 0.0, 1e-6);
    }
  }
}

TYPED_TEST(GA5DvsLA3D, LineTangentToAndMissingASphere) {
  using F = typename TypeParam::F;
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  struct Case {
    V3 c;
    double rho;
    V3 a, b;
    bool hit;
  };
  // Exactly representable tangents (the point pair's square is exactly 0), clear misses, a line through the centre.
  const Case cases[] = {
      {{0, 0, 0}, 1, {1, -5, 0}, {1, 5, 0}, true},          {{0, 0, 0}, 2, {-4, 2, 0}, {4, 2, 0}, true},
      {{1, 2, 3}, 0.5, {1.5, 2, -1}, {1.5, 2, 7}, true},    {{0, 0, 0}, 1, {1.25, -5, 0}, {1.25, 5, 0}, false},
      {{0, 0, 0}, 1, {-3, 3, 3}, {3, 3, 3}, false},         {{2, -1, 0}, 1, {2, -1, -4}, {2, -1, 4}, true},
      {{0, 0, 0}, 1, {0, 1.001, -2}, {0, 1.001, 2}, false}, {{0, 0, 0}, 1, {0, 0.999, -2}, {0, 0.999, 2}, true},
  };
  for (const Case& k : cases) {
    F g0 = 0, g1 = 0, l0 = 0, l1 = 0;
    bool g = GA::intersect(GA::line(this->gP(k.a), this->gP(k.b)), GA::sphere(this->gP(k.c), F(k.rho)), g0, g1);
    bool l = LA::intersect(LA::line(this->lP(k.a), this->lP(k.b)), LA::sphere(this->lP(k.c), F(k.rho)), l0, l1);
    EXPECT_EQ(l, k.hit);
    EXPECT_EQ(g, l) << "sphere (" << k.c[0] << ", " << k.c[1] << ", " << k.c[2] << ") rho " << k.rho;
    if (g && l) {
      EXPECT_NEAR(double(g0), double(l0), 1e-3);
      EXPECT_NEAR(double(g1), double(l1), 1e-3);
      EXPECT_LE(g0, g1);
    }
  }
}

TYPED_TEST(GA5DvsLA3D, TotalInternalReflection) {
  using F = typename TypeParam::F;
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  // Leaving glass (eta = 1.5) at angles from the normal of 0..89 degrees: the critical angle is 41.8 degrees.
  for (int deg = 0; deg < 90; ++deg) {
    if (deg == 41 || deg == 42) continue;
    double a = deg * std::numbers::pi / 180;
    V3 from{-std::sin(a), std::cos(a), 0};                           // coming down onto the plane y = 0 ...
    auto pg = GA::plane(this->gP({0, 0, 0}), this->gD({0, -1, 0}));  // ... through its negative side
    auto pl = LA::plane(this->lP({0, 0, 0}), this->lD({0, -1, 0}));
    auto lg = GA::line(this->gP(from), this->gP({0, 0, 0}));
    auto ll = LA::line(this->lP(from), this->lP({0, 0, 0}));
    typename GA::Line og{}, untouched{};
    og = untouched;
    typename LA::Line ol;
    bool g = GA::refract(lg, pg, this->gP({0, 0, 0}), F(1.5), og),
         l = LA::refract(ll, pl, this->lP({0, 0, 0}), F(1.5), ol);
    EXPECT_EQ(l, deg < 42) << deg;
    EXPECT_EQ(g, l) << deg;
    if (!g) {
      EXPECT_EQ(GA::coordinates(og.q), GA::coordinates(untouched.q)) << "out untouched";
    }
  }
}

// A line in the plane (no intersection point, the weight of p* . l is 0): the
// normal line of (65) is taken through `at`, and (66) gives eq. (12)'s answer.
TYPED_TEST(GA5DvsLA3D, RefractionOfALineInThePlane) {
  using F = typename TypeParam::F;
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  for (double eta : {0.5, 0.8, 0.99, 1.01, 1.5}) {
    V3 a{-1, 0, 2}, b{3, 0, -1}, at{1, 0, 0.5};  // in the plane y = 0
    auto pg = GA::plane(this->gP({0, 0, 0}), this->gD({0, 1, 0}));
    auto pl = LA::plane(this->lP({0, 0, 0}), this->lD({0, 1, 0}));
    typename GA::Line og{};
    typename LA::Line ol{};
    bool g = GA::refract(GA::line(this->gP(a), this->gP(b)), pg, this->gP(at), F(eta), og);
    bool l = LA::refract(LA::line(this->lP(a), this->lP(b)), pl, this->lP(at), F(eta), ol);
    EXPECT_EQ(g, l) << eta;
    if (g && l) this->same_line(og, ol, 10, "refracted in-plane line", 0);
  }
}

TYPED_TEST(GA5DvsLA3D, DegenerateTriangleNeverHitsNorMakesNaN) {
  using F = typename TypeParam::F;
  using GA = typename TypeParam::GA;
  const std::array<V3, 3> degenerate[] = {
      {{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}},  // collinear
      {{{1, 2, 3}, {1, 2, 3}, {4, 0, 1}}},  // a repeated corner
      {{{1, 1, 1}, {1, 1, 1}, {1, 1, 1}}},  // a point
  };
  for (const auto& d : degenerate) {
    auto tg = GA::triangle(this->gP(d[0]), this->gP(d[1]), this->gP(d[2]));
    for (int i = 0; i < 200; ++i) {
      V3 target = madd(d[0], this->uniform(0, 1), sub(d[2], d[0]));
      V3 from = madd(target, 3, this->runit());
      rt::TriangleHit<GA> h;
      h.t = F(-7);
      EXPECT_FALSE(GA::intersect(GA::line(this->gP(from), this->gP(target)), tg, F(-100), F(100), h));
      EXPECT_EQ(h.t, F(-7));  // untouched
    }
  }
}

// compose and renormalize: V_B V_A and V / sqrt(<V ~V>_0).
TYPED_TEST(GA5DvsLA3D, ComposedAndRenormalizedMotions) {
  rt::test::expect_motion_chains<typename TypeParam::GA, typename TypeParam::LA>(TestFixture::tol);
}

}  // namespace

// The traversal form and the axis-plane crossing against 3D LA's,
// and watertightness through shared edges and vertices (../traversal_checks.hpp).
TYPED_TEST(GA5DvsLA3D, AxisCrossings) {
  rt::test::expect_axis_crossings_match_la3d<typename TypeParam::GA>(10, TestFixture::tol);
}
TYPED_TEST(GA5DvsLA3D, Lanes) { rt::test::expect_lanes_keep_every_hit<typename TypeParam::GA>(12, TestFixture::tol); }
TYPED_TEST(GA5DvsLA3D, CoincidentFaces) {
  rt::test::expect_coincident_faces_take_the_lower<typename TypeParam::GA>(13);
}
TYPED_TEST(GA5DvsLA3D, Watertight) {
  using GA = typename TypeParam::GA;
  rt::test::expect_watertight<GA>(11, rt::test::watertight_jitters<typename GA::Scalar>());
}
