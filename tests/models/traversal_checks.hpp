#pragma once
// Checks of the traversal computations every model runs, shared by
// the model test suites and tests/raytracer/test_bsp.cpp:
//  * the traversal form and the axis-plane crossing (M::axis_line,
//    M::cross(form, axis, delta)) against 3D LA's and against the model's
//    own general crossing with the same plane, on seeded random lines;
//  * watertightness: rays from outside a closed mesh (a tilted UV sphere, so
//    that split planes cut its edges at every angle) aimed at points of its
//    shared edges and vertices, jittered across them, must all hit it in the
//    model's BSP (a miss is reported with whether brute force over the
//    model's triangles misses it too: a leak of the tree or of the test);
//  * the four-at-a-time filter of core/lanes.hpp (expect_lanes_keep_every_hit);
//  * coincident faces: the nearest hit is the lower face whatever the
//    model's rounding (expect_coincident_faces_take_the_lower).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "assets/primitives.hpp"
#include "core/bsp.hpp"
#include "core/lanes.hpp"
#include "core/model.hpp"
#include "core/world.hpp"
#include "models/la3d.hpp"

namespace rt::test {

// M's axis crossings against LA3D<F>'s and against M::cross(l, M::plane(...)):
// t within tol * (1 + |q| + |delta|) / |cos|, the same side.
template <Model M>
void expect_axis_crossings_match_la3d(uint64_t seed, double tol) {
  using F = typename M::Scalar;
  using LA = LA3D<F>;
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int i = 0; i < 3000; ++i) {
    std::array<double, 3> a{u(g), u(g), u(g)}, b{u(g), u(g), u(g)};
    if (i % 10 == 0) b[i / 10 % 3] = a[i / 10 % 3];  // parallel to an axis plane
    auto lm = M::line(M::point(F(a[0]), F(a[1]), F(a[2])), M::point(F(b[0]), F(b[1]), F(b[2])));
    auto ll = LA::line(LA::point(F(a[0]), F(a[1]), F(a[2])), LA::point(F(b[0]), F(b[1]), F(b[2])));
    AxisLine<F> fm = M::axis_line(lm), fl = LA::axis_line(ll);
    for (int k = 0; k < 3; ++k) {
      double delta = u(g);
      std::array<double, 3> at{0, 0, 0}, n{0, 0, 0};
      at[k] = delta, n[k] = 1;
      Crossing<F> cm = M::cross(fm, k, F(delta)), cl = LA::cross(fl, k, F(delta));
      Crossing<F> cg =
          M::cross(lm, M::plane(M::point(F(at[0]), F(at[1]), F(at[2])), M::direction(F(n[0]), F(n[1]), F(n[2]))));
      double cosine = std::abs(double(b[k] - a[k])) / std::hypot(b[0] - a[0], b[1] - a[1], b[2] - a[2]);
      if (cosine == 0) {
        // Parallel: no crossing within any interval the traversal meets, and
        // the side the traversal keeps is the side the line lies on.
        ASSERT_GT(std::abs(double(cm.t)), 1e6) << "case " << i << " axis " << k << ": t " << cm.t;
        bool kept_above = cm.t > 0 ? cm.positive_first : !cm.positive_first;
        ASSERT_EQ(kept_above, double(F(a[k])) > double(F(delta)))
            << "case " << i << " axis " << k << ": the wrong side";
        continue;
      }
      double scale = tol * (1 + std::abs(a[k]) + std::abs(delta) + 10) / cosine;
      ASSERT_NEAR(double(cm.t), double(cl.t), scale) << "case " << i << " axis " << k << " vs 3dla";
      ASSERT_NEAR(double(cm.t), double(cg.t), scale) << "case " << i << " axis " << k << " vs M::cross(line, plane)";
      ASSERT_EQ(cm.positive_first, cl.positive_first) << "case " << i << " axis " << k;
      ASSERT_EQ(cm.positive_first, cg.positive_first) << "case " << i << " axis " << k;
    }
  }
}

