// The suite's inverse kinematics (bench/ga-benchmark/common/
// inverse_kinematics.hpp) on the angles of the suite's sanity test
// (AlgorithmInverseKinematics.cpp): the rotors, translator and end point it
// lists, to its 6 significant digits, and no other coordinate.
#pragma once
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <tuple>

#include "inverse_kinematics.hpp"

namespace gabm_check {

// Blade bitmaps in basis e1 e2 e3 no ni.
enum : unsigned { e1 = 1, e2 = 2, e3 = 4, no = 8, ni = 16 };
using coordinates = std::map<unsigned, double>;

template <class T>
void expect_coordinates(const T& x, const coordinates& expected, const std::string& what) {
  for (unsigned b = 0; b < 32; ++b) {
    const auto it = expected.find(b);
    const double want = it == expected.end() ? 0 : it->second;
    EXPECT_NEAR(double(x.get(b)), want, 5e-5 * std::max(1.0, std::abs(want))) << what << ", blade " << b;
  }
}

template <class A>
void check_inverse_kinematics() {
  const double deg = std::numbers::pi / 180;
  const auto [R1, R2, R3, T2, R4, Rg, Jg_f] =
      gaigen_gabm::inverse_kinematics<A>::run(14 * deg, -25 * deg, 32.6 * deg, 66.9 * deg, -42 * deg);
  const std::string at = A::name;
  expect_coordinates(R1, {{0, 0.992546}, {e1 | e2, 0.121869}}, "R1, " + at);
  expect_coordinates(R2,
                     {{0, 0.976296},
                      {e1 | e3, 0.210006},
                      {e2 | e3, -0.0523604},
                      {e1 | ni, 142.804},
                      {e2 | ni, -35.6051},
                      {e3 | ni, -43.2871}},
                     "R2, " + at);
  expect_coordinates(R3,
                     {{0, 0.959806},
                      {e1 | e3, -0.272314},
                      {e2 | e3, 0.0678954},
                      {e1 | ni, -404.827},
                      {e2 | ni, 100.935},
                      {e3 | ni, 161.69}},
                     "R3, " + at);
  expect_coordinates(T2, {{0, 1}, {e1 | ni, -182.475}, {e2 | ni, 45.4961}, {e3 | ni, 41.6926}}, "T2, " + at);
  expect_coordinates(R4,
                     {{0, 0.834423},
                      {e1 | e2, 0.296658},
                      {e1 | e3, 0.112228},
                      {e2 | e3, 0.450123},
                      {e1 | ni, 145.475},
                      {e2 | ni, 583.469}},
                     "R4, " + at);
  expect_coordinates(Rg,
                     {{0, 0.933654},
                      {e1 | e2, 0.277405},
                      {e1 | e3, 0.0937376},
                      {e2 | e3, -0.206198},
                      {e1 | ni, 112.644},
                      {e2 | ni, -763.223},
                      {e3 | ni, -174.171}},
                     "Rg, " + at);
  expect_coordinates(Jg_f, {{e1, 1351.52}, {e2, -498.052}, {e3, 2132.49}, {no, 0.99996}, {ni, 3.31122e+06}},
                     "Jg_f, " + at);
}

}  // namespace gabm_check
