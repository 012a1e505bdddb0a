#pragma once
// A leaf's triangles four at a time. A model that can state its
// line-triangle test in coordinates gives, once per triangle at build time,
// its TriangleForm: the triangle's plane and its two barycentric weights as
// affine functions of a point's Euclidean coordinates, computed from the
// model's own representation (M::triangle_form). The tree keeps each
// triangle's form once, and the traversal gathers a leaf's four at a time
// and evaluates them on the line's traversal form (AxisLine: the reference
// point's coordinates s and the direction's u, from M::axis_line) in four
// SIMD lanes. That is only a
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

// The filter's margins over the rounding by which the model's own test
// differs from the exact forms: on the weights and relative to t, 64
// sqrt(epsilon) of the model's float type (1e-6 in double, 0.02 in float); a
// line within a cosine of 1e-3 of the plane (where t is ill-conditioned) is
// always kept, and elsewhere t has besides an absolute margin of 16 epsilon /
// 1e-3 times the size of the coordinates (the line's reference point's and
// the tree's box's). The filter's own rounding, in float, is bounded apart
// (candidate_lanes).
template <class F>
inline F lane_margin() {
  return F(64) * std::sqrt(std::numeric_limits<F>::epsilon());
}
template <class F>
inline constexpr F lane_grazing = F(1e-3);

// Four triangles' forms as the filter reads them: in float, each lane's
// plane made unit (unit_form), relative to an origin o near the triangles
// (given with the pack: the tree keeps one per leaf), so that the float
// coefficients stay of the size of the triangles rather than of their
// distance from the world's origin; 208 bytes, one pack per four triangles
// of a leaf, a leaf's packs adjacent. c[4 f + k][j]: coefficient k of
// function f (plane, b1, b2) of lane j; id[j]: its triangle.
struct alignas(16) LanePack {
  float c[12][4];
  uint32_t id[4];
};

// Coordinates and coefficients beyond this are not filtered (a lane of a
// larger coefficient is always kept, a line farther off keeps every lane):
// the filter's float products then stay finite.
inline constexpr double kLaneRange = 1e15;

// Lane j of `pack` of origin `o` set to the triangle `id` of form `f`
// (unit_form); a form with a coefficient beyond kLaneRange (or not finite)
// gets a zero plane, which the filter always keeps.
template <class F>
void set_lane(LanePack& pack, const double o[3], int j, uint32_t id, const TriangleForm<F>& f) {
  const Affine<F>* fn[3] = {&f.plane, &f.b1, &f.b2};
  bool fits = true;
  for (int i = 0; i < 3; ++i) {
    const F* c = fn[i]->c;
    // f(x) = c . x + c3 = c . (x - o) + (c . o + c3)
    double at_o = double(c[0]) * o[0] + double(c[1]) * o[1] + double(c[2]) * o[2] + double(c[3]);
    double v[4] = {double(c[0]), double(c[1]), double(c[2]), at_o};
    for (int k = 0; k < 4; ++k) {
      fits = fits && std::abs(v[k]) < kLaneRange;
      pack.c[4 * i + k][j] = float(v[k]);
    }
  }
  if (!fits)
    for (int k = 0; k < 12; ++k) pack.c[k][j] = 0;
  pack.id[j] = id;
}

// What the filter needs of one line: its reference point and direction, and
// the window of t it keeps: (tmin, tmax) widened by the model's margins
// (t + m |t| + slack > tmin and t - m |t| - slack < tmax as bounds on t, for
// a tree whose box lies within `extent`, a coordinate's largest magnitude, of
// the origin), rounded outwards to float. `all`: the line lies beyond
// kLaneRange, and every lane is kept.
struct LaneRay {
  double s[3];
  float u[3], u_norm, u_max;
  float lo, hi;
  bool all;
};
template <class F>
inline void lane_window(LaneRay& r, const AxisLine<F>& a, F extent, F tmin, F tmax) {
  const F m = lane_margin<F>(), e = F(16) * std::numeric_limits<F>::epsilon() / lane_grazing<F>;
  const F slack = e * (std::abs(a.s[0]) + std::abs(a.s[1]) + std::abs(a.s[2]) + extent);
  const F lo = tmin - slack, hi = tmax + slack;
  const F wlo = lo > 0 ? lo / (F(1) + m) : lo / (F(1) - m), whi = hi > 0 ? hi / (F(1) - m) : hi / (F(1) + m);
  const float inf = std::numeric_limits<float>::infinity();
  r.lo = float(wlo), r.hi = float(whi);
  if (F(r.lo) > wlo) r.lo = std::nextafter(r.lo, -inf);
  if (F(r.hi) < whi) r.hi = std::nextafter(r.hi, inf);
}
template <class F>
inline LaneRay lane_ray(const AxisLine<F>& a, F extent, F tmin, F tmax) {
  LaneRay r;
  double far = std::abs(double(extent));
  float u2 = 0;
  r.u_max = 0;
  for (int k = 0; k < 3; ++k) {
    r.s[k] = double(a.s[k]);
    r.u[k] = float(a.u[k]);
    far = std::max(far, std::abs(r.s[k]));
    u2 += r.u[k] * r.u[k];
    r.u_max = std::max(r.u_max, std::abs(r.u[k]));
  }
  // |u| rounded up (the bounds below take it as an upper bound).
  r.u_norm = std::sqrt(u2) * (1 + 4 * std::numeric_limits<float>::epsilon());
  r.all = !(far < kLaneRange) || !(r.u_max < 2);
  lane_window(r, a, extent, tmin, tmax);
  return r;
}

