// The 3D GA model's computations against 3D LA's, on seeded random inputs,
// in both generated implementations (specialized, generic) and both float
// types; and the degenerate cases, where GA3D must give 3D LA's verdict.
//
// Tolerance: |ga - la| <= tol * max(1, s), where s is the magnitude of the
// quantity (or of the inputs it is computed from, e.g. |q| / |u . n| for a
// crossing parameter), with tol = 1e-9 in double and 1e-4 in float. Both
// models get the same inputs, made from the same double numbers.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <type_traits>

#include "../traversal_checks.hpp"
#include "../motion_chains.hpp"
#include "../vs_la3d.hpp"
#include "assets/detail/vec_ops.hpp"
#include "models/ga3d.hpp"
#include "models/la3d.hpp"

namespace {

static_assert(rt::Model<rt::GA3D<double, e3ga::impl<double>::specialized>>);
static_assert(rt::Model<rt::GA3D<double, e3ga::impl<double>::generic>>);
static_assert(rt::Model<rt::GA3D<float, e3ga::impl<float>::specialized>>);
static_assert(rt::Model<rt::GA3D<float, e3ga::impl<float>::generic>>);

using V3 = rt::Vec3d;
using rt::detail::add;
using rt::detail::cross;
using rt::detail::dot;
using rt::detail::length;
using rt::detail::madd;
using rt::detail::sub;

template <class F_, class A_, bool Specialized>
struct Config {
  using F = F_;
  using GA = rt::GA3D<F, A_>;
  using LA = rt::LA3D<F>;
  static constexpr bool specialized = Specialized;
  static constexpr double tol = std::is_same_v<F, double> ? 1e-9 : 1e-4;
};
using Configs = ::testing::Types<
    Config<double, e3ga::impl<double>::specialized, true>, Config<double, e3ga::impl<double>::generic, false>,
    Config<float, e3ga::impl<float>::specialized, true>, Config<float, e3ga::impl<float>::generic, false>>;

template <class C>
class GA3DvsLA3D : public rt::test::VsLA3D<C, 12345> {
 protected:
  using Base = rt::test::VsLA3D<C, 12345>;
  using typename Base::Model;
  using typename Base::Reference;

  void SetUp() override { e3ga::reset_fallbacks(); }
  void TearDown() override {
    // Every computation of the specialized implementation is specialized.
    if constexpr (C::specialized) {
      EXPECT_EQ(e3ga::fallback_total(), 0u);
      for (const auto& r : e3ga::fallback_report())
        if (r.count) ADD_FAILURE() << "fallback " << r.function << "(" << r.arguments << ") x" << r.count;
    }
  }

