#pragma once
// The 5D conformal model in geometric algebra (paper section 4.5, equations
// (49)-(66)), on the generated algebra c3ga (algebras/c3ga.gaspec). Every
// primitive is an element of the algebra and every computation a generated
// product; there is no hand-written GA product in this file.
//
// Conventions. c3ga uses the later literature's basis: no.ni = -1, points
// no + q + 1/2 q^2 ni. The paper writes e0, e_inf with e0.e_inf = +1 and points
// q + e0 - 1/2 q^2 e_inf: the same algebra with
//     e0 = no,   e_inf = -ni,   e_inf ^ e0 = no ^ ni = E0,
// and every equation below is the paper's with that substitution made (the
// spec's constant `einf` is -ni; `E0` is the paper's e_inf ^ e0). Then
// X . Y = -1/2 |x - y|^2 for points, as in the paper.
//
//   point      q = no + q + 1/2 q^2 ni             normalizedPoint (no = 1 folded)   (49)
//   direction  d ^ e_inf, a free vector             freeVector (stored as d): the versor
//                                                   rotates it and does not translate it
//   line       l = q1 ^ q2 ^ e_inf / |q2 - q1|     line (50), scaled to unit weight so
//                                                   that its e_i^no^ni coordinates are its
//                                                   unit direction and l . l = 1
//              + a reference point q_l             (the core's contract: every t is the
//                                                   distance from q_l along l)
//   plane      p* = n + delta ni, |n| = 1           dualPlane: the dual of p = q1^q2^q3^e_inf;
//                                                   X . p* is X's signed distance
//   sphere     s* = q_s + 1/2 rho^2 e_inf           dualSphere (no = 1 folded): X . s* =
//                 = q_s - 1/2 rho^2 ni              1/2 (rho^2 - |x - q_s|^2)
//   transform  V = T R                              versor (53): R = exp(-1/2 phi b),
//                                                   T = 1 + 1/2 t ^ e_inf
//   triangle   p* and two edge planes m1*, m2*      dualPlanes, scaled so that q . m1* and
//                                                   q . m2* are the barycentric weights of
//                                                   corners 1 and 2 (precomputed once)
//
// Choices the paper leaves open (section 4.5 and the core's contracts):
//  * The line carries a reference point q_l besides its blade (the core's
//    parameters are distances from it). reflect/refract do not need it: they
//    compute the new blade from l and p alone; `at` only becomes the new
//    reference point.
//  * Line-plane crossing parameter (BSP and triangles): from the flat point
//    f = p* . l (56), its weight w = (e_inf ^ e0) . f (the normaliser of eq
//    65; for a unit line and unit plane it is the cosine between the line and
//    the normal), and the signed distance q_l . p* of the reference point:
//    t = -(q_l . p*) / w. Where only w is used (cross, cos_angle) the compiler
//    keeps 3 of the 12 products of p* . l.
//  * The point of the flat point (eq 57, f = q ^ e_inf up to its weight) is
//    extracted, as in the paper's implementation, by direct coordinate
//    manipulation rather than by eqs (58)-(60): it is the point of l at the
//    parameter t just found, q = q_l + t u, with u read off l's e0^e_i^e_inf
//    coordinates (3 products; reading it off f's own coordinates, f = w (no + q) ^ ni,
//    q_i = f_{e_i^ni} / w, costs the 9 other products of p* . l). The point is
//    then rebuilt by (49), whose ni coordinate the compiler computes only for a
//    hit.
//  * Line-sphere (61)-(63): r = s* . l, its square r . r decides; for a unit
//    line (e_inf . r)^2 = 1, so r . r is the squared half chord rho^2 of eq
//    62 (positive: two real points; negative: the line misses). The two
//    points of eq 63, q+- = (+-sqrt(r.r) + r) / (e_inf . r), are needed only as
//    parameters along l; by coordinates, the position of a point X along a
//    unit line is (e_inf ^ e0) . (X . l) = x . u, and that of the point pair's
//    centre is (e_inf ^ e0) . r, so t+- = (e_inf ^ e0) . r - (e_inf ^ e0) . (q_l . l)
//    +- sqrt(r . r), exactly the parameters of q+-.
//  * Reflection (64): p l p^-1 with p = p* I5 the plane equals p* l p*^-1
//    (I5 commutes with everything in 5D). That is the mirror image of l with
//    its direction reversed (p* x p*^-1 negates each of the three vectors of
//    q1 ^ q2 ^ e_inf); the reflected ray is the mirror image itself,
//    l' = -p l p^-1 = p* l^ p*^-1 with l^ the grade involution of l. As p* is
//    unit (p* p* = n . n = 1), p*^-1 = p* = ~p*: the generated apply_unit_versor,
//    p* l^ ~p*, with no division by <p* ~p*>_0.
//  * Refraction (65)-(66): l_n = ((p* . l) . p)* / ((e_inf ^ e0) . (p* . l)) is
//    the unit line through the intersection point along +n, whatever the
//    sign of the weight, and l . l_n is the cosine of (66) (as n . u in
//    eq 12). Only when l is parallel to p (weight 0: no intersection point)
//    is the normal line taken through `at` instead, as at ^ p* ^ e_inf.
//  * Triangles: p = q1 ^ q2 ^ q3 ^ e_inf, dualised and normalised; the edge
//    plane through q1 and q3 normal to the face is (q1 ^ q3 ^ e_inf) ^ p*,
//    dualised and scaled to 1 at q2 (likewise for corner 3), so the inside
//    test is two inner products q . m*.
//  * Distances: |x - y| = sqrt(-2 X . Y). (It loses relative precision when
//    the points are much closer together than to the origin; in double that
//    is far below the image's precision for scenes of this size.)
//  * Directions (shading normals, bump gradients) are free vectors d ^ e_inf,
//    so that the one versor V moves them too (V x V^-1 rotates a free vector
//    and leaves it untranslated); the dual plane through a point a with
//    normal d is -a . (d ^ e_inf), normalised.
#include <array>
#include <cmath>
#include <limits>
#include <string_view>
#include <type_traits>

