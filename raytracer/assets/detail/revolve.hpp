#pragma once
// Shared by the sphere and the lathe: sweeps a sequence of profile rings
// around the +y axis and stitches neighbouring rings with triangles.
#include <vector>

#include "assets/mesh.hpp"

namespace rt::detail {

// One profile point in the (radius, height) plane with its profile normal
// (normal_r, normal_h) and its v texture coordinate.
struct ProfileRing {
  double r, h;
  double normal_r, normal_h;
  double v;
};

// Consecutive rings must run with the outside on their right in the
// (radius, height) plane. Rings at the same place (a crease split) and pairs
// on the axis are not stitched; a ring on the axis gets one triangle per
// segment instead of two.
void revolve_rings(const std::vector<ProfileRing>& rings, int segments, Mesh& mesh);

}  // namespace rt::detail
