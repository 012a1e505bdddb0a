#pragma once
// The 4D linear algebra model (paper section 4.3, equations (18)-(30)):
// homogeneous coordinates for points and directions, Plücker coordinates for
// lines and planes, 4x4 matrices for rotation/translation. Hand-written, no GA.
//   point      q = (q : 1)            homogeneous 4-vector, kept normalised (w = 1)
//   direction  v = (v : 0)            homogeneous 4-vector with w = 0
//   line       l = (u : v), q_l       Plücker coordinates (18), u unit, v = u x q for
//                                     any point q on the line; plus its reference point q_l
//   plane      p = [n : delta]        Plücker coordinates of a plane (19): unit normal n,
//                                     n . x = delta on the plane (the covector (n, -delta))
//   sphere     (q_s, rho)             centre point and radius
//   transform  M, M^-T                4x4 matrix for points and directions (20), and its
//                                     inverse transpose for planes (24)
// Like 3D LA it is plain structs, everything inline, no allocation.
//
// Conventions and the choices the paper leaves open:
//  * Plücker orientation. Equation (18) writes the line through q1 and q2 as
//    (q1 - q2 : q1 x q2), i.e. it runs from q2 to q1 and its moment is
//    v = u x q for every point q on it. line(a, b) runs from a to b, so it is
//    (18) with q1 = b, q2 = a, scaled by 1/|b - a| to make u a unit vector
//    (Plücker coordinates are homogeneous; a unit u makes every line
//    parameter a Euclidean distance, as the core requires). With this sign
//    equations (21), (25) and (27) read exactly as in the paper: v x u is the
//    point of the line closest to the origin, and eq (25) gives the point
//    where the line meets a plane.
//  * The reference point. Plücker coordinates describe the line but not a
//    point on it, and the core measures every parameter t from a reference
//    point (core/model.hpp). So a Line carries, beside (u : v), its reference
//    point q_l = (q : 1) (v = u x q holds for it). Transforming a line takes
//    it apart into q_l and u rather than into the closest point v x u of (21),
//    so that the reference point moves with the line; the rest is (22)-(23).
//    Reflected and refracted lines are rebuilt from the point `at` the core
//    passes: that is eq (25)'s intersection point, which the core already
//    has from our line-triangle intersection.
//  * The BSP crossing parameter. The parameter of a point x on the line is
//    t = u . (x - q_l). For eq (25)'s point x = (v x n + delta u) / (u . n):
//    u . (v x n) = n . (u x v) and u x v = u x (u x q_l) = (u . q_l) u - q_l,
//    so  t = (delta - n . q_l) / (u . n) = -(p . (q_l : 1)) / (p . (u : 0)),
//    minus the ratio of the plane's incidences with the reference point and
//    with the direction (the 4D dot products of the covector (n, -delta)).
//    That is what cross() and the triangle test compute; eq (25) itself gives
//    the hit point.
//  * Line-triangle (the paper gives no equation for it in this model): the
//    "special Plücker products" of the paper. A triangle keeps its plane and
//    two of its edge lines in Plücker coordinates, scaled by 1/|N|; the
//    permuted inner product side(l, e) = u . v_e + u_e . v of the line with
//    the edge through corner 0 and 2 (resp. 1 and 0), divided by u . n, is
//    exactly the barycentric weight of corner 1 (resp. 2) of the point where
//    l meets the plane. So no intersection point is needed for the inside
//    test, and no division beyond the one for t. The range test on t comes
//    first: the division-free order (the signs of side(l, e) against u . n
//    first, t last) was measured slower on the paper scene (~5% on the full
//    render), as it spends two Plücker products on every candidate.
//  * Line-sphere (26)-(29): the moment of the translated line v_t is
//    perpendicular to u_t, so |q_c - q_s| = |v_t x u_t| = |v_t| (u unit) and
//    the parameter of q_c is u . (q_s - q_l); q_c itself is never needed.
#include <array>
#include <cmath>
#include <limits>
#include <string_view>

#include "core/lanes.hpp"
#include "core/model.hpp"

namespace rt {

template <class F>
struct LA4D {
  using Scalar = F;
  static constexpr std::string_view name = "4dla";

