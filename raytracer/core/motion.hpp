#pragma once
// A rigid motion in plain numbers: a rotation (unit quaternion) followed by a
// translation. This is scene *description*, composed once at load time; every
// model turns it into its own operator (matrix, rotor, outermorphism, versor)
// through Model::transform, and the geometry is moved by the model only.
#include <array>
#include <cmath>

#include "assets/vec.hpp"

namespace rt {

struct Motion {
  std::array<double, 4> q{1, 0, 0, 0};  // unit quaternion (w, x, y, z)
  Vec3d t{0, 0, 0};                     // translation, applied after the rotation

  // Rotation about a unit-izable axis by an angle in radians (right-handed).
  static Motion rotation(Vec3d axis, double radians) {
    double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    Motion m;
    if (n == 0) return m;
    double s = std::sin(radians / 2) / n;
    m.q = {std::cos(radians / 2), axis[0] * s, axis[1] * s, axis[2] * s};
    return m;
  }
  static Motion translation(Vec3d t) {
    Motion m;
    m.t = t;
    return m;
  }
  // From the columns of a proper rotation matrix (Shepperd's method).
  static Motion from_matrix(const std::array<std::array<double, 3>, 3>& R, Vec3d t);

  // Row-major 3x3 rotation matrix of q.
  std::array<std::array<double, 3>, 3> matrix() const {
    auto [w, x, y, z] = q;
    return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
             {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
             {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
  }
  // Unit axis and angle (radians, in [0, pi]); axis (1,0,0) for the identity.
  void axis_angle(Vec3d& axis, double& radians) const {
    auto [w, x, y, z] = q;
    if (w < 0) w = -w, x = -x, y = -y, z = -z;
    double s = std::sqrt(x * x + y * y + z * z);
    if (s == 0) {
      axis = {1, 0, 0};
      radians = 0;
      return;
    }
    axis = {x / s, y / s, z / s};
    radians = 2 * std::atan2(s, w);
  }
  // Rotation applied to a plain vector (for scene set-up only).
  Vec3d rotate(const Vec3d& v) const {
    auto R = matrix();
    return {R[0][0] * v[0] + R[0][1] * v[1] + R[0][2] * v[2], R[1][0] * v[0] + R[1][1] * v[1] + R[1][2] * v[2],
            R[2][0] * v[0] + R[2][1] * v[1] + R[2][2] * v[2]};
  }
};

// (a then b): first apply a, then b.
inline Motion then(const Motion& a, const Motion& b) {
  Motion m;
  auto [w1, x1, y1, z1] = b.q;
  auto [w2, x2, y2, z2] = a.q;
  m.q = {w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
         w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2};
  double n = std::sqrt(m.q[0] * m.q[0] + m.q[1] * m.q[1] + m.q[2] * m.q[2] + m.q[3] * m.q[3]);
  for (auto& c : m.q) c /= n;
  Vec3d rt = b.rotate(a.t);
  m.t = {rt[0] + b.t[0], rt[1] + b.t[1], rt[2] + b.t[2]};
  return m;
}

// The rows of a rotation matrix that rounding has made slightly
// non-orthonormal, orthonormal again (Gram-Schmidt: the first row keeps its
// direction, the third is the cross product of the first two). For the
// models' renormalize (core/model.hpp), in their own float type.
template <class F>
void orthonormalize_rows(F (&R)[3][3]) {
  auto dot = [&](int a, int b) { return R[a][0] * R[b][0] + R[a][1] * R[b][1] + R[a][2] * R[b][2]; };
  F n0 = F(1) / std::sqrt(dot(0, 0));
  for (F& c : R[0]) c *= n0;
  F d = dot(1, 0);
  for (int j = 0; j < 3; ++j) R[1][j] -= d * R[0][j];
  F n1 = F(1) / std::sqrt(dot(1, 1));
  for (F& c : R[1]) c *= n1;
  R[2][0] = R[0][1] * R[1][2] - R[0][2] * R[1][1];
  R[2][1] = R[0][2] * R[1][0] - R[0][0] * R[1][2];
  R[2][2] = R[0][0] * R[1][1] - R[0][1] * R[1][0];
}

inline Motion Motion::from_matrix(const std::array<std::array<double, 3>, 3>& R, Vec3d t) {
  Motion m;
  m.t = t;
  double tr = R[0][0] + R[1][1] + R[2][2];
  double w, x, y, z;
  if (tr > 0) {
    double s = std::sqrt(tr + 1) * 2;
    w = s / 4, x = (R[2][1] - R[1][2]) / s, y = (R[0][2] - R[2][0]) / s, z = (R[1][0] - R[0][1]) / s;
  } else if (R[0][0] > R[1][1] && R[0][0] > R[2][2]) {
    double s = std::sqrt(1 + R[0][0] - R[1][1] - R[2][2]) * 2;
    w = (R[2][1] - R[1][2]) / s, x = s / 4, y = (R[0][1] + R[1][0]) / s, z = (R[0][2] + R[2][0]) / s;
  } else if (R[1][1] > R[2][2]) {
    double s = std::sqrt(1 + R[1][1] - R[0][0] - R[2][2]) * 2;
    w = (R[0][2] - R[2][0]) / s, x = (R[0][1] + R[1][0]) / s, y = s / 4, z = (R[1][2] + R[2][1]) / s;
  } else {
    double s = std::sqrt(1 + R[2][2] - R[0][0] - R[1][1]) * 2;
    w = (R[1][0] - R[0][1]) / s, x = (R[0][2] + R[2][0]) / s, y = (R[1][2] + R[2][1]) / s, z = s / 4;
  }
  double n = std::sqrt(w * w + x * x + y * y + z * z);
  m.q = {w / n, x / n, y / n, z / n};
  return m;
}

}  // namespace rt
