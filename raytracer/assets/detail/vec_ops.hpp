#pragma once
// The vector operations on plain numbers (rt::Vec3d) for the code outside the
// models: assets, scene loading, the benchmarks and the tests. In rt::detail
// so they never collide with the core's or a model's operators.
#include <cmath>

#include "assets/vec.hpp"

namespace rt::detail {

inline Vec3d add(const Vec3d& a, const Vec3d& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3d scale(const Vec3d& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
// a + s b: the point s along b from a.
inline Vec3d madd(const Vec3d& a, double s, const Vec3d& b) {
  return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]};
}
inline double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double length(const Vec3d& a) { return std::sqrt(dot(a, a)); }
// Zero stays zero: callers decide what a degenerate direction means.
inline Vec3d normalized(const Vec3d& a) {
  const double n = length(a);
  return n > 0 ? scale(a, 1.0 / n) : a;
}

}  // namespace rt::detail
