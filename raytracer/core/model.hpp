#pragma once
// The seam between the shared ray tracer core and a model of 3D Euclidean
// geometry (the paper's section 3). The core is written against this concept
// only; a model is a class template over its float type, e.g. LA3D<double>,
// whose static functions are all the geometry the ray tracer ever does.
//
// Contracts (see docs/raytracer.md for the data flow):
//  * A Line is a *directed* line with a reference point. Every parameter t the
//    model reports for a line is the signed Euclidean distance, along the
//    line's direction, from that reference point. line(a, b) has reference a
//    and runs towards b; reflect/refract(l, p, at, ...) return lines whose
//    reference is `at`, the point where l meets p (the core passes the hit
//    point it already has; a model that does not need it, such as the
//    conformal p l p^-1, uses it only to place the reference).
//  * A Plane is oriented: its normal points to its positive side, where
//    signed_distance > 0. plane(at, n) passes through `at` with normal n (n
//    need not be unit; the model normalises). Triangles are counter-clockwise
//    seen from the positive side of plane_of(triangle).
//  * cross(l, p): where l crosses p, for BSP traversal. t = crossing parameter
//    (+inf when l is parallel to p, never NaN); positive_first = whether the
//    part of l before t lies on p's positive side (when parallel: whether l
//    lies on the positive side).
//  * axis_line(l), cross(a, axis, delta): the same crossing for the BSP's
//    axis-aligned split planes x_axis = delta (normal +e_axis), in two steps:
//    once per line, the traversal form a = axis_line(l), the incidences of l
//    with the three axis planes through the origin (s[k]: the signed distance
//    of l's reference point, u[k]: the cosine between l and e_k, w[k]: its
//    reciprocal, +-inf when parallel); then per node cross(a, axis, delta), the
//    model's line-plane equation with those incidences, t = (delta - s) w.
//    t is +-inf when parallel off the plane, NaN only when l lies in it
//    (the traversal then takes either side; no triangle of that plane can be
//    met by l anyway).
//  * triangle_form(triangle), optional (core/lanes.hpp): the triangle's plane
//    and barycentric weights as affine functions of a point's coordinates,
//    from the model's own triangle; the BSP's leaves evaluate them on
//    (s, u) four triangles at a time, as a filter in front of intersect.
//  * intersect(l, triangle, tmin, tmax, hit): true iff l meets the triangle at
//    tmin < t < tmax (either face); fills t, the barycentric weights b1, b2 of
//    corners 1 and 2, and the point. A degenerate triangle never hits and
//    never produces NaN.
//  * intersect(l, sphere, t0, t1): false iff l misses the sphere; otherwise
//    [t0, t1] contains the part of l inside it (a model may report a looser
//    interval, down to (-inf, inf), at the cost of pruning).
//  * refract(l, p, at, eta, out): Snell's law with eta = n_incident /
//    n_transmitted; false on total internal reflection (out untouched).
//  * cos_angle(l, p): cosine of the angle between l's direction and p's
//    normal (negative when l runs against the normal). cos_angle(l, m):
//    cosine between the directions of two lines.
//  * rotate(T, d): a direction is only rotated by T (Point and Direction may
//    be the same type in a model, so this is not an overload of apply).
//  * blend(a, b, c, wa, wb, wc) = wa a + wb b + wc c, for interpolating and
//    bump-perturbing shading normals (not normalised).
//  * coordinates(point): plain numbers out, used only where no geometry is
//    done: building the BSP (bounding boxes) and the bounding spheres.
//  * compose(A, B): the motion "A, then B" in the model's own operator, as
//    Motion's then(a, b); renormalize(T): T made a rigid motion again after
//    the rounding of long chains of compositions.
#include <array>
#include <concepts>
#include <string_view>

#include "core/motion.hpp"