#include "c3ga.hpp"
#include "core/lanes.hpp"
#include "core/model.hpp"

// The generated products are small inline functions, but inside the ray
// tracer's big traversal and shading functions GCC stops inlining them (an
// out-of-line lc(dualPlane, line) computes all four coordinates of the flat
// point where the BSP needs one). So every function of the model is compiled
// with all the products it calls inlined ([[gnu::flatten]]): the compiler
// sees straight-line code and drops what is not used. (Adding always_inline
// would defeat it: the model function would be inlined first, and its
// products then left to the caller's exhausted inlining budget.)
#if defined(__GNUC__)
#define RT_GA5D_INLINE [[gnu::flatten]] inline
#else
#define RT_GA5D_INLINE inline
#endif

namespace rt {

template <class F, class A>
struct GA5D {
  static_assert(std::is_same_v<typename A::F, F>, "the implementation's float type");
  using Scalar = F;
  static constexpr std::string_view name = "5dga";
  using typed = typename A::typed;  // the generated structs, to build values from coordinates

  using Point = typename A::normalizedPoint;
  using Direction = typename A::freeVector;
  struct Line {
    typename A::line l;  // unit weight: its direction is unit, l . l = 1
    Point q;             // q_l, the reference point (t = 0)
  };
  struct Plane {
    typename A::dualPlane dual;  // p*, unit normal (a struct: in the generic implementation a point is the same type)
  };
  using Sphere = typename A::dualSphere;
  using Transform = typename A::versor;
  struct Triangle {
    Plane p;                       // the face's plane
    typename A::dualPlane m1, m2;  // edge planes: q . m1* = barycentric weight of corner 1, q . m2* of corner 2
  };

