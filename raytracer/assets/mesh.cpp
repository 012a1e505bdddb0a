#include "assets/mesh.hpp"

#include <algorithm>

#include "assets/detail/vec_ops.hpp"

namespace rt {

using namespace detail;

double triangle_double_area(const Mesh& mesh, const std::array<uint32_t, 3>& t) {
  const Vec3d& a = mesh.positions[t[0]];
  return length(cross(sub(mesh.positions[t[1]], a), sub(mesh.positions[t[2]], a)));
}

namespace {

// Area relative to the longest edge squared, so the test is scale-free; the
// tolerance absorbs the round-off of evaluating a collapsed Bezier row.
bool is_degenerate(const Mesh& mesh, const std::array<uint32_t, 3>& t) {
  if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  const Vec3d& a = mesh.positions[t[0]];
  const Vec3d& b = mesh.positions[t[1]];
  const Vec3d& c = mesh.positions[t[2]];
  const double longest2 = std::max({dot(sub(b, a), sub(b, a)), dot(sub(c, b), sub(c, b)), dot(sub(a, c), sub(a, c))});
  constexpr double relative_tolerance = 1e-12;
  return triangle_double_area(mesh, t) <= relative_tolerance * longest2;
}

}  // namespace

std::size_t drop_degenerate_triangles(Mesh& mesh) {
  const std::size_t before = mesh.triangles.size();
  std::erase_if(mesh.triangles, [&](const auto& t) { return is_degenerate(mesh, t); });
  return before - mesh.triangles.size();
}

}  // namespace rt
