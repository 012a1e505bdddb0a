#include "assets/detail/revolve.hpp"

#include <cmath>
#include <numbers>

namespace rt::detail {

void revolve_rings(const std::vector<ProfileRing>& rings, int segments, Mesh& mesh) {
  // segments + 1 columns: the seam column is duplicated so u can reach 1.
  const uint32_t columns = static_cast<uint32_t>(segments) + 1;
  const uint32_t first = static_cast<uint32_t>(mesh.positions.size());
  for (const ProfileRing& ring : rings) {
    for (uint32_t j = 0; j < columns; ++j) {
      const double u = double(j) / segments;
      // At j == segments use exactly the seam angle, so the seam is welded in position.
      const double phi = j == uint32_t(segments) ? 0.0 : 2 * std::numbers::pi * u;
      const double c = std::cos(phi), s = std::sin(phi);
      mesh.positions.push_back({ring.r * c, ring.h, ring.r * s});
      mesh.normals.push_back({ring.normal_r * c, ring.normal_h, ring.normal_r * s});
      mesh.uvs.push_back({u, ring.v});
    }
  }
  for (std::size_t k = 0; k + 1 < rings.size(); ++k) {
    const ProfileRing& lower = rings[k];
    const ProfileRing& upper = rings[k + 1];
    if (lower.r == upper.r && lower.h == upper.h) continue;  // crease split
    const bool lower_on_axis = lower.r == 0, upper_on_axis = upper.r == 0;
    if (lower_on_axis && upper_on_axis) continue;  // a stretch along the axis has no area
    const uint32_t base = first + static_cast<uint32_t>(k) * columns;
    for (uint32_t j = 0; j < uint32_t(segments); ++j) {
      // Quad a(k,j) b(k+1,j) d(k+1,j+1) c(k,j+1); (b - a) x (c - a) points
      // outward when the profile keeps the outside on its right.
      const uint32_t a = base + j, c = a + 1, b = a + columns, d = b + 1;
      if (!lower_on_axis) mesh.triangles.push_back({a, b, c});
      if (!upper_on_axis) mesh.triangles.push_back({b, d, c});
    }
  }
}

}  // namespace rt::detail
