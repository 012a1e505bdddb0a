#pragma once
// The 3D linear algebra model (paper section 4.1, equations (1)-(12)): every
// primitive is made of 3-vectors and scalars relative to a chosen origin.
//   point      q                          (a vector from the origin)
//   direction  u                          (a vector)
//   line       (q_l, u)                   a point on the line and a unit direction;
//                                         q_l is the line's reference point (t = 0)
//   plane      [n, delta]                 unit normal and distance to the origin: n.x = delta
//   sphere     (q_s, rho)                 centre and radius
//   transform  (R, t)                     3x3 rotation matrix and translation vector
// This is the baseline every other model is measured against: plain structs,
// everything inline, no allocation, no virtual call.
#include <array>
#include <cmath>
#include <limits>
#include <string_view>

#include "core/lanes.hpp"
#include "core/model.hpp"

namespace rt {

template <class F>
struct LA3D {
  using Scalar = F;
  static constexpr std::string_view name = "3dla";

  struct Vec {
    F x = 0, y = 0, z = 0;
  };
  static Vec add(const Vec& a, const Vec& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  static Vec sub(const Vec& a, const Vec& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  static Vec mul(F s, const Vec& a) { return {s * a.x, s * a.y, s * a.z}; }
  static Vec madd(const Vec& a, F s, const Vec& b) { return {a.x + s * b.x, a.y + s * b.y, a.z + s * b.z}; }
  static F dot(const Vec& a, const Vec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
  static Vec cross_product(const Vec& a, const Vec& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  }
  static Vec unit(const Vec& a) { return mul(F(1) / std::sqrt(dot(a, a)), a); }

  using Point = Vec;
  using Direction = Vec;
  struct Line {
    Vec q;  // q_l, the reference point
    Vec u;  // unit direction
  };
  struct Plane {
    Vec n;      // unit normal
    F delta{};  // n . x = delta on the plane
  };
  struct Sphere {
    Vec c;
    F rho{}, inv_rho2{};  // radius and 1 / rho^2 (for equation 8)
  };
  struct Transform {
    F R[3][3]{};
    Vec t;
  };
  // Per-triangle data for the line-triangle test: the supporting plane, and
  // two edge planes scaled so that their signed distance at a point of the
  // triangle's plane is its barycentric weight of corner 1 and corner 2.
  struct Triangle {
    Plane p;
    Vec m1, m2;
    F d1{}, d2{};
  };

  // ---- primitives from plain coordinates ----
  static Point point(F x, F y, F z) { return {x, y, z}; }
  static Direction direction(F x, F y, F z) { return {x, y, z}; }
  static Line line(const Point& a, const Point& b) { return {a, unit(sub(b, a))}; }
  static Plane plane(const Point& at, const Direction& n) {
    Vec un = unit(n);
    return {un, dot(un, at)};
  }
  static Sphere sphere(const Point& c, F rho) { return {c, rho, F(1) / (rho * rho)}; }
  static Triangle triangle(const Point& a, const Point& b, const Point& c) {
    Vec e1 = sub(b, a), e2 = sub(c, a);
    Vec N = cross_product(e1, e2);
    F N2 = dot(N, N);
    Triangle tri;
    if (!(N2 > 0) || !std::isfinite(N2)) {  // degenerate: a plane no line can meet
      F nan = std::numeric_limits<F>::quiet_NaN();
      tri.p = {{0, 0, 0}, nan};
      tri.d1 = tri.d2 = nan;
      return tri;
    }
    tri.p = {mul(F(1) / std::sqrt(N2), N), F(0)};
    tri.p.delta = dot(tri.p.n, a);
    tri.m1 = mul(F(1) / N2, cross_product(e2, N));  // b1 = m1.(q - a)
    tri.m2 = mul(F(1) / N2, cross_product(N, e1));  // b2 = m2.(q - a)
    tri.d1 = dot(tri.m1, a);
    tri.d2 = dot(tri.m2, a);
    return tri;
  }
  static const Plane& plane_of(const Triangle& tri) { return tri.p; }
  static Direction blend(const Direction& a, const Direction& b, const Direction& c, F wa, F wb, F wc) {
    return {wa * a.x + wb * b.x + wc * c.x, wa * a.y + wb * b.y + wc * c.y, wa * a.z + wb * b.z + wc * c.z};
  }

  // ---- rotation and translation ----
  static Transform transform(const Motion& m) {
    Transform T;
    auto R = m.matrix();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) T.R[i][j] = F(R[i][j]);
    T.t = {F(m.t[0]), F(m.t[1]), F(m.t[2])};
    return T;
  }
  // A direction is only rotated: the linear part of (1).
  static Direction rotate(const Transform& T, const Direction& v) {
    return {T.R[0][0] * v.x + T.R[0][1] * v.y + T.R[0][2] * v.z, T.R[1][0] * v.x + T.R[1][1] * v.y + T.R[1][2] * v.z,
            T.R[2][0] * v.x + T.R[2][1] * v.y + T.R[2][2] * v.z};
  }
  static Point apply(const Transform& T, const Point& q) { return add(rotate(T, q), T.t); }  // (1) q' = Rq + t
  static Line apply(const Transform& T, const Line& l) {
    return {add(rotate(T, l.q), T.t),  // (2) q_l' = R q_l + t
            rotate(T, l.u)};           // (3) u' = R u
  }
  static Plane apply(const Transform& T, const Plane& p) {
    Vec n = rotate(T, p.n);             // (4) n' = R n
    return {n, p.delta + dot(T.t, n)};  // (5) delta' = delta + t . n'
  }
  // T1, then T2: (1) twice, x' = R2 (R1 x + t1) + t2, so R = R2 R1 and t = R2 t1 + t2.
  static Transform compose(const Transform& T1, const Transform& T2) {
    Transform T;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        T.R[i][j] = T2.R[i][0] * T1.R[0][j] + T2.R[i][1] * T1.R[1][j] + T2.R[i][2] * T1.R[2][j];
    T.t = apply(T2, T1.t);
    return T;
  }
  // R orthonormal again (Gram-Schmidt on its rows); t is kept.
  static Transform renormalize(const Transform& T) {
    Transform out = T;
    orthonormalize_rows(out.R);
    return out;
  }

  // ---- intersections ----
  // Line-plane (6): q_i = q_l - ((q_l.n - delta) / (u.n)) u, here as its parameter.
  static Crossing<F> cross(const Line& l, const Plane& p) {
    F un = dot(l.u, p.n);
    F sd = dot(l.q, p.n) - p.delta;
    if (un == 0) return {std::numeric_limits<F>::infinity(), sd > 0};
    return {-sd / un, un < 0};
  }
  // The BSP's axis planes x_k = delta, n = e_k: (6)'s two dot products with
  // n = e_k, once per line, are the coordinates q_l.e_k and u.e_k.
  static AxisLine<F> axis_line(const Line& l) {
    return {{l.q.x, l.q.y, l.q.z}, {l.u.x, l.u.y, l.u.z}, {F(1) / l.u.x, F(1) / l.u.y, F(1) / l.u.z}};
  }
  // (6) with n = e_axis: t = -(q_l.n - delta) / (u.n) = (delta - q_l.e_axis) / (u.e_axis).
  static Crossing<F> cross(const AxisLine<F>& a, int axis, F delta) {
    return {(delta - a.s[axis]) * a.w[axis], a.w[axis] < 0};
  }
  // Line-triangle: (6) against the supporting plane, then the inside test by
  // the two barycentric edge planes.
  static bool intersect(const Line& l, const Triangle& tri, F tmin, F tmax, TriangleHit<LA3D>& hit) {
    F un = dot(l.u, tri.p.n);
    F t = -(dot(l.q, tri.p.n) - tri.p.delta) / un;  // (6)
    if (!(t > tmin && t < tmax)) return false;      // also rejects NaN (parallel, degenerate)
    Vec qi = madd(l.q, t, l.u);                     // (6)
    F b1 = dot(tri.m1, qi) - tri.d1;
    F b2 = dot(tri.m2, qi) - tri.d2;
    if (!inside_triangle(b1, b2)) return false;
    hit.t = t;
    hit.b1 = b1;
    hit.b2 = b2;
    hit.point = qi;
    return true;
  }
  // The test below in coordinates (core/lanes.hpp): the plane x . n - delta
  // of (6), and the edge planes b1 = m1 . x - d1, b2 = m2 . x - d2.
  static TriangleForm<F> triangle_form(const Triangle& tri) {
    return {{tri.p.n.x, tri.p.n.y, tri.p.n.z, -tri.p.delta},
            {tri.m1.x, tri.m1.y, tri.m1.z, -tri.d1},
            {tri.m2.x, tri.m2.y, tri.m2.z, -tri.d2}};
  }
  // Line-sphere (7)-(9), as parameters: q_+- = q_c +- rho sqrt(1 - dn^2) u.
  static bool intersect(const Line& l, const Sphere& s, F& t0, F& t1) {
    F tc = dot(sub(s.c, l.q), l.u);  // (7) q_c = q_l + ((q_s - q_l).u) u
    Vec qc = madd(l.q, tc, l.u);
    Vec dc = sub(qc, s.c);
    F dn2 = dot(dc, dc) * s.inv_rho2;  // (8)
    if (dn2 > 1) return false;
    F h = s.rho * std::sqrt(F(1) - dn2);  // (9)
    t0 = tc - h;
    t1 = tc + h;
    return true;
  }

  // ---- reflection and refraction ----
  static Line reflect(const Line& l, const Plane& p, const Point& at) {
    return {at, madd(l.u, F(-2) * dot(p.n, l.u), p.n)};  // (10) u' = -2(n.u)n + u, from q_i
  }
  static bool refract(const Line& l, const Plane& p, const Point& at, F eta, Line& out) {
    F nu = dot(p.n, l.u);
    F k = F(1) - eta * eta + nu * nu * eta * eta;  // (12), the radicand
    if (k < 0) return false;                       // total internal reflection
    F s = (nu < 0 ? F(-1) : F(1)) * std::sqrt(k) - nu * eta;
    out = {at, madd(mul(eta, l.u), s, p.n)};  // (12) u' = (sign(n.u) sqrt(..) - (n.u) eta) n + eta u
    return true;
  }

  // ---- angles and distances ----
  static F cos_angle(const Line& l, const Plane& p) { return dot(l.u, p.n); }
  static F cos_angle(const Line& a, const Line& b) { return dot(a.u, b.u); }
  static F distance(const Point& a, const Point& b) {
    Vec d = sub(a, b);
    return std::sqrt(dot(d, d));
  }
  static F signed_distance(const Point& q, const Plane& p) { return dot(q, p.n) - p.delta; }

  static std::array<double, 3> coordinates(const Point& q) { return {double(q.x), double(q.y), double(q.z)}; }
};

}  // namespace rt