  // ---- primitives from plain coordinates ----
  RT_GA5D_INLINE static Point point(F x, F y, F z) {  // (49)
    return A::from(typename typed::normalizedPoint{x, y, z, F(0.5) * (x * x + y * y + z * z)});
  }
  RT_GA5D_INLINE static Direction direction(F x, F y, F z) { return A::from(typename typed::freeVector{x, y, z}); }
  RT_GA5D_INLINE static Line line(const Point& a, const Point& b) {
    auto l = op(op(a, b), A::einf());                     // (50) l = q1 ^ q2 ^ e_inf
    return {scale(l, F(1) / std::sqrt(F(lc(l, l)))), a};  // l . l = |q2 - q1|^2
  }
  RT_GA5D_INLINE static Plane plane(const Point& at, const Direction& n) {
    auto p = lc(at, n);                  // at . (n ^ e_inf) = -(n + (n . at) ni), normal to n through at
    return {scale(p, F(-1) / norm(p))};  // p* = n + delta ni with |n| = 1
  }
  RT_GA5D_INLINE static Sphere sphere(const Point& c,
                                      F rho) {  // s* = q_s + 1/2 rho^2 e_inf: the point's ni coordinate lowered
    return A::from(typename typed::dualSphere{c.get(c3ga::blade::e1), c.get(c3ga::blade::e2), c.get(c3ga::blade::e3),
                                              c.get(c3ga::blade::ni) - F(0.5) * rho * rho});
  }
  RT_GA5D_INLINE static Triangle triangle(const Point& a, const Point& b, const Point& c) {
    auto p =
        dual(op(c, op(op(a, b), A::einf())));  // p = q1 ^ q2 ^ q3 ^ e_inf; p* = N + (N . q1) ni, N = (q2-q1)x(q3-q1)
    F weight = norm(p);
    Triangle tri;
    if (!(weight > 0) || !std::isfinite(weight)) {  // degenerate: a plane no line can meet
      F nan = std::numeric_limits<F>::quiet_NaN();
      tri.p.dual = tri.m1 = tri.m2 = A::from(typename typed::dualPlane{0, 0, 0, nan});
      return tri;
    }
    tri.p.dual = scale(p, F(1) / weight);
    // The edge plane through q1, q3 and the face normal: (q1 ^ q3 ^ e_inf) ^ p*, scaled to 1 at q2; likewise m2*.
    auto m1 = dual(op(op(op(a, c), A::einf()), tri.p.dual));
    auto m2 = dual(op(op(op(a, b), A::einf()), tri.p.dual));
    tri.m1 = scale(m1, F(1) / F(lc(b, m1)));
    tri.m2 = scale(m2, F(1) / F(lc(c, m2)));
    return tri;
  }
  RT_GA5D_INLINE static const Plane& plane_of(const Triangle& tri) { return tri.p; }
  RT_GA5D_INLINE static Direction blend(const Direction& a, const Direction& b, const Direction& c, F wa, F wb, F wc) {
    return add(add(scale(a, wa), scale(b, wb)), scale(c, wc));
  }

  // ---- rotation and translation: one versor V = T R (53), applied as V x V^-1 (54) ----
  // V is unit (R = exp(..) and T = 1 + 1/2 t ^ e_inf are, V ~V = 1), so V^-1 = ~V and
  // (54) is the generated apply_unit_versor, V x ~V, with no division by <V ~V>_0.
  RT_GA5D_INLINE static Transform transform(const Motion& m) {
    Vec3d axis;
    double phi;
    m.axis_angle(axis, phi);
    // R = exp(-1/2 phi b), b = a I3 the unit bivector of the rotation plane (axis a)
    auto R = exp(
        A::from(typename typed::bivector{F(-0.5 * phi * axis[2]), F(-0.5 * phi * axis[0]), F(-0.5 * phi * axis[1])}));
    // (53) T = 1 + 1/2 t ^ e_inf: its e_i^ni coordinates are -1/2 t_i
    auto T = A::from(typename typed::translator{F(-0.5 * m.t[0]), F(-0.5 * m.t[1]), F(-0.5 * m.t[2])});
    return gp(T, R);  // first the rotation, then the translation
  }
  RT_GA5D_INLINE static Point apply(const Transform& V, const Point& q) {
    return as_point(apply_unit_versor(V, q));
  }  // (54)
  RT_GA5D_INLINE static Direction rotate(const Transform& V, const Direction& d) {
    return apply_unit_versor(V, d);
  }  // (54)
  RT_GA5D_INLINE static Line apply(const Transform& V, const Line& l) {
    return {apply_unit_versor(V, l.l), apply(V, l.q)};
  }  // (54)
  RT_GA5D_INLINE static Plane apply(const Transform& V, const Plane& p) {
    return {apply_unit_versor(V, p.dual)};
  }  // (54)
  // V1, then V2: V = V2 V1, as (53) composes T R.
  RT_GA5D_INLINE static Transform compose(const Transform& V1, const Transform& V2) { return gp(V2, V1); }
  // V unit again, V / sqrt(<V ~V>_0), so that V^-1 = ~V holds as (54) assumes. (The grade-4 part
  // of V ~V, zero for a rigid motion, is not corrected: the case 7 table shows what remains.)
  RT_GA5D_INLINE static Transform renormalize(const Transform& V) { return scale(V, F(1) / F(norm(V))); }

