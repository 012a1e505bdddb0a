#include "assets/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "assets/detail/revolve.hpp"
#include "assets/detail/vec_ops.hpp"
#include "assets/limits.hpp"

namespace rt {

using detail::ProfileRing;

Mesh make_sphere(double radius, int rings, int segments) {
  if (!(radius > 0) || rings < 2 || segments < 3)
    throw std::invalid_argument("make_sphere: need radius > 0, rings >= 2, segments >= 3");
  limits::check_triangle_count(
      "a sphere of " + std::to_string(rings) + " rings and " + std::to_string(segments) + " segments",
      2 * std::uint64_t(segments) * std::uint64_t(rings - 1));
  // Bottom pole to top pole keeps the outside on the profile's right.
  std::vector<ProfileRing> profile;
  for (int i = 0; i <= rings; ++i) {
    const double theta = std::numbers::pi * i / rings;
    const double nr = i == 0 || i == rings ? 0.0 : std::sin(theta);  // exact poles
    const double nh = -std::cos(theta);
    profile.push_back({radius * nr, radius * nh, nr, nh, double(i) / rings});
  }
  Mesh mesh;
  detail::revolve_rings(profile, segments, mesh);
  return mesh;
}

Mesh make_box(Vec3d half_extents) {
  if (!(half_extents[0] > 0 && half_extents[1] > 0 && half_extents[2] > 0))
    throw std::invalid_argument("make_box: half extents must be positive");
  Mesh mesh;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      // Tangents t1, t2 with t1 x t2 = outward normal, so corners in
      // (-,-) (+,-) (+,+) (-,+) order are counter-clockwise from outside.
      const int a1 = sign > 0 ? (axis + 1) % 3 : (axis + 2) % 3;
      const int a2 = sign > 0 ? (axis + 2) % 3 : (axis + 1) % 3;
      const uint32_t first = static_cast<uint32_t>(mesh.positions.size());
      constexpr double corner_s[4] = {-1, 1, 1, -1}, corner_t[4] = {-1, -1, 1, 1};
      for (int c = 0; c < 4; ++c) {
        Vec3d p{}, n{};
        p[axis] = sign * half_extents[axis];
        p[a1] = corner_s[c] * half_extents[a1];
        p[a2] = corner_t[c] * half_extents[a2];
        n[axis] = sign;
        mesh.positions.push_back(p);
        mesh.normals.push_back(n);
        mesh.uvs.push_back({(corner_s[c] + 1) / 2, (corner_t[c] + 1) / 2});
      }
      mesh.triangles.push_back({first, first + 1, first + 2});
      mesh.triangles.push_back({first, first + 2, first + 3});
    }
  }
  return mesh;
}

namespace {

constexpr double crease_cosine = 0.7071067811865476;  // turns sharper than 45 degrees

// Twice the signed area in the (radius, height) plane; > 0 when counter-clockwise.
double signed_double_area(const std::vector<Vec2d>& p) {
  double sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2d& a = p[i];
    const Vec2d& b = p[(i + 1) % p.size()];
    sum += a[0] * b[1] - b[0] * a[1];
  }
  return sum;
}

// A profile segment that sweeps a surface: it has length and is not on the axis.
struct Segment {
  bool sweeps = false;
  Vec2d normal{};  // unit, to the right of travel
  double length = 0;
};

Segment make_segment(const Vec2d& a, const Vec2d& b) {
  Segment s;
  const double dr = b[0] - a[0], dh = b[1] - a[1];
  s.length = std::hypot(dr, dh);
  s.sweeps = s.length > 0 && !(a[0] == 0 && b[0] == 0);
  if (s.length > 0) s.normal = {dh / s.length, -dr / s.length};
  return s;
}

}  // namespace

Mesh make_lathe(const std::vector<Vec2d>& profile_in, int segments, bool closed_profile) {
  if (segments < 3) throw std::invalid_argument("make_lathe: segments >= 3");
  std::vector<Vec2d> profile;
  for (const Vec2d& p : profile_in) {
    if (!(p[0] >= 0) || !std::isfinite(p[0]) || !std::isfinite(p[1]))
      throw std::invalid_argument("make_lathe: profile radii must be finite and >= 0");
    if (profile.empty() || p != profile.back()) profile.push_back(p);  // drop repeats
  }
  if (closed_profile && profile.size() > 1 && profile.front() == profile.back()) profile.pop_back();
  if (profile.size() < 2) throw std::invalid_argument("make_lathe: profile needs two distinct points");
  // A closed profile may come either way round; make it counter-clockwise so
  // its outside is on the right of travel like an open one.
  if (closed_profile && signed_double_area(profile) < 0) std::reverse(profile.begin(), profile.end());

  const std::size_t n = profile.size();
  const std::size_t segment_count = closed_profile ? n : n - 1;
  std::vector<Segment> segs;
  double total_length = 0;
  for (std::size_t i = 0; i < segment_count; ++i) {
    segs.push_back(make_segment(profile[i], profile[(i + 1) % n]));
    if (segs.back().sweeps) total_length += segs.back().length;
  }
  if (total_length == 0) throw std::invalid_argument("make_lathe: profile sweeps no surface");
  // Each profile segment makes at most two triangles per lathe segment.
  limits::check_triangle_count(
      "a lathe of " + std::to_string(segments) + " segments and " + std::to_string(segment_count) + " profile segments",
      2 * std::uint64_t(segments) * segment_count);

  // Walk the profile emitting, per point, the ring ending the incoming
  // segment and the ring starting the outgoing one: one ring where the
  // profile is smooth, two (a crease) where it turns sharply.
  std::vector<ProfileRing> rings;
  double arc = 0;
  auto emit = [&](const Vec2d& p, const Vec2d& normal) {
    const ProfileRing ring{p[0], p[1], normal[0], normal[1], arc / total_length};
    const bool same_as_last = !rings.empty() && rings.back().r == ring.r && rings.back().h == ring.h &&
                              rings.back().normal_r == ring.normal_r && rings.back().normal_h == ring.normal_h;
    if (!same_as_last) rings.push_back(ring);
  };
  const std::size_t points_to_walk = closed_profile ? n + 1 : n;  // a closed walk returns to point 0
  for (std::size_t k = 0; k < points_to_walk; ++k) {
    const std::size_t i = k % n;
    const Segment* in = i > 0 ? &segs[i - 1] : (closed_profile ? &segs[n - 1] : nullptr);
    const Segment* out = i < segment_count ? &segs[i] : nullptr;
    if (in && !in->sweeps) in = nullptr;
    if (out && !out->sweeps) out = nullptr;
    if (k > 0 && in) arc += in->length;
    const bool walk_start = k == 0, walk_end = closed_profile && k == n;
    if (in && out) {
      const double c = in->normal[0] * out->normal[0] + in->normal[1] * out->normal[1];
      if (c >= crease_cosine) {
        const Vec2d sum{in->normal[0] + out->normal[0], in->normal[1] + out->normal[1]};
        const double len = std::hypot(sum[0], sum[1]);
        emit(profile[i], {sum[0] / len, sum[1] / len});
        continue;
      }
    }
    // A closed walk starts with point 0's outgoing ring and ends with its incoming one.
    if (in && !walk_start) emit(profile[i], in->normal);
    if (out && !walk_end) emit(profile[i], out->normal);
  }
  Mesh mesh;
  detail::revolve_rings(rings, segments, mesh);
  return mesh;
}

}  // namespace rt
