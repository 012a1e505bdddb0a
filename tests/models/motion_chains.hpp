#pragma once
// M::compose and M::renormalize (core/model.hpp) on
// seeded random motions, for any model M: against the plain Motion's
// then(a, b) (quaternions, in double: independent of every model) and
// against 3D LA's own compose and renormalize in the same float type L.
// Compared through points moved by the composed transforms, read back by
// coordinates; tol is the model tests' own (1e-9 double, 1e-4 float).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "core/model.hpp"

namespace rt::test {

using P3 = std::array<double, 3>;

template <Model M>
P3 moved(const typename M::Transform& T, const P3& p) {
  using F = typename M::Scalar;
  return M::coordinates(M::apply(T, M::point(F(p[0]), F(p[1]), F(p[2]))));
}
inline P3 moved(const Motion& m, const P3& p) {
  Vec3d r = m.rotate({p[0], p[1], p[2]});
  return {r[0] + m.t[0], r[1] + m.t[1], r[2] + m.t[2]};
}

// The largest |c_i . c_j - delta_ij| over the images c_i of the unit axes
// (moved e_i less the moved origin): 0 for a rigid motion.
template <Model M>
double rigidity_error(const typename M::Transform& T) {
  P3 o = moved<M>(T, {0, 0, 0}), c[3];
  for (int i = 0; i < 3; ++i) {
    P3 e{0, 0, 0};
    e[i] = 1;
    P3 p = moved<M>(T, e);
    c[i] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
  }
  double worst = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j <= i; ++j)
      worst = std::max(worst, std::abs(c[i][0] * c[j][0] + c[i][1] * c[j][1] + c[i][2] * c[j][2] - (i == j)));
  return worst;
}

template <Model M, Model L>
void expect_motion_chains(double tol) {
  using F = typename M::Scalar;
  std::mt19937_64 g(77);
  std::uniform_real_distribution<double> u(-1, 1);
  auto motion = [&](double angle, double shift) {
    Motion m = Motion::rotation({u(g), u(g), u(g)}, angle * u(g));
    m.t = {shift * u(g), shift * u(g), shift * u(g)};
    return m;
  };
  auto expect_near = [&](const P3& got, const P3& want, const char* what, int i) {
    for (int k = 0; k < 3; ++k)
      ASSERT_LE(std::abs(got[k] - want[k]), tol * std::max(1.0, std::abs(want[k]))) << what << " (case " << i << ")";
  };
  // Pairs: compose(A, B) moves points as A, then B.
  for (int i = 0; i < 300; ++i) {
    Motion a = motion(3.2, 4), b = motion(3.2, 4);
    auto T = M::compose(M::transform(a), M::transform(b));
    auto TL = L::compose(L::transform(a), L::transform(b));
    P3 p{4 * u(g), 4 * u(g), 4 * u(g)};
    expect_near(moved<M>(T, p), moved(then(a, b), p), "compose against then()", i);
    expect_near(moved<M>(T, p), moved<L>(TL, p), "compose against 3dla's", i);
  }
  // Chains of small motions, composed without renormalizing, then
  // renormalized once; and renormalized after every composition.
  for (int c = 0; c < 4; ++c) {
    Motion truth;
    auto T = M::transform(truth), R = T;
    auto TL = L::transform(truth);
    for (int i = 0; i < 2000; ++i) {
      Motion m = motion(0.05, 0.01);
      truth = then(truth, m);
      T = M::compose(T, M::transform(m));
      R = M::renormalize(M::compose(R, M::transform(m)));
      TL = L::compose(TL, L::transform(m));
    }
    auto N = M::renormalize(T);
    auto NL = L::renormalize(TL);
    for (P3 p : {P3{0, 0, 0}, P3{1, -2, 0.5}, P3{-3, 1, 2}}) {
      expect_near(moved<M>(T, p), moved(truth, p), "chain against then()", c);
      expect_near(moved<M>(T, p), moved<L>(TL, p), "chain against 3dla's", c);
      expect_near(moved<M>(N, p), moved<L>(NL, p), "renormalized chain against 3dla's", c);
      expect_near(moved<M>(R, p), moved(truth, p), "chain renormalized at each step against then()", c);
    }
    // Renormalized, the motion is rigid to within a few roundings of the
    // float type (2-7 eps in every model; 2000 compositions without it
    // drift by 40-130 eps).
    const double eps = std::numeric_limits<F>::epsilon();
    EXPECT_LE(rigidity_error<M>(N), 16 * eps) << "chain " << c;
    EXPECT_LE(rigidity_error<M>(R), 16 * eps) << "chain " << c;
  }
  // A renormalized rigid motion moves points as before.
  for (int i = 0; i < 100; ++i) {
    Motion a = motion(3.2, 4);
    P3 p{4 * u(g), 4 * u(g), 4 * u(g)};
    expect_near(moved<M>(M::renormalize(M::transform(a)), p), moved(a, p), "renormalized motion", i);
  }
}

}  // namespace rt::test
