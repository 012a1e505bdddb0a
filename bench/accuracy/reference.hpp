#pragma once
// The reference: 3D LA (raytracer/models/la3d.hpp, a template on its scalar)
// instantiated with long double, here only (no rt-* executable), with its
// rotations computed in long double too. It renders
// the reference image and records the rays the measured configurations replay.
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

#include "config.hpp"
#include "models/la3d.hpp"

namespace rt::accuracy {

// LA3D<long double> with one change: its rotation matrix is computed from
// the Motion's quaternion in long double. LA3D::transform takes Motion's
// matrix(), computed in double; that would leave the reference's vertices
// with double's rounding (shared with 3dla and the other LA model in double, which use the
// same matrix, and not with the GA models, which build their rotors from the
// axis and angle). The quaternion itself, as parsed and composed in double,
// is the common input of every configuration.
struct Reference : LA3D<Real> {
  using Base = LA3D<Real>;
  static Transform transform(const Motion& m) {
    Real w = m.q[0], x = m.q[1], y = m.q[2], z = m.q[3];
    Real n = std::sqrt(w * w + x * x + y * y + z * z);  // the rotation q stands for, whatever its rounding
    w /= n, x /= n, y /= n, z /= n;
    Transform T;
    Real R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                    {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                    {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) T.R[i][j] = R[i][j];
    T.t = {Real(m.t[0]), Real(m.t[1]), Real(m.t[2])};
    return T;
  }
  // The concept asks for TriangleHit<Reference>; LA3D's test fills TriangleHit<LA3D>.
  using Base::intersect;
  static bool intersect(const Line& l, const Triangle& tri, Real tmin, Real tmax, TriangleHit<Reference>& hit) {
    TriangleHit<Base> h;
    if (!Base::intersect(l, tri, tmin, tmax, h)) return false;
    hit.t = h.t, hit.b1 = h.b1, hit.b2 = h.b2, hit.point = h.point;
    return true;
  }
};
static_assert(Model<Reference>);

// A fresh reference configuration (label "3dla long double").
std::unique_ptr<Config> make_reference();

struct Recording {
  std::vector<RayInput> rays;  // the sample, in the renderer's order
  std::size_t traced = 0;      // rays the render traced (all kinds)
  Image image;                 // the reference image
  double scene_radius = 1;     // World::radius, the scale of hit point errors
};

// Renders `scene` with the reference on the calling thread, recording every
// ray, and keeps at most `max_rays` of them, evenly spaced in render order.
// A ray is stored as the two points a = its reference point and
// b = a + radius * direction, rounded to double.
Recording record_reference(const LoadedScene& scene, const RenderSettings& rs, std::size_t max_rays);

// The indices floor(i * n / k), i < k: k of n evenly spaced (all if k >= n).
std::vector<std::size_t> even_sample(std::size_t n, std::size_t k);

}  // namespace rt::accuracy
