#pragma once
// An indexed triangle mesh in plain numbers, the common currency of the
// primitive generators, the teapot tessellator and the OBJ loader.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "assets/vec.hpp"

namespace rt {

struct Mesh {
  std::vector<Vec3d> positions;                    // per vertex
  std::vector<Vec3d> normals;                      // per vertex, unit, smooth shading normals
  std::vector<Vec2d> uvs;                          // per vertex texture coordinates
  std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise seen from outside
};

// Removes zero-area triangles: repeated vertex indices, coincident positions
// (the teapot's lid and bottom poles) or collinear corners. Vertices are kept.
// Returns the number of triangles dropped.
std::size_t drop_degenerate_triangles(Mesh& mesh);

// Twice the area of triangle t (the length of its edge cross product).
double triangle_double_area(const Mesh& mesh, const std::array<uint32_t, 3>& t);

}  // namespace rt
