#pragma once
// Recorded rays: every ray a render traced, in plain doubles, with the first
// hit, written by record_rays and read by embree_compare (docs/results/embree.md).
//
// File (little-endian, as on x86-64):
//   header, 32 bytes + name:
//     char     magic[8]      "RTRAYS01"
//     uint32   record_bytes  96
//     uint32   name_bytes    length of the scene name that follows the header
//     uint64   count         number of records
//     uint32   width, height image size the rays were traced for
//     char     name[name_bytes]  the scene file as given on the command line (no NUL)
//   count records of 96 bytes, in the renderer's order (tiles in order, rays
//   in spawn order within a tile: a ray, its shadow rays, then its refracted
//   and reflected subtrees):
//     double   origin[3]     the line's reference point (3dla: Line::q)
//     double   direction[3]  its unit direction (3dla: Line::u)
//     double   tmin, tmax    the query interval tmin < t < tmax as the renderer
//                            asked it (tmax = +inf except for shadow rays)
//     double   t             the first hit's parameter, +inf if none
//     int32    mesh, tri     the first hit: mesh (object) index and triangle
//                            index in the mesh; -1, -1 if none
//     int32    skip_mesh, skip_tri  the face the ray leaves from, ignored by
//                            the query (secondary rays); -1, -1 if none
//     uint8    kind          0 primary, 1 shadow, 2 reflected, 3 refracted
//     uint8    depth         recursion depth of the ray (primary: 0; a shadow
//                            ray has the depth of the ray whose hit it leaves)
//     uint8    pad[6]        zero
// The first hit of a shadow ray is the nearest one in (tmin, tmax) (the
// renderer only asks whether there is any).
#include <cstdint>
#include <string>
#include <vector>

namespace rt::embree_bench {

struct RayRecord {
  double origin[3];
  double direction[3];
  double tmin, tmax;
  double t;
  int32_t mesh, tri;
  int32_t skip_mesh, skip_tri;
  uint8_t kind;
  uint8_t depth;
  uint8_t pad[6];
};
static_assert(sizeof(RayRecord) == 96, "the file format fixes 96-byte records");

enum Kind : uint8_t { kPrimary = 0, kShadow = 1, kReflected = 2, kRefracted = 3 };
const char* kind_name(int kind);

struct RayFile {
  std::string scene;  // as recorded
  uint32_t width = 0, height = 0;
  std::vector<RayRecord> rays;
};

// Throw std::runtime_error with the file name on any failure.
void write_rays(const std::string& path, const RayFile& f);
RayFile read_rays(const std::string& path);

}  // namespace rt::embree_bench