namespace rt {

template <class F>
struct Crossing {
  F t;                  // parameter of the crossing, +inf when parallel
  bool positive_first;  // side of the plane before the crossing
};

// The traversal form of a line (see axis_line above).
template <class F>
struct AxisLine {
  F s[3];  // signed distance of the reference point from the plane x_k = 0
  F u[3];  // cos(angle between the line and e_k)
  F w[3];  // 1 / u[k]; +-inf when parallel
};

template <class M>
struct TriangleHit {
  typename M::Scalar t{}, b1{}, b2{};  // parameter, barycentric weights of corners 1 and 2
  typename M::Point point{};           // the intersection point, in the model
};

// The inside test every model's line-triangle intersection ends with, by
// the point's barycentric weights of corners 1 and 2: b1, b2 >= 0 and
// b1 + b2 <= 1. The three conditions are combined without short-circuiting
// into one branch, since each one alone is unpredictable (measured on the
// paper's rays: 8-10% more rays/s in every specialized model's traversal).
// A NaN fails it.
template <class F>
inline bool inside_triangle(F b1, F b2) {
  return int(b1 >= 0) & int(b2 >= 0) & int(b1 + b2 <= 1);
}

// clang-format off
template <class M>
concept Model =
    std::floating_point<typename M::Scalar> &&
    std::semiregular<typename M::Point> && std::semiregular<typename M::Direction> &&
    std::semiregular<typename M::Line> && std::semiregular<typename M::Plane> &&
    std::semiregular<typename M::Sphere> && std::semiregular<typename M::Triangle> &&
    std::semiregular<typename M::Transform> &&
    requires(typename M::Scalar s, const typename M::Point& q, const typename M::Direction& d,
             const typename M::Line& l, const typename M::Plane& p, const typename M::Sphere& sphere,
             const typename M::Triangle& tri, const typename M::Transform& T, const Motion& motion,
             TriangleHit<M>& hit, typename M::Scalar& t0, typename M::Scalar& t1,
             typename M::Line& out) {
      { M::name } -> std::convertible_to<std::string_view>;
      // primitives from plain coordinates
      { M::point(s, s, s) } -> std::same_as<typename M::Point>;
      { M::direction(s, s, s) } -> std::same_as<typename M::Direction>;
      { M::line(q, q) } -> std::same_as<typename M::Line>;
      { M::plane(q, d) } -> std::same_as<typename M::Plane>;
      { M::sphere(q, s) } -> std::same_as<typename M::Sphere>;
      { M::triangle(q, q, q) } -> std::same_as<typename M::Triangle>;
      { M::plane_of(tri) } -> std::convertible_to<typename M::Plane>;
      { M::blend(d, d, d, s, s, s) } -> std::same_as<typename M::Direction>;
      // rotation and translation
      { M::transform(motion) } -> std::same_as<typename M::Transform>;
      { M::apply(T, q) } -> std::same_as<typename M::Point>;
      { M::rotate(T, d) } -> std::same_as<typename M::Direction>;
      { M::apply(T, l) } -> std::same_as<typename M::Line>;
      { M::apply(T, p) } -> std::same_as<typename M::Plane>;
      // intersections
      { M::cross(l, p) } -> std::same_as<Crossing<typename M::Scalar>>;
      { M::axis_line(l) } -> std::same_as<AxisLine<typename M::Scalar>>;
      { M::cross(M::axis_line(l), 0, s) } -> std::same_as<Crossing<typename M::Scalar>>;
      { M::intersect(l, tri, s, s, hit) } -> std::same_as<bool>;
      { M::intersect(l, sphere, t0, t1) } -> std::same_as<bool>;
      // reflection and refraction of directed lines
      { M::reflect(l, p, q) } -> std::same_as<typename M::Line>;
      { M::refract(l, p, q, s, out) } -> std::same_as<bool>;
      // angles and distances
      { M::cos_angle(l, p) } -> std::same_as<typename M::Scalar>;
      { M::cos_angle(l, l) } -> std::same_as<typename M::Scalar>;
      { M::distance(q, q) } -> std::same_as<typename M::Scalar>;
      { M::signed_distance(q, p) } -> std::same_as<typename M::Scalar>;
      // plain numbers out (BSP build and bounding spheres only)
      { M::coordinates(q) } -> std::same_as<std::array<double, 3>>;
      // chains of motions
      { M::compose(T, T) } -> std::same_as<typename M::Transform>;
      { M::renormalize(T) } -> std::same_as<typename M::Transform>;
    };
// clang-format on

}  // namespace rt
