#pragma once
// Wavefront OBJ meshes through tinyobjloader.
#include <string>

#include "assets/mesh.hpp"

namespace rt {

// All shapes of the file in one mesh, polygons triangulated. Missing normals
// are computed (area-weighted smooth normals), missing uvs are (0, 0).
// Vertices are unique per (position, normal, uv) index triple of the file.
// Throws InputError naming the file (and the line where the loader says).
Mesh load_obj(const std::string& path);

}  // namespace rt