  // ---- intersections ----
  // Line-plane: the flat point (56) f = p* . l, here only its weight (see above).
  RT_GA5D_INLINE static Crossing<F> cross(const Line& l, const Plane& p) {
    F w = F(lc(A::E0(), lc(p.dual, l.l)));  // (e_inf ^ e0) . (p* . l)  (56)
    F d = F(lc(l.q, p.dual));               // q_l . p*
    if (w == 0) return {std::numeric_limits<F>::infinity(), d > 0};
    return {-d / w, w < 0};
  }
  // The BSP's axis planes p* = e_k + delta ni: (56)'s weight
  // (e_inf ^ e0) . (p* . l) and the signed distance q_l . p* for the axis
  // planes through the origin, once per line.
  RT_GA5D_INLINE static AxisLine<F> axis_line(const Line& l) {
    AxisLine<F> a;
    for (int k = 0; k < 3; ++k) {
      Plane p{A::from(
          typename typed::dualPlane{F(k == 0), F(k == 1), F(k == 2), F(0)})};  // x_k = 0: p* = n + delta ni = e_k
      a.s[k] = F(lc(l.q, p.dual));                                             // q_l . p*
      a.u[k] = F(lc(A::E0(), lc(p.dual, l.l)));                                // (e_inf ^ e0) . (p* . l)  (56)
      a.w[k] = F(1) / a.u[k];
    }
    return a;
  }
  // (56) with p* = e_axis + delta ni: t = -(q_l . p*) / w, q_l . p* = q_l . e_axis - delta.
  RT_GA5D_INLINE static Crossing<F> cross(const AxisLine<F>& a, int axis, F delta) {
    return {(delta - a.s[axis]) * a.w[axis], a.w[axis] < 0};
  }
  // Line-triangle: the flat point (56), its point (57) by coordinates, then
  // the inside test by the two edge planes.
  RT_GA5D_INLINE static bool intersect(const Line& l, const Triangle& tri, F tmin, F tmax, TriangleHit<GA5D>& hit) {
    F w = F(lc(A::E0(), lc(tri.p.dual, l.l)));  // (56) (e_inf ^ e0) . (p* . l)
    F t = -F(lc(l.q, tri.p.dual)) / w;
    if (!(t > tmin && t < tmax)) return false;  // also rejects NaN (parallel, degenerate)
    auto u = direction_of(l.l);
    Point q = point(l.q.get(c3ga::blade::e1) + t * u[0], l.q.get(c3ga::blade::e2) + t * u[1],
                    l.q.get(c3ga::blade::e3) + t * u[2]);  // (57) f = q ^ e_inf (times -w): q = q_l + t u
    F b1 = F(lc(q, tri.m1));
    F b2 = F(lc(q, tri.m2));
    if (!inside_triangle(b1, b2)) return false;
    hit.t = t;
    hit.b1 = b1;
    hit.b2 = b2;
    hit.point = q;
    return true;
  }
  // The test below in coordinates (core/lanes.hpp): q . p* of (56) and the
  // weights q . m1*, q . m2* for the point q of x (49), their coefficients
  // the products with e0 and the basis directions.
  RT_GA5D_INLINE static TriangleForm<F> triangle_form(const Triangle& tri) {
    TriangleForm<F> f;
    const Point o = point(0, 0, 0);  // e0
    for (int k = 0; k < 3; ++k) {
      typename A::direction e = A::from(typename typed::direction{F(k == 0), F(k == 1), F(k == 2)});
      f.plane.c[k] = F(lc(e, tri.p.dual));
      f.b1.c[k] = F(lc(e, tri.m1));
      f.b2.c[k] = F(lc(e, tri.m2));
    }
    f.plane.c[3] = F(lc(o, tri.p.dual));
    f.b1.c[3] = F(lc(o, tri.m1));
    f.b2.c[3] = F(lc(o, tri.m2));
    return f;
  }
  // Line-sphere: the point pair (61), the sign of its square (62), its two
  // points (63) as parameters along l.
  RT_GA5D_INLINE static bool intersect(const Line& l, const Sphere& s, F& t0, F& t1) {
    auto r = lc(s, l.l);   // (61) r = s* . l
    F rho2 = F(sp(r, r));  // (62) r . r / (e_inf . r)^2, and (e_inf . r)^2 = 1
    if (rho2 < 0) return false;
    F tc = F(lc(A::E0(), r)) - F(lc(A::E0(), lc(l.q, l.l)));  // (63): the centre of q- ^ q+, from q_l
    F h = std::sqrt(rho2);
    t0 = tc - h;
    t1 = tc + h;
    return true;
  }

