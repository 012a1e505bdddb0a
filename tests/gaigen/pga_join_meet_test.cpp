// The regressive product of pga3 (tests/gaigen/specs/pga3.gaspec) by its
// geometric meaning in 3D projective GA, where a plane a x + b y + c z + d = 0
// is the vector a e1 + b e2 + c e3 + d e0 and a point is the outer product
// (the meet) of three planes through it: the join of points (rp) passes
// through them, the meet of planes (op) contains the points on both, each
// with the orientation docs/spec-format.md states; and rp's sign against
// J(J(a) ^ J(b)), the join of ganja.js and klein (J the sign-free relabeling
// of their duals), as stated there. Specialized functions, both float types.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pga3.hpp"

namespace {

template <class Plane>
Plane plane_of(double a, double b, double c, double d) {
  using F = decltype(Plane{}.e0);
  return Plane{F(d), F(a), F(b), F(c)};
}

// The point (x, y, z): the meet of the planes x' = x, y' = y, z' = z, which
// is e123 + x e032 + y e013 + z e021 (e123 coordinate 1).
template <class Plane>
auto point_at(double x, double y, double z) {
  return op(op(plane_of<Plane>(1, 0, 0, -x), plane_of<Plane>(0, 1, 0, -y)), plane_of<Plane>(0, 0, 1, -z));
}

template <class Plane, class Line, class Point>
void check_join_and_meet(double tol) {
  std::mt19937 rng(2929);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int trial = 0; trial < 50; ++trial) {
    SCOPED_TRACE(trial);
    const double p[3] = {u(rng), u(rng), u(rng)}, q[3] = {u(rng), u(rng), u(rng)}, s[3] = {u(rng), u(rng), u(rng)};
    const Point P = point_at<Plane>(p[0], p[1], p[2]), Q = point_at<Plane>(q[0], q[1], q[2]),
                R = point_at<Plane>(s[0], s[1], s[2]);
    ASSERT_NEAR(P.e1_e2_e3, 1, tol);
    ASSERT_NEAR(P.e0_e2_e3, -p[0], tol);  // e032 = -e023: the coordinate on e0^e2^e3 is -x
    // The join of two points is the line through them, from P to Q: its
    // direction (e23, e31, e12) is Q - P, and both points lie on it (their
    // join with it, a plane, is zero).
    const Line L = rp(P, Q);
    EXPECT_NEAR(L.e2_e3, q[0] - p[0], tol);
    EXPECT_NEAR(L.e3_e1, q[1] - p[1], tol);
    EXPECT_NEAR(L.e1_e2, q[2] - p[2], tol);
    for (const Point& X : {P, Q}) {
      const Plane on = rp(L, X);
      EXPECT_NEAR(std::abs(on.e0) + std::abs(on.e1) + std::abs(on.e2) + std::abs(on.e3), 0, tol);
    }
    // The join of the line and a third point is the plane through all three
    // (each point's outer product with it, a pseudoscalar, is zero), its
    // normal (e1, e2, e3) (Q - P) x (R - P) and its e0 coordinate -n.P.
    const Plane T = rp(L, R);
    const double d1[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]}, d2[3] = {s[0] - p[0], s[1] - p[1], s[2] - p[2]};
    const double n[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
    EXPECT_NEAR(T.e1, n[0], tol * 10);
    EXPECT_NEAR(T.e2, n[1], tol * 10);
    EXPECT_NEAR(T.e3, n[2], tol * 10);
    EXPECT_NEAR(T.e0, -(n[0] * p[0] + n[1] * p[1] + n[2] * p[2]), tol * 10);
    for (const Point& X : {P, Q, R}) EXPECT_NEAR(op(T, X).e0_e1_e2_e3, 0, tol * 10);
    // The meet of two planes through R is a line that contains R (R's join
    // with it is zero), its direction the cross product of their normals.
    const double m1[3] = {u(rng), u(rng), u(rng)}, m2[3] = {u(rng), u(rng), u(rng)};
    const Plane A = plane_of<Plane>(m1[0], m1[1], m1[2], -(m1[0] * s[0] + m1[1] * s[1] + m1[2] * s[2]));
    const Plane B = plane_of<Plane>(m2[0], m2[1], m2[2], -(m2[0] * s[0] + m2[1] * s[1] + m2[2] * s[2]));
    const Line M = op(A, B);
    EXPECT_NEAR(M.e2_e3, m1[1] * m2[2] - m1[2] * m2[1], tol * 10);
    EXPECT_NEAR(M.e3_e1, m1[2] * m2[0] - m1[0] * m2[2], tol * 10);
    EXPECT_NEAR(M.e1_e2, m1[0] * m2[1] - m1[1] * m2[0], tol * 10);
    const Plane through = rp(M, R);
    EXPECT_NEAR(std::abs(through.e0) + std::abs(through.e1) + std::abs(through.e2) + std::abs(through.e3), 0, tol * 10);
  }
}