  // The plane's normal b* and distance, in plain numbers.
  static V3 normal(const typename Model::Plane& p) { return Model::coordinates(dual(p.b)); }
  static V3 normal(const typename Reference::Plane& p) { return Reference::coordinates(p.n); }
};
TYPED_TEST_SUITE(GA3DvsLA3D, Configs, rt::test::ConfigNames);

// Equations (13)-(15): points, directions, lines and planes moved by R x R~ + t.
TYPED_TEST(GA3DvsLA3D, TransformedPointsLinesPlanes) {
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  for (int i = 0; i < 2000; ++i) {
    rt::Motion m = this->rmotion();
    auto Tg = GA::transform(m);
    auto Tl = LA::transform(m);
    V3 q = this->rpoint(), a = this->rpoint(), b = this->rpoint(), n = this->runit();
    this->near3(GA::coordinates(GA::apply(Tg, this->gP(q))), LA::coordinates(LA::apply(Tl, this->lP(q))), 10, "point",
                i);
    this->near3(GA::coordinates(GA::rotate(Tg, this->gD(n))), LA::coordinates(LA::rotate(Tl, this->lD(n))), 1,
                "direction", i);
    auto lg = GA::apply(Tg, GA::line(this->gP(a), this->gP(b)));
    auto ll = LA::apply(Tl, LA::line(this->lP(a), this->lP(b)));
    this->near3(GA::coordinates(lg.q), LA::coordinates(ll.q), 10, "line point", i);
    this->near3(GA::coordinates(lg.u), LA::coordinates(ll.u), 1, "line direction", i);
    auto pg = GA::apply(Tg, GA::plane(this->gP(q), this->gD(n)));
    auto pl = LA::apply(Tl, LA::plane(this->lP(q), this->lD(n)));
    this->near3(this->normal(pg), this->normal(pl), 1, "plane normal", i);
    this->near(pg.delta, pl.delta, 10, "plane distance", i);
  }
  // The identity motion leaves everything as it is.
  auto Tg = GA::transform(rt::Motion{});
  V3 q{1.5, -2, 3};
  this->near3(GA::coordinates(GA::apply(Tg, this->gP(q))), q, 1, "identity", 0);
}

TYPED_TEST(GA3DvsLA3D, PrimitivesFromCoordinates) {
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  for (int i = 0; i < 2000; ++i) {
    V3 a = this->rpoint(), b = this->rpoint(), c = this->rpoint(), n = this->rpoint(2);
    this->near3(GA::coordinates(GA::line(this->gP(a), this->gP(b)).u),
                LA::coordinates(LA::line(this->lP(a), this->lP(b)).u), 1, "line direction", i);
    auto pg = GA::plane(this->gP(a), this->gD(n));
    auto pl = LA::plane(this->lP(a), this->lD(n));
    this->near3(this->normal(pg), this->normal(pl), 1, "plane normal", i);
    this->near(pg.delta, pl.delta, 10, "plane distance", i);
    auto tg = GA::triangle(this->gP(a), this->gP(b), this->gP(c));
    auto tl = LA::triangle(this->lP(a), this->lP(b), this->lP(c));
    // The condition number of the face normal is about |e1| |e2| / |e1 x e2|.
    double cond = length(sub(b, a)) * length(sub(c, a)) / length(cross(sub(b, a), sub(c, a)));
    this->near3(this->normal(GA::plane_of(tg)), this->normal(LA::plane_of(tl)), cond, "face normal", i);
    this->near(GA::plane_of(tg).delta, LA::plane_of(tl).delta, 10 * cond, "face distance", i);
    V3 w{this->uniform(-1, 1), this->uniform(-1, 1), this->uniform(-1, 1)};
    this->near3(GA::coordinates(GA::blend(this->gD(a), this->gD(b), this->gD(c), w[0], w[1], w[2])),
                LA::coordinates(LA::blend(this->lD(a), this->lD(b), this->lD(c), w[0], w[1], w[2])), 10, "blend", i);
  }
}

// Equation (16) as the BSP uses it: crossing parameter and side.
TYPED_TEST(GA3DvsLA3D, CrossingParameters) {
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  for (int i = 0; i < 5000; ++i) {
    V3 a = this->rpoint(), b = this->rpoint(), at = this->rpoint(), n = this->runit();
    auto lg = GA::line(this->gP(a), this->gP(b));
    auto ll = LA::line(this->lP(a), this->lP(b));
    auto pg = GA::plane(this->gP(at), this->gD(n));
    auto pl = LA::plane(this->lP(at), this->lD(n));
    rt::Crossing<typename TypeParam::F> cg = GA::cross(lg, pg), cl = LA::cross(ll, pl);
    double un = std::abs(dot(LA::coordinates(ll.u), n));
    if (un < 1e-3) continue;  // ill-conditioned; the parallel case is tested below
    this->near(cg.t, cl.t, 20 / un, "crossing t", i);
    ASSERT_EQ(cg.positive_first, cl.positive_first) << i;
    // Signed distances and the angle with the plane normal.
    this->near(GA::signed_distance(this->gP(a), pg), LA::signed_distance(this->lP(a), pl), 10, "signed distance", i);
    this->near(GA::cos_angle(lg, pg), LA::cos_angle(ll, pl), 1, "cos_angle(line, plane)", i);
  }
}

// Line-triangle: (16) and the barycentric inside test.
TYPED_TEST(GA3DvsLA3D, TriangleHits) {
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
    double un = std::abs(dot(LA::coordinates(ll.u), LA::coordinates(tl.p.n)));
    if (un < 0.05) continue;
    rt::TriangleHit<GA> hg;
    rt::TriangleHit<LA> hl;
    F inf = std::numeric_limits<F>::infinity();
    bool okg = GA::intersect(lg, tg, F(0), inf, hg), okl = LA::intersect(ll, tl, F(0), inf, hl);
    // Near an edge, float may decide either way.
    double margin = std::min({w1, w2, 1 - w1 - w2});
    if (std::abs(margin) < 1e3 * this->tol) continue;
    ++compared;
    ASSERT_EQ(okg, okl) << "case " << i << " margin " << margin;
    if (!okl) continue;
    ++hits;
    double cond = 10 * length(e1) * length(e2) / area2 / un;
    this->near(hg.t, hl.t, cond, "hit t", i);
    this->near(hg.b1, hl.b1, cond, "hit b1", i);
    this->near(hg.b2, hl.b2, cond, "hit b2", i);
    this->near3(GA::coordinates(hg.point), LA::coordinates(hl.point), cond, "hit point", i);
    // tmin and tmax bound the hit alike.
    ASSERT_EQ(GA::intersect(lg, tg, F(0), F(hl.t * 0.5), hg), false);
    ASSERT_EQ(GA::intersect(lg, tg, F(hl.t * 1.5), inf, hg), false);
  }
  EXPECT_GT(compared, 1000);
  EXPECT_GT(hits, 500);
}