// Zero misses through shared edges and vertices of a closed mesh, for every
// jitter scale in `jitters` (fractions of the radius; the line-triangle test
// is per triangle, so a hit within rounding of an edge is not guaranteed:
// the smallest scale is the model's stated limit), on the tree `params` builds.
template <Model M>
void expect_watertight(uint64_t seed, const std::vector<double>& jitters, const BspParams& params = {}) {
  using F = typename M::Scalar;
  Mesh mesh = make_sphere(1.0, 16, 32);
  const Vec3d centre{0.3, -0.2, 0.1};
  const double tilt = 0.37;  // tilted about x, so no edge lies in an axis plane by construction
  std::vector<std::array<double, 3>> pos;
  for (const Vec3d& p : mesh.positions)
    pos.push_back({centre[0] + p[0], centre[1] + std::cos(tilt) * p[1] - std::sin(tilt) * p[2],
                   centre[2] + std::sin(tilt) * p[1] + std::cos(tilt) * p[2]});
  std::vector<typename M::Point> pts;
  for (const auto& p : pos) pts.push_back(M::point(F(p[0]), F(p[1]), F(p[2])));
  std::vector<typename M::Triangle> tris;
  std::vector<std::array<std::array<double, 3>, 3>> corners;
  for (const auto& t : mesh.triangles) {
    tris.push_back(M::triangle(pts[t[0]], pts[t[1]], pts[t[2]]));
    corners.push_back({M::coordinates(pts[t[0]]), M::coordinates(pts[t[1]]), M::coordinates(pts[t[2]])});
  }
  Bsp<M> bsp;
  bsp.build(corners, tris.data(), params);
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> n;
  const F inf = std::numeric_limits<F>::infinity();
  for (double jitter : jitters) {
    int bsp_misses = 0, brute_misses = 0, rays = 0;
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
      for (int e = 0; e < 3; ++e) {
        // A point of the edge (or, every third one, its first vertex), moved
        // across it by the jitter and inwards by a tenth of it.
        const auto &a = pos[mesh.triangles[f][e]], &b = pos[mesh.triangles[f][(e + 1) % 3]];
        double s = (f + e) % 3 == 0 ? 0 : u(g);
        std::array<double, 3> p, o;
        for (int k = 0; k < 3; ++k) p[k] = a[k] + s * (b[k] - a[k]) + jitter * n(g) + 0.1 * jitter * (centre[k] - a[k]);
        // From outside, at distance 3 from the centre, on p's side.
        std::array<double, 3> d{n(g), n(g), n(g)};
        double dl = std::hypot(d[0], d[1], d[2]);
        for (int k = 0; k < 3; ++k) o[k] = centre[k] + 3 * (p[k] - centre[k]) + 1.5 * d[k] / dl;
        auto line = M::line(M::point(F(o[0]), F(o[1]), F(o[2])), M::point(F(p[0]), F(p[1]), F(p[2])));
        ++rays;
        TriangleHit<M> best;
        best.t = inf;
        uint32_t face = kNoFace;
        if (bsp.nearest(line, tris.data(), F(0), -inf, inf, kNoFace, best, face)) continue;
        ++bsp_misses;  // a leak; by brute force too?
        TriangleHit<M> h;
        bool brute = false;
        for (std::size_t j = 0; j < tris.size() && !brute; ++j) brute = M::intersect(line, tris[j], F(0), inf, h);
        if (!brute) ++brute_misses;
      }
    EXPECT_EQ(bsp_misses, 0) << M::name << ": " << rays << " rays at jitter " << jitter << " of the radius, "
                             << brute_misses << " of the misses also by brute force";
  }
}