// J, the dual of ganja.js and klein: a relabeling without signs in their
// basis (1, e0, e1, e2, e3, e01, e02, e03, e12, e31, e23, e021, e013, e032,
// e123, e0123), where the dual of the k-th element is the (15 - k)-th. In
// pga3's blades: e0 <-> e123, e1 <-> e032 = -e023, e2 <-> e013 = -e031,
// e3 <-> e021 = -e012, e01 <-> e23, e02 <-> e31 = -e13, e03 <-> e12, 1 <-> e0123.
template <class MV>
MV ganja_dual(const MV& a) {
  using F = decltype(a.get(0));
  namespace b = pga3::blade;
  struct Pair {
    unsigned x, y;
    int sign;
  };
  const Pair pairs[] = {{b::scalar, b::e0_e1_e2_e3, 1}, {b::e0, b::e1_e2_e3, 1},  {b::e1, b::e0_e2_e3, -1},
                        {b::e2, b::e0_e1_e3, 1},        {b::e3, b::e0_e1_e2, -1}, {b::e0_e1, b::e2_e3, 1},
                        {b::e0_e2, b::e1_e3, -1},       {b::e0_e3, b::e1_e2, 1}};
  F full[16] = {};
  for (const Pair& p : pairs) {
    full[pga3::index_in_grade[p.y] + pga3::grade_start[pga3::grade_of_blade[p.y]]] = F(p.sign) * a.get(p.x);
    full[pga3::index_in_grade[p.x] + pga3::grade_start[pga3::grade_of_blade[p.x]]] = F(p.sign) * a.get(p.y);
  }
  return MV::from_full(full, 31u);
}

// rp(a, b) = sign J(J(a) ^ J(b)) for a of grade r and b of grade s, with sign
// (-1)^([r = 3] + [s = 3] + [r + s = 7]) (docs/spec-format.md).
template <class MV>
void check_against_ganja(double tol) {
  std::mt19937 rng(2930);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int r = 0; r <= 4; ++r)
    for (int s = 0; s <= 4; ++s) {
      SCOPED_TRACE(std::to_string(r) + ", " + std::to_string(s));
      using F = decltype(MV().get(0));
      F fa[16], fb[16];
      for (int i = 0; i < 16; ++i) fa[i] = F(u(rng)), fb[i] = F(u(rng));
      const MV a = grade(MV::from_full(fa, 31u), r), b = grade(MV::from_full(fb, 31u), s);
      const int sign = ((r == 3) + (s == 3) + (r + s == 7)) % 2 ? -1 : 1;
      const MV expected = scale(ganja_dual(op(ganja_dual(a), ganja_dual(b))), F(sign)), got = rp(a, b);
      for (unsigned k = 0; k < 16; ++k) EXPECT_NEAR(got.get(k), expected.get(k), tol) << "blade " << k;
    }
}

TEST(PgaJoinMeet, Double) { check_join_and_meet<pga3::f64::plane, pga3::f64::line, pga3::f64::point>(1e-12); }
TEST(PgaJoinMeet, Float) { check_join_and_meet<pga3::f32::plane, pga3::f32::line, pga3::f32::point>(2e-5); }
TEST(PgaJoinMeet, SignAgainstGanjaAndKlein) {
  check_against_ganja<pga3::f64::mv>(1e-12);
  check_against_ganja<pga3::f32::mv>(1e-4);
}

}  // namespace
