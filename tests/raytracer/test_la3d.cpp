// The 3D LA model's computations: reflection, Snell's law, total internal
// reflection, intersections, transformations, degenerate triangles.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../models/motion_chains.hpp"
#include "models/la3d.hpp"

namespace {

using M = rt::LA3D<double>;
static_assert(rt::Model<rt::LA3D<double>>);
static_assert(rt::Model<rt::LA3D<float>>);

M::Direction random_unit(std::mt19937_64& g) {
  std::normal_distribution<double> n;
  for (;;) {
    M::Direction d{n(g), n(g), n(g)};
    double l = std::sqrt(M::dot(d, d));
    if (l > 1e-3) return M::mul(1 / l, d);
  }
}

// A random line through a point of the plane z = 0 (normal +z), arriving from above.
struct Setup {
  M::Plane p;
  M::Line l;
  M::Point at;
};
Setup random_setup(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(-3, 3);
  M::Direction n = random_unit(g);
  M::Point at{u(g), u(g), u(g)};
  M::Plane p = M::plane(at, n);
  M::Direction d = random_unit(g);
  if (M::dot(d, n) > -0.05) d = M::madd(d, -2 * M::dot(d, n), n);  // make it point into the plane
  if (M::dot(d, n) > -0.05) d = M::mul(-1, n);
  M::Line l{M::madd(at, -u(g) - 4, d), d};
  return {p, l, at};
}

TEST(LA3D, ReflectionPreservesTheAngle) {
  std::mt19937_64 g(1);
  for (int i = 0; i < 10000; ++i) {
    auto [p, l, at] = random_setup(g);
    M::Line r = M::reflect(l, p, at);
    EXPECT_NEAR(M::cos_angle(r, p), -M::cos_angle(l, p), 1e-12);
    EXPECT_NEAR(M::dot(r.u, r.u), 1, 1e-12);
    // The reflected direction stays in the plane of incidence.
    EXPECT_NEAR(M::dot(r.u, M::cross_product(l.u, p.n)), 0, 1e-12);
    EXPECT_NEAR(M::signed_distance(r.q, p), 0, 1e-12);
  }
}

TEST(LA3D, RefractionObeysSnell) {
  std::mt19937_64 g(2);
  std::uniform_real_distribution<double> eta_d(0.4, 2.5);
  int refracted = 0;
  for (int i = 0; i < 10000; ++i) {
    auto [p, l, at] = random_setup(g);
    double eta = eta_d(g);
    M::Line t;
    double c1 = M::cos_angle(l, p), s1 = std::sqrt(M::dot(M::cross_product(l.u, p.n), M::cross_product(l.u, p.n)));
    bool ok = M::refract(l, p, at, eta, t);
    ASSERT_EQ(ok, eta * s1 <= 1) << "eta " << eta << " sin " << s1;
    if (!ok) continue;
    ++refracted;
    double c2 = M::cos_angle(t, p), s2 = std::sqrt(M::dot(M::cross_product(t.u, p.n), M::cross_product(t.u, p.n)));
    EXPECT_NEAR(M::dot(t.u, t.u), 1, 1e-12);
    EXPECT_NEAR(s2, eta * s1, 1e-9);                                 // sin phi2 / sin phi1 = eta1 / eta2
    EXPECT_GT(c1 * c2, 0);                                           // it goes through
    EXPECT_NEAR(M::dot(t.u, M::cross_product(l.u, p.n)), 0, 1e-12);  // plane of incidence
  }
  EXPECT_GT(refracted, 4000);
}

TEST(LA3D, TotalInternalReflectionAtAndBeyondTheCriticalAngle) {
  M::Plane p = M::plane(M::point(0, 0, 0), M::direction(0, 0, 1));
  double eta = 1.5;                      // glass to air
  double critical = std::asin(1 / eta);  // sin phi = 1 / eta
  for (double extra : {0.0, 1e-12, 1e-6, 0.01, 0.3, 0.6}) {
    double phi = critical + extra;
    M::Line l{M::point(0, 0, 1), M::direction(std::sin(phi), 0, -std::cos(phi))};
    M::Line t{M::point(7, 7, 7), M::direction(7, 7, 7)};
    bool ok = M::refract(l, p, M::point(0, 0, 0), eta, t);
    if (extra == 0) {
      // Exactly at the critical angle the radicand is 0 up to rounding:
      // either TIR, or a grazing ray along the plane; never NaN.
      if (ok) {
        EXPECT_NEAR(M::cos_angle(t, p), 0, 1e-6);
      }
    } else {
      EXPECT_FALSE(ok) << "phi " << phi;
    }
    EXPECT_FALSE(std::isnan(t.u.x) || std::isnan(t.u.y) || std::isnan(t.u.z));
    M::Line r = M::reflect(l, p, M::point(0, 0, 0));
    EXPECT_FALSE(std::isnan(r.u.x) || std::isnan(r.u.y) || std::isnan(r.u.z));
  }
}

TEST(LA3D, NormalIncidencePassesStraight) {
  std::mt19937_64 g(3);
  for (double eta : {1 / 1.5, 1.5, 1.0, 2.4}) {
    for (int i = 0; i < 100; ++i) {
      M::Direction n = random_unit(g);
      M::Point at{1, 2, 3};
      M::Plane p = M::plane(at, n);
      for (double s : {1.0, -1.0}) {
        M::Line l{M::madd(at, -2 * s, n), M::mul(s, n)};
        M::Line t;
        ASSERT_TRUE(M::refract(l, p, at, eta, t));
        EXPECT_NEAR(M::dot(t.u, l.u), 1, 1e-12);
      }
    }
  }
}

TEST(LA3D, LinePlaneCrossing) {
  M::Plane p = M::plane(M::point(0, 0, 2), M::direction(0, 0, 1));
  auto c = M::cross(M::line(M::point(0, 0, 0), M::point(0, 0, 1)), p);
  EXPECT_DOUBLE_EQ(c.t, 2);
  EXPECT_FALSE(c.positive_first);
  c = M::cross(M::line(M::point(0, 0, 5), M::point(0, 0, 4)), p);
  EXPECT_DOUBLE_EQ(c.t, 3);
  EXPECT_TRUE(c.positive_first);
  c = M::cross(M::line(M::point(0, 0, 5), M::point(1, 0, 5)), p);  // parallel, above
  EXPECT_TRUE(std::isinf(c.t) && c.t > 0);
  EXPECT_TRUE(c.positive_first);
  c = M::cross(M::line(M::point(0, 0, -5), M::point(1, 0, -5)), p);  // parallel, below
  EXPECT_TRUE(std::isinf(c.t));
  EXPECT_FALSE(c.positive_first);
}

TEST(LA3D, LineSphere) {
  M::Sphere s = M::sphere(M::point(1, 2, 3), 2);
  double t0, t1;
  ASSERT_TRUE(M::intersect(M::line(M::point(1, 2, -7), M::point(1, 2, 0)), s, t0, t1));
  EXPECT_NEAR(t0, 8, 1e-12);
  EXPECT_NEAR(t1, 12, 1e-12);
  EXPECT_FALSE(M::intersect(M::line(M::point(3.01, 2, -7), M::point(3.01, 2, 0)), s, t0, t1));
  ASSERT_TRUE(M::intersect(M::line(M::point(2.99, 2, -7), M::point(2.99, 2, 0)), s, t0, t1));
}

TEST(LA3D, TransformsAgree) {
  std::mt19937_64 g(4);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int i = 0; i < 1000; ++i) {
    rt::Motion m =
        rt::then(rt::Motion::rotation({u(g), u(g), u(g)}, u(g)), rt::Motion::translation({u(g), u(g), u(g)}));
    M::Transform T = M::transform(m);
    M::Point a{u(g), u(g), u(g)}, b{u(g), u(g), u(g)};
    M::Direction n = random_unit(g);
    // Distances are preserved; lines and planes move with their points.
    EXPECT_NEAR(M::distance(M::apply(T, a), M::apply(T, b)), M::distance(a, b), 1e-12);
    M::Line l = M::apply(T, M::line(a, b));
    M::Line l2 = M::line(M::apply(T, a), M::apply(T, b));
    EXPECT_NEAR(M::cos_angle(l, l2), 1, 1e-12);
    EXPECT_NEAR(M::distance(l.q, l2.q), 0, 1e-12);
    M::Plane p = M::apply(T, M::plane(a, n));
    M::Plane p2 = M::plane(M::apply(T, a), M::rotate(T, n));
    EXPECT_NEAR(M::signed_distance(M::apply(T, b), p), M::signed_distance(M::apply(T, b), p2), 1e-12);
    EXPECT_NEAR(M::signed_distance(M::apply(T, b), p), M::signed_distance(b, M::plane(a, n)), 1e-12);
    // The plain Motion agrees with the model.
    auto r = m.rotate({a.x, a.y, a.z});
    auto q = M::apply(T, a);
    EXPECT_NEAR(q.x, r[0] + m.t[0], 1e-12);
    EXPECT_NEAR(q.y, r[1] + m.t[1], 1e-12);
    EXPECT_NEAR(q.z, r[2] + m.t[2], 1e-12);
    // axis-angle and matrix views of the same rotation.
    rt::Vec3d axis;
    double angle;
    m.axis_angle(axis, angle);
    rt::Motion m2 = rt::Motion::rotation(axis, angle);
    auto r2 = m2.rotate({a.x, a.y, a.z});
    EXPECT_NEAR(r2[0], r[0], 1e-12);
    rt::Motion m3 = rt::Motion::from_matrix(m.matrix(), m.t);
    auto r3 = m3.rotate({a.x, a.y, a.z});
    EXPECT_NEAR(r3[1], r[1], 1e-12);
  }
}