// Line-sphere: (7)-(9).
TYPED_TEST(GA3DvsLA3D, SphereIntervals) {
  using F = typename TypeParam::F;
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  int hits = 0;
  for (int i = 0; i < 5000; ++i) {
    V3 c = this->rpoint(), a = this->rpoint(10), b = add(c, this->rpoint(3));
    double rho = this->uniform(0.2, 3);
    auto sg = GA::sphere(this->gP(c), F(rho));
    auto sl = LA::sphere(this->lP(c), F(rho));
    auto lg = GA::line(this->gP(a), this->gP(b));
    auto ll = LA::line(this->lP(a), this->lP(b));
    F g0 = 0, g1 = 0, l0 = 0, l1 = 0;
    bool okg = GA::intersect(lg, sg, g0, g1), okl = LA::intersect(ll, sl, l0, l1);
    // How far from tangent: 1 - dn^2, in plain numbers.
    V3 u = LA::coordinates(ll.u), ac = sub(c, a);
    V3 dc = madd(ac, -dot(ac, u), u);
    double slack = 1 - dot(dc, dc) / (rho * rho);
    if (std::abs(slack) < 1e3 * this->tol) continue;  // the tangent case is tested below
    ASSERT_EQ(okg, okl) << "case " << i << " slack " << slack;
    if (!okl) continue;
    ++hits;
    double cond = 20 * (1 + length(ac) * length(ac) / (rho * rho)) / std::sqrt(std::abs(slack));
    this->near(g0, l0, cond, "sphere t0", i);
    this->near(g1, l1, cond, "sphere t1", i);
  }
  EXPECT_GT(hits, 500);
}

// Reflection (17), refraction (12) through n = b*, and the angles.
TYPED_TEST(GA3DvsLA3D, ReflectedAndRefractedLines) {
  using F = typename TypeParam::F;
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  int refracted = 0, total_internal = 0;
  for (int i = 0; i < 5000; ++i) {
    V3 at = this->rpoint(), n = this->runit(), d = this->runit();
    if (std::abs(dot(d, n)) < 1e-3) continue;
    V3 from = madd(at, -this->uniform(1, 6), d);
    double eta = this->uniform(0.4, 2.5);
    auto pg = GA::plane(this->gP(at), this->gD(n));
    auto pl = LA::plane(this->lP(at), this->lD(n));
    auto lg = GA::line(this->gP(from), this->gP(at));
    auto ll = LA::line(this->lP(from), this->lP(at));
    auto rg = GA::reflect(lg, pg, this->gP(at));
    auto rl = LA::reflect(ll, pl, this->lP(at));
    this->near3(GA::coordinates(rg.q), LA::coordinates(rl.q), 5, "reflected point", i);
    this->near3(GA::coordinates(rg.u), LA::coordinates(rl.u), 1, "reflected direction", i);
    this->near(GA::cos_angle(rg, lg), LA::cos_angle(rl, ll), 1, "cos_angle(line, line)", i);
    this->near(GA::cos_angle(rg, pg), LA::cos_angle(rl, pl), 1, "cos_angle(reflected, plane)", i);
    typename GA::Line tg{};
    typename LA::Line tl{};
    bool okg = GA::refract(lg, pg, this->gP(at), F(eta), tg), okl = LA::refract(ll, pl, this->lP(at), F(eta), tl);
    double cos1 = dot(d, n), radicand = 1 - eta * eta * (1 - cos1 * cos1);
    if (std::abs(radicand) < 1e3 * this->tol) continue;  // the critical angle is tested below
    ASSERT_EQ(okg, okl) << "case " << i;
    if (!okl) {
      ++total_internal;
      continue;
    }
    ++refracted;
    double cond = 10 / std::sqrt(std::abs(radicand));
    this->near3(GA::coordinates(tg.q), LA::coordinates(tl.q), 5, "refracted point", i);
    this->near3(GA::coordinates(tg.u), LA::coordinates(tl.u), cond, "refracted direction", i);
  }
  EXPECT_GT(refracted, 1000);
  EXPECT_GT(total_internal, 200);
}