// The four-at-a-time filter of a LaneModel (core/lanes.hpp), on seeded
// random triangles and lines (through the triangle, near its edges and
// vertices, and grazing its plane):
//  * the traversal form's cosines u[k] against 3D LA's;
//  * the triangle's form against 3D LA's: the same plane and the same
//    barycentric weights, coefficient by coefficient;
//  * the filter keeps every triangle that the model's own M::intersect hits.
// Every model, on either implementation, has forms.
template <Model M>
void expect_lanes_keep_every_hit(uint64_t seed, double tol) {
  ASSERT_TRUE(LaneModel<M>) << M::name;
  if constexpr (LaneModel<M>) {
    using F = typename M::Scalar;
    using LA = LA3D<F>;
    std::mt19937_64 g(seed);
    std::uniform_real_distribution<double> u(-2, 2), w(-0.2, 1.2);
    std::normal_distribution<double> n;
    auto pm = [](const std::array<double, 3>& p) { return M::point(F(p[0]), F(p[1]), F(p[2])); };
    auto pl = [](const std::array<double, 3>& p) { return LA::point(F(p[0]), F(p[1]), F(p[2])); };
    int hits = 0;
    for (int i = 0; i < 20000; ++i) {
      std::array<std::array<double, 3>, 3> c;
      for (auto& v : c) v = {u(g), u(g), u(g)};
      typename M::Triangle tm = M::triangle(pm(c[0]), pm(c[1]), pm(c[2]));
      typename LA::Triangle tl = LA::triangle(pl(c[0]), pl(c[1]), pl(c[2]));
      TriangleForm<F> fm = M::triangle_form(tm), fl = LA::triangle_form(tl);
      const Affine<F>*am[3] = {&fm.plane, &fm.b1, &fm.b2}, *al[3] = {&fl.plane, &fl.b1, &fl.b2};
      for (int f = 0; f < 3; ++f) {
        double scale = 1;
        for (int k = 0; k < 4; ++k) scale = std::max(scale, std::abs(double(al[f]->c[k])));
        for (int k = 0; k < 4; ++k)
          ASSERT_NEAR(double(am[f]->c[k]), double(al[f]->c[k]), tol * scale)
              << M::name << " case " << i << ": function " << f << " coefficient " << k;
      }
      // A line through a point of the plane with weights (w1, w2): inside,
      // near an edge or a vertex (within 1e-7 or exactly on it), or outside;
      // every fifth nearly in the plane.
      double b1 = w(g), b2 = w(g);
      if (i % 4 == 1) b1 = (i % 8 == 1 ? 0 : 1e-7 * n(g));
      if (i % 4 == 2) b2 = 1 - b1 + (i % 8 == 2 ? 0 : 1e-7 * n(g));
      std::array<double, 3> x, d, o;
      for (int k = 0; k < 3; ++k) x[k] = c[0][k] + b1 * (c[1][k] - c[0][k]) + b2 * (c[2][k] - c[0][k]);
      d = {n(g), n(g), n(g)};
      if (i % 5 == 0) {  // nearly in the plane: d minus its normal part, plus 1e-6 or 2e-3 of it (about that cosine)
        std::array<double, 3> e1{c[1][0] - c[0][0], c[1][1] - c[0][1], c[1][2] - c[0][2]};
        std::array<double, 3> e2{c[2][0] - c[0][0], c[2][1] - c[0][1], c[2][2] - c[0][2]};
        std::array<double, 3> nn{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                                 e1[0] * e2[1] - e1[1] * e2[0]};
        double nl = std::hypot(nn[0], nn[1], nn[2]), dn = (d[0] * nn[0] + d[1] * nn[1] + d[2] * nn[2]) / (nl * nl);
        double keep = i % 10 == 0 ? 1e-6 : 2e-3;
        for (int k = 0; k < 3; ++k) d[k] -= (1 - keep) * dn * nn[k];
      }
      double back = 0.5 + 3 * std::abs(n(g));
      for (int k = 0; k < 3; ++k) o[k] = x[k] - back * d[k];
      auto lm = M::line(pm(o), pm(x));
      auto ll = LA::line(pl(o), pl(x));
      AxisLine<F> xm = M::axis_line(lm), xl = LA::axis_line(ll);
      for (int k = 0; k < 3; ++k) ASSERT_NEAR(double(xm.u[k]), double(xl.u[k]), tol) << M::name << " case " << i;
      // The triangle in each of 1-4 used lanes: the filter keeps every one.
      const TriangleForm<F> unit = unit_form(fm);
      const TriangleForm<F>* four[4] = {&unit, &unit, &unit, &unit};
      const uint32_t faces[4] = {0, 1, 2, 3};
      const int used = 1 + i % 4;
      const F tmin = F(1e-4), tmax = i % 3 == 0 ? std::numeric_limits<F>::infinity() : F(20);
      TriangleHit<M> h;
      if (!M::intersect(lm, tm, tmin, tmax, h)) continue;
      ++hits;
      double extent = 0;  // of the triangle's box, as a tree holding it has
      for (const auto& v : c)
        for (double coordinate : v) extent = std::max(extent, std::abs(coordinate));
      ASSERT_EQ(candidate_lanes(xm, pack_forms(four, faces, used), used, lane_window(xm, F(extent), tmin, tmax)),
                (1u << used) - 1)
          << M::name << " case " << i << ": the filter drops a hit at t " << h.t << ", weights " << h.b1 << " " << h.b2;
    }
    EXPECT_GT(hits, 2000) << M::name;
  }
}

