#pragma once
// Generated meshes for the benchmark scene. Every mesh has unit per-vertex
// normals and uvs, faces outward (counter-clockwise seen from outside) and is
// closed where the shape is closed. Bad arguments throw std::invalid_argument.
#include <string>
#include <vector>

#include "assets/mesh.hpp"

namespace rt {

// UV sphere centred at the origin, poles on the y axis. rings >= 2 latitude
// bands, segments >= 3 longitude bands; 2 * segments * (rings - 1) triangles.
// u runs around (seam at +x), v from the bottom pole (0) to the top (1).
Mesh make_sphere(double radius, int rings, int segments);

// Axis-aligned box centred at the origin, flat-shaded: four vertices of its
// own per face, uv (0,0)..(1,1) on each face.
Mesh make_box(Vec3d half_extents);

// Surface of revolution of a polyline in the (radius, height) half plane
// around the +y axis. With closed_profile the last point joins the first,
// which makes a closed solid (a double-walled glass), and the profile may run
// either way round. An open profile must keep the outside on its right in the
// (radius, height) plane (e.g. run up the outside of a vase). Points with
// radius 0 close the surface on the axis; a stretch along the axis makes no
// surface. Normals come from the profile: smooth where it turns by less than
// 45 degrees, a crease (split vertices) where it turns more.
// u runs around (seam at +x), v along the profile by arc length.
Mesh make_lathe(const std::vector<Vec2d>& profile, int segments, bool closed_profile);

// Newell's Utah teapot from a Bezier patch file (scenes/data/teapot.bpt),
// each patch cut into subdivisions x subdivisions quads:
// 2 * subdivisions^2 triangles per patch, 64 * subdivisions^2 for the 32
// patches, of which 8 * subdivisions are degenerate (lid and bottom poles,
// drop them with drop_degenerate_triangles). Turned from Newell's z-up to
// y-up: (x, y, z) -> (x, z, -y), standing on y = 0, spout toward +x.
// Throws InputError for a malformed file.
Mesh make_teapot(const std::string& patch_file, int subdivisions);

}  // namespace rt
