#pragma once
// What the GA model tests against 3D LA share (each derives its fixture from it): a
// configuration's name, and a fixture base with seeded random points, unit
// vectors and motions, each model's primitives from the same double numbers,
// and comparisons within the configuration's tolerance. C is a configuration:
// C::F the float type, C::GA the model, C::LA 3D LA in F, C::tol, C::specialized.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <type_traits>

#include "assets/detail/vec_ops.hpp"
#include "core/motion.hpp"

namespace rt::test {

// "double_specialized", ...: the typed tests' names.
struct ConfigNames {
  template <class C>
  static std::string GetName(int) {
    return std::string(std::is_same_v<typename C::F, double> ? "double_" : "float_") +
           (C::specialized ? "specialized" : "generic");
  }
};

template <class C, std::uint64_t Seed>
class VsLA3D : public ::testing::Test {
 protected:
  using V3 = Vec3d;
  using Scalar = typename C::F;
  using Model = typename C::GA;
  using Reference = typename C::LA;
  static constexpr double tol = C::tol;

  std::mt19937_64 rng{Seed};
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  V3 rpoint(double r = 5) { return {uniform(-r, r), uniform(-r, r), uniform(-r, r)}; }
  V3 runit() {
    std::normal_distribution<double> n;
    for (;;) {
      V3 d{n(rng), n(rng), n(rng)};
      double l = detail::length(d);
      if (l > 1e-3) return {d[0] / l, d[1] / l, d[2] / l};
    }
  }
  Motion rmotion() {
    Motion m = Motion::rotation(runit(), uniform(-3.2, 3.2));
    m.t = rpoint(4);
    return m;
  }

  static typename Model::Point gP(const V3& p) { return Model::point(Scalar(p[0]), Scalar(p[1]), Scalar(p[2])); }
  static typename Reference::Point lP(const V3& p) {
    return Reference::point(Scalar(p[0]), Scalar(p[1]), Scalar(p[2]));
  }
  static typename Model::Direction gD(const V3& p) {
    return Model::direction(Scalar(p[0]), Scalar(p[1]), Scalar(p[2]));
  }
  static typename Reference::Direction lD(const V3& p) {
    return Reference::direction(Scalar(p[0]), Scalar(p[1]), Scalar(p[2]));
  }

  static void near(double ga, double la, double scale, const char* what, int i) {
    double s = std::max({1.0, scale, std::abs(la)});
    ASSERT_LE(std::abs(ga - la), tol * s) << what << " (case " << i << "): ga " << ga << " la " << la;
  }
  static void near3(const V3& ga, const V3& la, double scale, const char* what, int i) {
    for (int k = 0; k < 3; ++k) near(ga[k], la[k], std::max(scale, detail::length(la)), what, i);
  }
};

}  // namespace rt::test
