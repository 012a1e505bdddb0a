#pragma once
// Bicubic Bezier patches: reading the project's patch file format (see
// docs/assets.md and scenes/data/teapot.bpt) and tessellating into a Mesh.
#include <array>
#include <string>
#include <vector>

#include "assets/mesh.hpp"

namespace rt {

// Control points row-major: point (row i, column j) is at i * 4 + j; rows step
// along the patch parameter u, columns along v.
using BezierPatch = std::array<Vec3d, 16>;

// Throws InputError "file:line: what is wrong" for a missing or malformed file.
std::vector<BezierPatch> read_bezier_patches(const std::string& path);

// Each patch becomes a (subdivisions + 1)^2 grid of vertices with its own
// copy of shared edges. The outward normal is dP/dv x dP/du (Newell's
// orientation); where that vanishes (a collapsed row at a pole) the normal of
// a nearby interior sample is used. uv = (v, 1 - u) so a texture's rows run
// around the teapot's body, upright. subdivisions >= 1.
Mesh tessellate_bezier_patches(const std::vector<BezierPatch>& patches, int subdivisions);

}  // namespace rt
