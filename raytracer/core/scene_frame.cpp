// The frames of a scene: the camera's, and the local frame every model computes in.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "assets/detail/vec_ops.hpp"
#include "core/scene.hpp"

namespace rt {
namespace {

using detail::cross;
using detail::length;

// v / |v|. When |v| squared would underflow or overflow (denormal or huge
// components), v is first scaled by its largest component; zero stays zero.
Vec3d unit(const Vec3d& v) {
  double n = length(v);
  if (n > 1e-150 && n < 1e150) return {v[0] / n, v[1] / n, v[2] / n};
  const double m = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
  if (!(m > 0)) return {0, 0, 0};
  const Vec3d s{v[0] / m, v[1] / m, v[2] / m};
  n = length(s);
  return {s[0] / n, s[1] / n, s[2] / n};
}

}  // namespace

LocalFrame local_frame(const LoadedScene& scene) {
  Vec3d lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (std::size_t k = 0; k < scene.meshes.size() && k < scene.desc.objects.size(); ++k) {
    const Motion& m = scene.desc.objects[k].motion;
    for (const Vec3d& p : scene.meshes[k].positions) {
      Vec3d r = m.rotate(p);
      for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], r[i] + m.t[i]), hi[i] = std::max(hi[i], r[i] + m.t[i]);
    }
  }
  LocalFrame f;
  if (!(lo[0] <= hi[0])) return f;
  f.origin = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  double radius = length({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}) / 2;
  f.half_diagonal = radius;
  if (radius > 0 && std::isfinite(radius)) f.unit = std::exp2(std::round(std::log2(radius)));
  return f;
}

CameraFrame camera_frame(const CameraDesc& c) {
  const Vec3d view{c.position[0] - c.look_at[0], c.position[1] - c.look_at[1], c.position[2] - c.look_at[2]};
  CameraFrame f;
  f.back = unit(view);
  if (f.back == Vec3d{0, 0, 0}) throw std::invalid_argument("camera position and look_at are the same point");
  if (unit(c.up) == Vec3d{0, 0, 0}) throw std::invalid_argument("camera up is zero");
  // The sine of the angle between up and the view: below 1e-9 the frame is not defined.
  if (!(length(cross(unit(c.up), f.back)) >= 1e-9))
    throw std::invalid_argument("camera up is parallel to the view direction");
  // An up too small or large to square is replaced by its direction first
  // (a denormal's few bits would otherwise skew the cross product).
  const double up_length = length(c.up);
  const Vec3d up = up_length > 1e-150 && up_length < 1e150 ? c.up : unit(c.up);
  f.right = unit(cross(up, f.back));
  f.up = cross(f.back, f.right);
  return f;
}

}  // namespace rt
