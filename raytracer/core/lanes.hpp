#pragma once
// A leaf's triangles four at a time. A model that can state its
// line-triangle test in coordinates gives, once per triangle at build time,
// its TriangleForm: the triangle's plane and its two barycentric weights as
// affine functions of a point's Euclidean coordinates, computed from the
// model's own representation (M::triangle_form). The tree keeps a leaf's
// forms packed four at a time in its own order (FormPack: each coefficient's
// four values side by side), and the traversal evaluates a pack on the
// line's traversal form (AxisLine: the reference point's coordinates s and
// the direction's u, from M::axis_line) in four SIMD lanes, loading each
// coefficient as it lies. That is only a
// filter: every lane it keeps is tested again by the model's own
// M::intersect, which alone decides a hit, its t and its weights, so the
// answers are the model's. The filter keeps a margin so that it never drops
// a triangle that M::intersect would hit (expect_lanes_keep_every_hit in
// tests/models/traversal_checks.hpp checks it against every model's own
// test on random and grazing lines).
#include <cmath>
#include <cstdint>
#include <experimental/simd>
#include <limits>

#include "core/model.hpp"

namespace rt {

// f(x) = c[0] x + c[1] y + c[2] z + c[3].
template <class F>
struct Affine {
  F c[4];
};

// A triangle's test in coordinates: `plane` vanishes on its plane (any
// nonzero multiple of the signed distance); b1, b2 are the barycentric
// weights of corners 1 and 2 at a point of the plane. A degenerate triangle
// has a zero plane (never kept).
template <class F>
struct TriangleForm {
  Affine<F> plane, b1, b2;
};

// The form as the filter takes it: the plane's linear part made unit (so
// that its value on a unit direction is a cosine). A degenerate triangle's
// zero plane stays zero.
template <class F>
TriangleForm<F> unit_form(TriangleForm<F> f) {
  F norm = std::sqrt(f.plane.c[0] * f.plane.c[0] + f.plane.c[1] * f.plane.c[1] + f.plane.c[2] * f.plane.c[2]);
  if (norm > 0 && std::isfinite(norm))
    for (F& c : f.plane.c) c /= norm;
  return f;
}

// Four triangles' forms, lane j holding forms[j]'s: c[f][k][j] is
// coefficient k of function f (0 the plane, 1 b1, 2 b2) of lane j, each
// c[f][k] aligned to be loaded as one simd value of four; face[j] is lane
// j's triangle, beside its form so that a kept lane needs no other load to
// name it.
template <class F>
struct alignas(std::experimental::memory_alignment_v<std::experimental::fixed_size_simd<F, 4>>) FormPack {
  F c[3][4][4];
  uint32_t face[4];
};

// The pack of forms[0 .. n-1] of triangles faces[0 .. n-1], n in 1..4; the
// unused lanes repeat the first (the filter masks them off).
template <class F>
FormPack<F> pack_forms(const TriangleForm<F>* const* forms, const uint32_t* faces, int n) {
  FormPack<F> p;
  for (int j = 0; j < 4; ++j) {
    p.face[j] = faces[j < n ? j : 0];
    const TriangleForm<F>& t = *forms[j < n ? j : 0];
    const Affine<F>* fn[3] = {&t.plane, &t.b1, &t.b2};
    for (int f = 0; f < 3; ++f)
      for (int k = 0; k < 4; ++k) p.c[f][k][j] = fn[f]->c[k];
  }
  return p;
}

// The form and the line's traversal form rounded to another float type (a
// double model's large mesh filters its leaves in float: core/bsp.hpp).
template <class To, class From>
TriangleForm<To> form_cast(const TriangleForm<From>& f) {
  TriangleForm<To> out;
  for (int k = 0; k < 4; ++k)
    out.plane.c[k] = To(f.plane.c[k]), out.b1.c[k] = To(f.b1.c[k]), out.b2.c[k] = To(f.b2.c[k]);
  return out;
}
template <class To, class From>
AxisLine<To> axis_cast(const AxisLine<From>& a) {
  AxisLine<To> out;
  for (int k = 0; k < 3; ++k) out.s[k] = To(a.s[k]), out.u[k] = To(a.u[k]), out.w[k] = To(a.w[k]);
  return out;
}

// The filter's margins over the rounding by which its t and weights differ
// from the model's own: on the weights and relative to t, 64 sqrt(epsilon)
// (1e-6 in double, 0.02 in float); a line within a cosine of 1e-3 of the
// plane (where t is ill-conditioned) is always kept, and elsewhere t has
// besides an absolute margin of 16 epsilon / 1e-3 times the size of the
// coordinates (the line's reference point's and the tree's box's).
template <class F>
inline F lane_margin() {
  return F(64) * std::sqrt(std::numeric_limits<F>::epsilon());
}
template <class F>
inline constexpr F lane_grazing = F(1e-3);

// (tmin, tmax) widened by those margins, for the line a in a tree whose box
// lies within `extent` (a coordinate's largest magnitude) of the origin:
// t + m |t| + slack > tmin and t - m |t| - slack < tmax as bounds on t.
template <class F>
struct LaneWindow {
  F lo, hi;
};
template <class F>
inline LaneWindow<F> lane_window(const AxisLine<F>& a, F extent, F tmin, F tmax) {
  const F m = lane_margin<F>(), e = F(16) * std::numeric_limits<F>::epsilon() / lane_grazing<F>;
  const F slack = e * (std::abs(a.s[0]) + std::abs(a.s[1]) + std::abs(a.s[2]) + extent);
  const F lo = tmin - slack, hi = tmax + slack;
  return {lo > 0 ? lo / (F(1) + m) : lo / (F(1) - m), hi > 0 ? hi / (F(1) - m) : hi / (F(1) + m)};
}

// The lanes (bit j for lane j < n) whose triangle the line may meet within
// the window, of the pack of unit forms (unit_form, pack_forms): t =
// -plane(s) / plane'(u), where plane' is the linear part, the point
// x = s + t u, and b1(x), b2(x) inside the triangle within the margin. The
// same steps as 3D LA's (6), in four lanes. RoundedForms: the forms and the
// line were rounded to F from a finer type (form_cast, axis_cast), and the
// margins grow by bounds on what that rounding and F's arithmetic can move.
// With the simd operations it calls inlined ([[gnu::flatten]]): in a large
// translation unit GCC's inliner leaves them out of line, one call per
// addition (a full render measured 1.8 times slower so). Not always_inline,
// which would inline it first and leave them to the caller's budget.
#if defined(__GNUC__)
#define RT_LANES_INLINE [[gnu::flatten]] inline
#else
#define RT_LANES_INLINE inline
#endif
template <bool RoundedForms = false, class F>
RT_LANES_INLINE unsigned candidate_lanes(const AxisLine<F>& a, const FormPack<F>& pack, int n, const LaneWindow<F>& w) {
  namespace sx = std::experimental;
  using V = sx::fixed_size_simd<F, 4>;
  auto c = [&](int f, int k) { return V(pack.c[f][k], sx::vector_aligned); };
  V p0 = c(0, 0), p1 = c(0, 1), p2 = c(0, 2);
  V un = a.u[0] * p0 + a.u[1] * p1 + a.u[2] * p2;  // the cosine with the plane's normal
  V t = -(a.s[0] * p0 + a.s[1] * p1 + a.s[2] * p2 + c(0, 3)) / un;
  V x = a.s[0] + t * a.u[0], y = a.s[1] + t * a.u[1], z = a.s[2] + t * a.u[2];
  V b1 = c(1, 0) * x + c(1, 1) * y + c(1, 2) * z + c(1, 3);
  V b2 = c(2, 0) * x + c(2, 1) * y + c(2, 2) * z + c(2, 3);
  const F m = lane_margin<F>();
  V dt = 0, e1 = 0, e2 = 0;
  if constexpr (RoundedForms) {
    // Bounds on the rounding of t and of the weights (the forms' and the
    // line's rounding to F, and these sums'), from the size of each sum's
    // terms. They grow with the coordinates' size over the triangle's (a
    // tiny triangle far from the origin), where the fixed margin alone
    // would drop hits the model's finer test finds. The plane is unit, so
    // plane(s)'s terms are within |s|_1 + |c3| and the cosine's within |u|_1.
    const F eps = F(16) * std::numeric_limits<F>::epsilon();
    const F s1 = std::abs(a.s[0]) + std::abs(a.s[1]) + std::abs(a.s[2]);
    const F u1 = std::abs(a.u[0]) + std::abs(a.u[1]) + std::abs(a.u[2]);
    const V at = sx::abs(t), ax = sx::abs(x), ay = sx::abs(y), az = sx::abs(z);
    dt = eps * ((s1 + sx::abs(c(0, 3)) + at * u1) / sx::abs(un) + at);
    auto weight_error = [&](int f) {
      const V q0 = sx::abs(c(f, 0)), q1 = sx::abs(c(f, 1)), q2 = sx::abs(c(f, 2));
      return eps * (q0 * ax + q1 * ay + q2 * az + sx::abs(c(f, 3))) +
             dt * (q0 * std::abs(a.u[0]) + q1 * std::abs(a.u[1]) + q2 * std::abs(a.u[2]));
    };
    e1 = weight_error(1), e2 = weight_error(2);
  }
  auto keep = ((t > w.lo - dt) && (t < w.hi + dt) && (b1 >= -(m + e1)) && (b2 >= -(m + e2)) &&
               (b1 + b2 <= F(1) + m + e1 + e2)) ||
              (sx::abs(un) < lane_grazing<F>);
  unsigned bits = 0;
  for (int j = 0; j < 4; ++j) bits |= unsigned(bool(keep[j])) << j;
  return bits & ((1u << n) - 1);
}

// A model whose triangles have a TriangleForm (every model, on either
// implementation: the form is computed once per triangle by the model's own
// products).
template <class M>
concept LaneModel = Model<M> && requires(const typename M::Triangle& tri) {
  { M::triangle_form(tri) } -> std::same_as<TriangleForm<typename M::Scalar>>;
};

}  // namespace rt