  // ---- 3-vectors (the parts the homogeneous and Plücker coordinates are taken apart into) ----
  struct Vec3 {
    F x = 0, y = 0, z = 0;
  };
  static Vec3 add(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  static Vec3 sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
  static Vec3 mul(F s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
  static Vec3 madd(const Vec3& a, F s, const Vec3& b) { return {a.x + s * b.x, a.y + s * b.y, a.z + s * b.z}; }
  static F dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
  static Vec3 cross_product(const Vec3& a, const Vec3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  }

  // ---- the homogeneous 4-vector (xyz : w) ----
  struct Vec4 {
    Vec3 xyz;
    F w = 0;
  };
  using Point = Vec4;      // (q : 1)
  using Direction = Vec4;  // (v : 0)

  // Plücker coordinates (u : v) of a line (18): direction and moment v = u x q.
  struct Plucker {
    Vec3 u, v;
  };
  // Permuted inner product of two lines; zero iff they are coplanar, its sign
  // tells on which side of one the other passes.
  static F side(const Plucker& a, const Plucker& b) { return dot(a.u, b.v) + dot(b.u, a.v); }

  struct Line {
    Vec3 u;   // unit direction
    Vec3 v;   // moment, u x q_l
    Point q;  // q_l, the reference point (t = 0), (q : 1)
    Plucker plucker() const { return {u, v}; }
  };
  // The line (18) through a point with a unit direction: (u : u x q).
  static Line line_through(const Point& q, const Vec3& u) { return {u, cross_product(u, q.xyz), q}; }

  struct Plane {
    Vec3 n;     // unit normal
    F delta{};  // n . x = delta: [n : delta] (19)
  };
  struct Sphere {
    Point c;
    F rho{}, inv_rho2{};  // radius and 1 / rho^2 (for equation 28)
  };
  struct Transform {
    F M[4][4]{};      // points and directions (20)
    F MinvT[4][4]{};  // planes (24)
  };
  // Per-triangle data: the supporting plane, and the Plücker coordinates of
  // the edges (a, c) and (b, a), scaled by 1 / |N| (N = (b - a) x (c - a)),
  // so that side(l, e1) / (u . n) and side(l, e2) / (u . n) are the
  // barycentric weights of corners 1 and 2 where l meets the plane.
  struct Triangle {
    Plane p;
    Plucker e1, e2;
  };

  // 4x4 matrix times homogeneous 4-vector.
  static Vec4 mul(const F (&A)[4][4], const Vec4& x) {
    auto row = [&](int i) { return A[i][0] * x.xyz.x + A[i][1] * x.xyz.y + A[i][2] * x.xyz.z + A[i][3] * x.w; };
    return {{row(0), row(1), row(2)}, row(3)};
  }

  // ---- primitives from plain coordinates ----
  static Point point(F x, F y, F z) { return {{x, y, z}, F(1)}; }
  static Direction direction(F x, F y, F z) { return {{x, y, z}, F(0)}; }
  static Line line(const Point& a, const Point& b) {
    Vec3 d = sub(b.xyz, a.xyz);  // (q1 - q2 : ...) of (18), q1 = b, q2 = a
    F s = F(1) / std::sqrt(dot(d, d));
    return {mul(s, d), mul(s, cross_product(b.xyz, a.xyz)), a};  // (18) (q1 - q2 : q1 x q2) / |q1 - q2|
  }
  static Plane plane(const Point& at, const Direction& n) {
    Vec3 un = mul(F(1) / std::sqrt(dot(n.xyz, n.xyz)), n.xyz);
    return {un, dot(un, at.xyz)};  // [n : n . q] (19), through (q : 1)
  }
  static Sphere sphere(const Point& c, F rho) { return {c, rho, F(1) / (rho * rho)}; }
  static Triangle triangle(const Point& a, const Point& b, const Point& c) {
    Vec3 e1 = sub(b.xyz, a.xyz), e2 = sub(c.xyz, a.xyz);
    Vec3 N = cross_product(e1, e2);
    F N2 = dot(N, N);
    Triangle tri;
    if (!(N2 > 0) || !std::isfinite(N2)) {  // degenerate: a plane no line can meet
      F nan = std::numeric_limits<F>::quiet_NaN();
      tri.p = {{0, 0, 0}, nan};
      tri.e1 = tri.e2 = {{nan, nan, nan}, {nan, nan, nan}};
      return tri;
    }
    F inv = F(1) / std::sqrt(N2);
    tri.p = {mul(inv, N), F(0)};
    tri.p.delta = dot(tri.p.n, a.xyz);
    Vec3 g1 = mul(inv, e2), g2 = mul(-inv, e1);  // directions of edges a->c and b->a
    tri.e1 = {g1, cross_product(g1, a.xyz)};     // (18): (u : u x q) through a
    tri.e2 = {g2, cross_product(g2, a.xyz)};
    return tri;
  }
  static const Plane& plane_of(const Triangle& tri) { return tri.p; }
  static Direction blend(const Direction& a, const Direction& b, const Direction& c, F wa, F wb, F wc) {
    return {{wa * a.xyz.x + wb * b.xyz.x + wc * c.xyz.x, wa * a.xyz.y + wb * b.xyz.y + wc * c.xyz.y,
             wa * a.xyz.z + wb * b.xyz.z + wc * c.xyz.z},
            F(0)};
  }

  // ---- rotation and translation ----
  // M = [R t; 0 1]. For a rigid motion M^-1 = [R^T -R^T t; 0 1], so
  // M^-T = [R 0; -t^T R 1]: the closed form of (24)'s matrix.
  static Transform transform(const Motion& m) {
    auto R = m.matrix();
    F r[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[i][j] = F(R[i][j]);
    return rigid(r, {F(m.t[0]), F(m.t[1]), F(m.t[2])});
  }
  // M = [R t; 0 1] and its M^-T, for a rotation matrix R.
  static Transform rigid(const F (&R)[3][3], const Vec3& t) {
    Transform T;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) T.M[i][j] = T.MinvT[i][j] = R[i][j];
      T.M[3][i] = T.MinvT[i][3] = 0;
      T.MinvT[3][i] = -(t.x * R[0][i] + t.y * R[1][i] + t.z * R[2][i]);
    }
    T.M[0][3] = t.x, T.M[1][3] = t.y, T.M[2][3] = t.z;
    T.M[3][3] = T.MinvT[3][3] = 1;
    return T;
  }
  static Direction rotate(const Transform& T, const Direction& d) { return mul(T.M, d); }  // M (v : 0)
  static Point apply(const Transform& T, const Point& q) { return mul(T.M, q); }           // (20) q' = M q
  static Line apply(const Transform& T, const Line& l) {
    // (21) take l apart into a point and its direction: the reference point q_l
    // (instead of v x u, so that the reference moves with the line) and (u : 0).
    Point q = mul(T.M, l.q);                      // (22) q' = M (q : 1)
    Vec3 u = mul(T.M, Direction{l.u, F(0)}).xyz;  // M (u : 0)
    return {u, cross_product(u, q.xyz), q};       // (23) l' = (M u : M u x q')
  }
  static Plane apply(const Transform& T, const Plane& p) {
    Vec4 c = mul(T.MinvT, Vec4{p.n, -p.delta});  // (24) p' = M^-T p, p as the covector (n, -delta)
    return {c.xyz, -c.w};
  }
  // T1, then T2: M = M2 M1 (20), and for planes (M2 M1)^-T = M2^-T M1^-T (24).
  static Transform compose(const Transform& T1, const Transform& T2) {
    Transform T;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int k = 0; k < 4; ++k) {
          T.M[i][j] += T2.M[i][k] * T1.M[k][j];
          T.MinvT[i][j] += T2.MinvT[i][k] * T1.MinvT[k][j];
        }
    return T;
  }
  // M = [R t; 0 1] with R orthonormal again (Gram-Schmidt on its rows), and
  // M^-T rebuilt from it in the closed form of transform().
  static Transform renormalize(const Transform& T) {
    F R[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R[i][j] = T.M[i][j];
    orthonormalize_rows(R);
    return rigid(R, {T.M[0][3], T.M[1][3], T.M[2][3]});
  }

  // ---- intersections ----
  // Line-plane (25), q = ((v x n + delta u) / (u . n) : 1); for the BSP only
  // its parameter, t = (delta - n . q_l) / (u . n) (see the header comment).
  static Crossing<F> cross(const Line& l, const Plane& p) {
    F un = dot(l.u, p.n);                // p . (u : 0)
    F pq = dot(p.n, l.q.xyz) - p.delta;  // p . (q_l : 1)
    if (un == 0) return {std::numeric_limits<F>::infinity(), pq > 0};
    return {-pq / un, un < 0};  // (25), as the parameter of q
  }
  // The BSP's axis planes [e_k : delta]: the incidences p . (q_l : 1) and
  // p . (u : 0) of (25) with the axis planes [e_k : 0] through the origin,
  // once per line.
  static AxisLine<F> axis_line(const Line& l) {
    AxisLine<F> a;
    for (int k = 0; k < 3; ++k) {
      Vec3 n{F(k == 0), F(k == 1), F(k == 2)};
      a.s[k] = dot(n, l.q.xyz);  // [e_k : 0] . (q_l : 1)
      a.u[k] = dot(l.u, n);      // [e_k : 0] . (u : 0)
      a.w[k] = F(1) / a.u[k];
    }
    return a;
  }
  // (25)'s parameter with p = [e_axis : delta]: t = -(p . (q_l : 1)) / (p . (u : 0)).
  static Crossing<F> cross(const AxisLine<F>& a, int axis, F delta) {
    return {(delta - a.s[axis]) * a.w[axis], a.w[axis] < 0};
  }
  // Line-triangle: (25) against the supporting plane for t, the inside test
  // by the Plücker products with two edges, the point by (25).
  static bool intersect(const Line& l, const Triangle& tri, F tmin, F tmax, TriangleHit<LA4D>& hit) {
    F un = dot(l.u, tri.p.n);
    F r = F(1) / un;
    F t = (tri.p.delta - dot(tri.p.n, l.q.xyz)) * r;  // (25), its parameter
    if (!(t > tmin && t < tmax)) return false;        // also rejects NaN (parallel, degenerate)
    F b1 = side(l.plucker(), tri.e1) * r;
    F b2 = side(l.plucker(), tri.e2) * r;
    if (!inside_triangle(b1, b2)) return false;
    hit.t = t;
    hit.b1 = b1;
    hit.b2 = b2;
    Vec3 vn = cross_product(l.v, tri.p.n);
    hit.point = {mul(r, madd(vn, tri.p.delta, l.u)), F(1)};  // (25) q = ((v x n + delta u) / (u . n) : 1)
    return true;
  }
  // The test below in coordinates (core/lanes.hpp): the plane n . x - delta
  // of (25), and the weights b = side(l, e) / (u . n) at a point x of the
  // plane, taken on the line through x along n, (n : n x x) (18): with
  // u . n = 1 that is side((n : 0), e) + side((0 : n x x), e), affine in x,
  // its coefficients side((0 : n x e_k), e).
  static TriangleForm<F> triangle_form(const Triangle& tri) {
    const Vec3& n = tri.p.n;
    TriangleForm<F> f{{n.x, n.y, n.z, -tri.p.delta}, {}, {}};
    Affine<F>* b[2] = {&f.b1, &f.b2};
    const Plucker* e[2] = {&tri.e1, &tri.e2};
    for (int i = 0; i < 2; ++i) {
      for (int k = 0; k < 3; ++k)
        b[i]->c[k] = side({{0, 0, 0}, cross_product(n, Vec3{F(k == 0), F(k == 1), F(k == 2)})}, *e[i]);
      b[i]->c[3] = side({n, {0, 0, 0}}, *e[i]);
    }
    return f;
  }
  // Line-sphere (26)-(29), as parameters on l.
  static bool intersect(const Line& l, const Sphere& s, F& t0, F& t1) {
    Vec3 vt = sub(l.v, cross_product(l.u, s.c.xyz));  // (26) l_t = (u : v + u x t), t = -q_s
    F tc = dot(l.u, sub(s.c.xyz, l.q.xyz));           // (27) q_c = (v_t x u_t : 1) + q_s, its parameter
    F dn2 = dot(vt, vt) * s.inv_rho2;                 // (28) |q_c - q_s| = |v_t x u_t| = |v_t|
    if (dn2 > 1) return false;
    F h = s.rho * std::sqrt(F(1) - dn2);  // (29) q+- = q_c +- rho sqrt(1 - dn^2) u_t
    t0 = tc - h;
    t1 = tc + h;
    return true;
  }

  // ---- reflection and refraction: take the line apart, rebuild it at q ----
  static Line reflect(const Line& l, const Plane& p, const Point& at) {
    Vec3 u = madd(l.u, F(-2) * dot(p.n, l.u), p.n);  // (30) u' = -2 (n . u) n + u
    return line_through(at, u);                      // (18) (u' : u' x q), q of (25)
  }
  static bool refract(const Line& l, const Plane& p, const Point& at, F eta, Line& out) {
    F nu = dot(p.n, l.u);
    F k = F(1) - eta * eta + nu * nu * eta * eta;  // (12) of 3D LA, the radicand
    if (k < 0) return false;                       // total internal reflection
    F s = (nu < 0 ? F(-1) : F(1)) * std::sqrt(k) - nu * eta;
    out = line_through(at, madd(mul(eta, l.u), s, p.n));  // (12) u', then (18) (u' : u' x q)
    return true;
  }

  // ---- angles and distances ----
  static F cos_angle(const Line& l, const Plane& p) { return dot(l.u, p.n); }
  static F cos_angle(const Line& a, const Line& b) { return dot(a.u, b.u); }
  static F distance(const Point& a, const Point& b) {
    Vec3 d = sub(a.xyz, b.xyz);  // both normalised, (a - b : 0)
    return std::sqrt(dot(d, d));
  }
  static F signed_distance(const Point& q, const Plane& p) { return dot(q.xyz, p.n) - p.delta * q.w; }  // p . q

  static std::array<double, 3> coordinates(const Point& q) {
    return {double(q.xyz.x / q.w), double(q.xyz.y / q.w), double(q.xyz.z / q.w)};
  }
};

}  // namespace rt