// The lanes (bit j for lane j < n) of `pack` of origin `o` whose triangle the line may
// meet within the window: t = -plane(s) / plane'(u), where plane' is the
// linear part, the point x = s + t u, and b1(x), b2(x) inside the triangle
// within the model's margin, all in float relative to the pack's origin.
// The same steps as 3D LA's (6), in four lanes. Each float value carries a
// bound on its distance from the exact value of the stored double forms,
// summed over its terms' magnitudes (with E = float's epsilon, twice its unit
// rounding, so that the products of small factors are covered): the input
// roundings (s - o, u, the coefficients) and every operation's. A lane is
// dropped only when every condition fails by more than its bound.
// With the simd operations it calls inlined ([[gnu::flatten]]): in a large
// translation unit GCC's inliner leaves them out of line, one call per
// addition (a full render measured 1.8 times slower so). Not always_inline,
// which would inline it first and leave them to the caller's budget.
#if defined(__GNUC__)
#define RT_LANES_INLINE [[gnu::flatten]] inline
#else
#define RT_LANES_INLINE inline
#endif
template <class F>
RT_LANES_INLINE unsigned candidate_lanes(const LaneRay& r, const LanePack& pack, const double o[3], int n) {
  namespace sx = std::experimental;
  using V = sx::fixed_size_simd<float, 4>;
  const unsigned used = (1u << n) - 1;
  if (r.all) return used;
  constexpr float E = std::numeric_limits<float>::epsilon();
  auto c = [&](int i) { return V(pack.c[i], sx::vector_aligned); };
  // The reference point relative to the origin, and its largest coordinate.
  float s[3], s_max = 0, s_sum = 0;
  for (int k = 0; k < 3; ++k) {
    s[k] = float(r.s[k] - o[k]);
    s_max = std::max(s_max, std::abs(s[k]));
    s_sum += std::abs(s[k]);
  }
  s_sum *= 1 + 4 * E;
  V p0 = c(0), p1 = c(1), p2 = c(2), p3 = c(3);
  V un = r.u[0] * p0 + r.u[1] * p1 + r.u[2] * p2;  // the cosine with the plane's normal
  V num = s[0] * p0 + s[1] * p1 + s[2] * p2 + p3;
  // |normal| <= 1 + E: its products with u and s are within |u| and the
  // sum of |s|'s coordinates.
  const float e_un = 4 * E * r.u_norm;
  V e_num = 4 * E * (s_sum + sx::abs(p3));
  V inv = 1 / un, t = -num * inv, at = sx::abs(t), aun = sx::abs(un);
  // t's bound, |un| - e_un >= |un| / 2 taken for the denominator (a lane
  // nearer the plane than that is kept as grazing).
  V dt = 2 * (e_num + at * (e_un + E * aun)) * sx::abs(inv);
  // The point's coordinates' bound (dx) and their size.
  V size = s_max + at * r.u_max;
  V dx = 1.01f * dt * r.u_max + 7 * E * size;
  V x = s[0] + t * r.u[0], y = s[1] + t * r.u[1], z = s[2] + t * r.u[2];
  V g0 = c(4), g1 = c(5), g2 = c(6), g3 = c(7), k0 = c(8), k1 = c(9), k2 = c(10), k3 = c(11);
  V b1 = g0 * x + g1 * y + g2 * z + g3;
  V b2 = k0 * x + k1 * y + k2 * z + k3;
  V e1 = (sx::abs(g0) + sx::abs(g1) + sx::abs(g2)) * dx + 4 * E * sx::abs(g3);
  V e2 = (sx::abs(k0) + sx::abs(k1) + sx::abs(k2)) * dx + 4 * E * sx::abs(k3);
  V e12 = e1 + e2 + E * sx::abs(b1 + b2);
  const float m = float(lane_margin<F>());
  auto keep = ((t + dt > r.lo) && (t - dt < r.hi) && (b1 + e1 >= -m) && (b2 + e2 >= -m) && (b1 + b2 - e12 <= 1 + m)) ||
              (aun < std::max(float(lane_grazing<F>), 2 * e_un));
  unsigned bits = 0;
  for (int j = 0; j < 4; ++j) bits |= unsigned(bool(keep[j])) << j;
  return bits & used;
}

// A model whose triangles have a TriangleForm (every model, on either
// implementation: the form is computed once per triangle by the model's own
// products).
template <class M>
concept LaneModel = Model<M> && requires(const typename M::Triangle& tri) {
  { M::triangle_form(tri) } -> std::same_as<TriangleForm<typename M::Scalar>>;
};

}  // namespace rt