TYPED_TEST(GA3DvsLA3D, Distances) {
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  for (int i = 0; i < 2000; ++i) {
    V3 a = this->rpoint(), b = this->rpoint();
    this->near(GA::distance(this->gP(a), this->gP(b)), LA::distance(this->lP(a), this->lP(b)), 10, "distance", i);
  }
  EXPECT_EQ(GA::distance(this->gP({1, 2, 3}), this->gP({1, 2, 3})), 0);
}

// ---- degenerate and near-degenerate cases: 3D LA's verdict ----

TYPED_TEST(GA3DvsLA3D, LineParallelToAPlane) {
  using F = typename TypeParam::F;
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  const F inf = std::numeric_limits<F>::infinity();
  for (double z : {1.0, -1.0, 0.0}) {
    for (int axis = 0; axis < 3; ++axis) {
      V3 n{0, 0, 0}, q{0.5, -0.25, 2}, u{1, 2, 3};
      n[axis] = 1;
      u[axis] = 0;
      q[axis] = 2 + z;
      // The BSP's splitting planes: through (2, 2, 2), normal +axis.
      auto pg = GA::plane(this->gP({2, 2, 2}), this->gD(n));
      auto pl = LA::plane(this->lP({2, 2, 2}), this->lD(n));
      auto lg = GA::line(this->gP(q), this->gP(add(q, u)));
      auto ll = LA::line(this->lP(q), this->lP(add(q, u)));
      auto cg = GA::cross(lg, pg), cl = LA::cross(ll, pl);
      EXPECT_EQ(cl.t, inf);
      EXPECT_EQ(cg.t, inf) << "axis " << axis << " side " << z;
      EXPECT_EQ(cg.positive_first, cl.positive_first) << "axis " << axis << " side " << z;
      EXPECT_EQ(GA::cos_angle(lg, pg), 0);
      // A triangle in that plane is never hit by the parallel line.
      V3 A{2, 2, 2}, B{2, 2, 2}, C{2, 2, 2};
      B[(axis + 1) % 3] += 3;
      C[(axis + 2) % 3] += 3;
      rt::TriangleHit<GA> hg;
      rt::TriangleHit<LA> hl;
      EXPECT_EQ(GA::intersect(lg, GA::triangle(this->gP(A), this->gP(B), this->gP(C)), F(-100), inf, hg),
                LA::intersect(ll, LA::triangle(this->lP(A), this->lP(B), this->lP(C)), F(-100), inf, hl));
    }
  }
}

TYPED_TEST(GA3DvsLA3D, LineTangentToOrMissingASphere) {
  using F = typename TypeParam::F;
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  // Sphere of radius 2 around (1, 1, 1); lines along x at height 1 + y.
  for (double y : {2.0, 2.0 - 1e-3, 2.0 + 1e-3, 2.5, 10.0, 0.0, -2.0}) {
    V3 c{1, 1, 1}, a{-5, 1 + y, 1}, b{5, 1 + y, 1};
    auto sg = GA::sphere(this->gP(c), F(2));
    auto sl = LA::sphere(this->lP(c), F(2));
    F g0 = 7, g1 = 7, l0 = 7, l1 = 7;
    bool okg = GA::intersect(GA::line(this->gP(a), this->gP(b)), sg, g0, g1);
    bool okl = LA::intersect(LA::line(this->lP(a), this->lP(b)), sl, l0, l1);
    EXPECT_EQ(okg, okl) << "height " << y;
    EXPECT_EQ(okl, std::abs(y) <= 2) << "height " << y;
    if (okg) {
      EXPECT_FALSE(std::isnan(g0) || std::isnan(g1));
      EXPECT_LE(g0, g1);
      this->near(g0, l0, 1e4, "t0", 0);  // sqrt near tangency: error ~ sqrt(eps)
      this->near(g1, l1, 1e4, "t1", 0);
    }
  }
  // Exactly tangent: one point, t0 == t1 == 6.
  F t0 = 0, t1 = 0;
  ASSERT_TRUE(GA::intersect(GA::line(this->gP({-5, 3, 1}), this->gP({5, 3, 1})), GA::sphere(this->gP({1, 1, 1}), F(2)),
                            t0, t1));
  EXPECT_EQ(t0, 6);
  EXPECT_EQ(t1, 6);
}