  // ---- reflection and refraction ----
  RT_GA5D_INLINE static Line reflect(const Line& l, const Plane& p, const Point& at) {
    return {apply_unit_versor(p.dual, involution(l.l)), at};  // (64) l' = -p l p^-1 = p* l^ p* (see above)
  }
  RT_GA5D_INLINE static bool refract(const Line& l, const Plane& p, const Point& at, F eta, Line& out) {
    auto f = lc(p.dual, l.l);  // p* . l
    F w = F(lc(A::E0(), f));
    auto ln = w != 0 ? scale(dual(lc(f, undual(p.dual))), F(1) / w)  // (65) the normal line
                     : op(at, op(p.dual, A::einf()));                // (parallel: through at)
    F c = F(lc(l.l, ln));                                            // l . l_n
    F k = F(1) - eta * eta + c * c * eta * eta;                      // (66), the radicand
    if (k < 0) return false;                                         // total internal reflection
    F s = (c < 0 ? F(-1) : F(1)) * std::sqrt(k) - c * eta;
    out = {add(scale(ln, s), scale(l.l, eta)), at};  // (66) l' = (sign(l.l_n) sqrt(..) - (l.l_n) eta) l_n + eta l
    return true;
  }

  // ---- angles and distances ----
  RT_GA5D_INLINE static F cos_angle(const Line& l, const Plane& p) {
    return F(lc(A::E0(), lc(p.dual, l.l)));
  }  // (e_inf ^ e0) . (p* . l)
  RT_GA5D_INLINE static F cos_angle(const Line& a, const Line& b) { return F(lc(a.l, b.l)); }  // l1 . l2
  RT_GA5D_INLINE static F distance(const Point& a, const Point& b) {
    return std::sqrt(F(-2) * F(sp(a, b)));
  }  // X . Y = -1/2 d^2
  RT_GA5D_INLINE static F signed_distance(const Point& q, const Plane& p) { return F(lc(q, p.dual)); }  // X . p*

  RT_GA5D_INLINE static std::array<double, 3> coordinates(const Point& q) {
    return {double(q.get(c3ga::blade::e1)), double(q.get(c3ga::blade::e2)), double(q.get(c3ga::blade::e3))};
  }

 private:
  // The unit direction u of a unit line, by coordinates: l = q1 ^ q2 ^ e_inf = e0 ^ u ^ e_inf + q1 ^ u ^ e_inf,
  // so u is l's e0^e_i^e_inf coordinates (e0 ^ e_i ^ e_inf = -no ^ e_i ^ ni).
  RT_GA5D_INLINE static std::array<F, 3> direction_of(const typename A::line& l) {
    return {-l.get(c3ga::blade::no_e1_ni), -l.get(c3ga::blade::no_e2_ni), -l.get(c3ga::blade::no_e3_ni)};
  }
  // V x V^-1 of a point is typed `vector` (the generator cannot know that a
  // versor keeps the weight no = 1); read it back as a normalizedPoint. In
  // the generic implementation both are the one multivector type.
  RT_GA5D_INLINE static Point as_point(const typename A::vector& x) {
    if constexpr (std::is_same_v<typename A::vector, Point>)
      return x;
    else
      return {x.e1, x.e2, x.e3, x.ni};
  }
};

}  // namespace rt

#undef RT_GA5D_INLINE