TEST(LA3D, TriangleHitAndBarycentrics) {
  M::Point a{0, 0, 0}, b{2, 0, 0}, c{0, 2, 0};
  M::Triangle tri = M::triangle(a, b, c);
  rt::TriangleHit<M> h;
  ASSERT_TRUE(M::intersect(M::line(M::point(0.5, 0.25, 3), M::point(0.5, 0.25, 0)), tri, 0, 1e30, h));
  EXPECT_NEAR(h.t, 3, 1e-12);
  EXPECT_NEAR(h.b1, 0.25, 1e-12);
  EXPECT_NEAR(h.b2, 0.125, 1e-12);
  EXPECT_FALSE(M::intersect(M::line(M::point(1.5, 1.5, 3), M::point(1.5, 1.5, 0)), tri, 0, 1e30, h));
  EXPECT_FALSE(M::intersect(M::line(M::point(0.5, 0.25, 3), M::point(0.5, 0.25, 0)), tri, 0, 2.9, h));
  // Parallel to the plane: no hit.
  EXPECT_FALSE(M::intersect(M::line(M::point(0.5, 0.25, 0), M::point(0.6, 0.25, 0)), tri, -1e30, 1e30, h));
}

TEST(LA3D, DegenerateTrianglesNeverHit) {
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u(-1, 1);
  M::Point p{0.3, 0.2, 0.1}, q{1, 1, 1};
  M::Triangle tris[] = {M::triangle(p, p, p), M::triangle(p, q, q), M::triangle(p, q, M::madd(p, 0.5, M::sub(q, p)))};
  for (const auto& tri : tris) {
    for (int i = 0; i < 10000; ++i) {
      M::Line l = M::line(M::point(u(g), u(g), u(g)), M::point(u(g), u(g), u(g)));
      rt::TriangleHit<M> h;
      EXPECT_FALSE(M::intersect(l, tri, -1e30, 1e30, h));
      auto c = M::cross(l, M::plane_of(tri));
      (void)c;
    }
  }
}

// compose and renormalize: R_B R_A, R_B t_A + t_B, and
// Gram-Schmidt, against the plain Motion's quaternions (and itself).
TEST(LA3D, ComposedAndRenormalizedMotions) {
  rt::test::expect_motion_chains<rt::LA3D<double>, rt::LA3D<double>>(1e-9);
  rt::test::expect_motion_chains<rt::LA3D<float>, rt::LA3D<float>>(1e-4);
}

}  // namespace