TYPED_TEST(GA3DvsLA3D, TotalInternalReflection) {
  using F = typename TypeParam::F;
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  auto pg = GA::plane(this->gP({0, 0, 0}), this->gD({0, 0, 1}));
  auto pl = LA::plane(this->lP({0, 0, 0}), this->lD({0, 0, 1}));
  double eta = 1.5;  // glass to air
  double critical = std::asin(1 / eta);
  for (double extra : {-0.3, -1e-3, 0.0, 1e-6, 1e-3, 0.01, 0.3, 0.6}) {
    double phi = critical + extra;
    V3 from{-std::sin(phi), 0, std::cos(phi)};
    auto lg = GA::line(this->gP(from), this->gP({0, 0, 0}));
    auto ll = LA::line(this->lP(from), this->lP({0, 0, 0}));
    typename GA::Line tg{this->gP({7, 7, 7}), this->gD({7, 7, 7})};
    typename LA::Line tl{this->lP({7, 7, 7}), this->lD({7, 7, 7})};
    bool okg = GA::refract(lg, pg, this->gP({0, 0, 0}), F(eta), tg);
    bool okl = LA::refract(ll, pl, this->lP({0, 0, 0}), F(eta), tl);
    EXPECT_EQ(okg, okl) << "phi - critical " << extra;
    V3 u = GA::coordinates(tg.u);
    EXPECT_FALSE(std::isnan(u[0]) || std::isnan(u[1]) || std::isnan(u[2]));
    if (!okg) {
      EXPECT_EQ(u[0], 7) << "out is untouched on total internal reflection";
    }
    V3 r = GA::coordinates(GA::reflect(lg, pg, this->gP({0, 0, 0})).u);
    this->near3(r, LA::coordinates(LA::reflect(ll, pl, this->lP({0, 0, 0})).u), 1, "reflected", 0);
  }
}

TYPED_TEST(GA3DvsLA3D, DegenerateTrianglesNeverHit) {
  using F = typename TypeParam::F;
  using GA = typename TypeParam::GA;
  using LA = typename TypeParam::LA;
  const F inf = std::numeric_limits<F>::infinity();
  const std::array<std::array<V3, 3>, 3> cases{{{{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}},    // collinear
                                                {{{1, 2, 3}, {1, 2, 3}, {0, 1, 0}}},    // two corners equal
                                                {{{1, 2, 3}, {1, 2, 3}, {1, 2, 3}}}}};  // a point
  for (const auto& c : cases) {
    auto tg = GA::triangle(this->gP(c[0]), this->gP(c[1]), this->gP(c[2]));
    auto tl = LA::triangle(this->lP(c[0]), this->lP(c[1]), this->lP(c[2]));
    for (int i = 0; i < 200; ++i) {
      V3 target = madd(c[0], this->uniform(0, 1), sub(c[2], c[0]));
      V3 from = madd(target, 3, this->runit());
      rt::TriangleHit<GA> hg;
      rt::TriangleHit<LA> hl;
      bool okg = GA::intersect(GA::line(this->gP(from), this->gP(target)), tg, F(-10), inf, hg);
      bool okl = LA::intersect(LA::line(this->lP(from), this->lP(target)), tl, F(-10), inf, hl);
      EXPECT_FALSE(okg);
      EXPECT_EQ(okg, okl);
      EXPECT_FALSE(std::isnan(hg.t));
    }
  }
}

// compose and renormalize: R_B R_A and R / |R|.
TYPED_TEST(GA3DvsLA3D, ComposedAndRenormalizedMotions) {
  rt::test::expect_motion_chains<typename TypeParam::GA, typename TypeParam::LA>(TestFixture::tol);
}

}  // namespace

// The traversal form and the axis-plane crossing against 3D LA's,
// and watertightness through shared edges and vertices (../traversal_checks.hpp).
TYPED_TEST(GA3DvsLA3D, AxisCrossings) {
  rt::test::expect_axis_crossings_match_la3d<typename TypeParam::GA>(10, TestFixture::tol);
}
TYPED_TEST(GA3DvsLA3D, Lanes) { rt::test::expect_lanes_keep_every_hit<typename TypeParam::GA>(12, TestFixture::tol); }
TYPED_TEST(GA3DvsLA3D, CoincidentFaces) {
  rt::test::expect_coincident_faces_take_the_lower<typename TypeParam::GA>(13);
}
TYPED_TEST(GA3DvsLA3D, Watertight) {
  using GA = typename TypeParam::GA;
  rt::test::expect_watertight<GA>(11, rt::test::watertight_jitters<typename GA::Scalar>());
}