// Coincident faces, as real meshes have (a wall's two sides, a face written
// twice): small random triangles, each given twice (the copy's corners
// rotated and, every other time, reversed) at shuffled places in the mesh.
// Rays from random origins at interior points of each: the model's BSP
// finds the lower face of the nearest pair, the pair found in double by
// brute force (within the tie tolerance tmin of the nearest hit).
template <Model M>
void expect_coincident_faces_take_the_lower(uint64_t seed) {
  using F = typename M::Scalar;
  // The renderer's tolerance (World::radius times 1e-7 or 1e-4) for the
  // radius of the rays' origins, about 8; and the margin within which the
  // model's rounding, not the tie rule, decides.
  const double tie = 8 * (sizeof(F) >= 8 ? 1e-7 : 1e-4), margin = 20 * tie;
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-1, 1), w(0.1, 0.45);
  std::normal_distribution<double> n;
  const int pairs = 300;
  std::vector<TriangleCorners> corners(2 * pairs);
  std::vector<int> slot(2 * pairs);
  for (int i = 0; i < 2 * pairs; ++i) slot[i] = i;
  std::shuffle(slot.begin(), slot.end(), g);
  for (int p = 0; p < pairs; ++p) {
    std::array<double, 3> c{u(g), u(g), u(g)};
    TriangleCorners t;
    for (auto& v : t)
      for (int k = 0; k < 3; ++k) v[k] = c[k] + 0.2 * n(g);
    corners[slot[2 * p]] = t;
    corners[slot[2 * p + 1]] = p % 2 ? TriangleCorners{t[1], t[2], t[0]} : TriangleCorners{t[2], t[1], t[0]};
  }
  auto pm = [](const std::array<double, 3>& p) { return M::point(F(p[0]), F(p[1]), F(p[2])); };
  std::vector<typename M::Triangle> tris;
  for (const auto& t : corners) tris.push_back(M::triangle(pm(t[0]), pm(t[1]), pm(t[2])));
  Bsp<M> bsp;
  bsp.build(corners, tris.data());
  // The truth, in double by Cramer's rule: where the line o + t d crosses
  // the triangle's plane, and the smallest of the three barycentric weights.
  auto crossing = [](const TriangleCorners& c, const std::array<double, 3>& o, const std::array<double, 3>& d) {
    std::array<double, 3> e1, e2, s;
    for (int k = 0; k < 3; ++k) e1[k] = c[1][k] - c[0][k], e2[k] = c[2][k] - c[0][k], s[k] = o[k] - c[0][k];
    auto det = [](const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& e) {
      return a[0] * (b[1] * e[2] - b[2] * e[1]) - a[1] * (b[0] * e[2] - b[2] * e[0]) +
             a[2] * (b[0] * e[1] - b[1] * e[0]);
    };
    std::array<double, 3> md{-d[0], -d[1], -d[2]};
    double D = det(e1, e2, md), b1 = det(s, e2, md) / D, b2 = det(e1, s, md) / D, t = det(e1, e2, s) / D;
    return std::pair{t, std::min({b1, b2, 1 - b1 - b2})};
  };
  const F inf = std::numeric_limits<F>::infinity();
  int checked = 0;
  for (int r = 0; r < 3000; ++r) {
    const TriangleCorners& t = corners[std::size_t(r) % corners.size()];
    double b1 = w(g), b2 = w(g);
    std::array<double, 3> x, o, d;
    for (int k = 0; k < 3; ++k) x[k] = t[0][k] + b1 * (t[1][k] - t[0][k]) + b2 * (t[2][k] - t[0][k]);
    for (int k = 0; k < 3; ++k) o[k] = 4 * n(g), d[k] = x[k] - o[k];
    const double dl = std::hypot(d[0], d[1], d[2]);  // t as a distance, as the models' is
    for (double& dk : d) dk /= dl;
    std::vector<std::pair<double, double>> cross;
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& c : corners) {
      cross.push_back(crossing(c, o, d));
      if (cross.back().first > 0 && cross.back().second >= 0) nearest = std::min(nearest, cross.back().first);
    }
    // The lower face of the nearest pair; a ray that passes within the
    // margin of another face's edge in front of it, or crosses another
    // face just behind it, is not a case.
    uint32_t expected = kNoFace;
    bool clear = true;
    for (std::size_t f = 0; f < corners.size(); ++f) {
      auto [tf, bf] = cross[f];
      bool in_tie = bf >= 0 && std::abs(tf - nearest) <= 0.5 * tie;
      if (in_tie && expected == kNoFace) expected = uint32_t(f);
      if (!in_tie && tf > 0 && tf < nearest + margin && bf > -margin) clear = false;
    }
    if (expected == kNoFace || !clear) continue;
    ++checked;
    TriangleHit<M> best;
    best.t = inf;
    uint32_t face = kNoFace;
    ASSERT_TRUE(bsp.nearest(M::line(pm(o), pm(x)), tris.data(), F(tie), -inf, inf, kNoFace, best, face))
        << M::name << " ray " << r;
    ASSERT_EQ(face, expected) << M::name << " ray " << r << ": t " << best.t << ", nearest " << nearest;
  }
  EXPECT_GT(checked, 2000) << M::name;
}

// The jitter scales each precision is held to.
template <class F>
std::vector<double> watertight_jitters() {
  if constexpr (sizeof(F) >= 8) return {1e-3, 1e-6, 1e-9};
  return {1e-2, 1e-4};
}

}  // namespace rt::test
