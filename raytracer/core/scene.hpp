#pragma once
// The model-neutral scene description (plain numbers), parsed from the text
// format of docs/scene-format.md (scene_parser.cpp), the loading of its
// meshes and textures (scene_load.cpp), and its frames (scene_frame.cpp).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "assets/mesh.hpp"
#include "assets/texture.hpp"
#include "assets/vec.hpp"
#include "core/motion.hpp"

namespace rt {

struct CameraDesc {
  Vec3d position{0, 0, 5}, look_at{0, 0, 0}, up{0, 1, 0};
  double fov_degrees = 45;  // vertical field of view
  std::string where;        // "file:line" of the camera block, for messages
};

struct LightDesc {
  Vec3d position{0, 10, 0};
  Vec3d color{1, 1, 1};
  std::string where;  // "file:line" of the light block, for messages
};

struct MaterialDesc {
  std::string name;
  Vec3d ambient{0.1, 0.1, 0.1}, diffuse{0.7, 0.7, 0.7}, specular{0, 0, 0};
  double shininess = 20;
  double reflectivity = 0, transparency = 0, ior = 1;
  std::string texture, bump;  // resolved paths, empty if none
  Vec2d texture_scale{1, 1};  // (u, v) multipliers applied before look-up
  double bump_strength = 1;
  std::string texture_where, bump_where;  // "file:line" of those lines, for messages
};

struct MeshDesc {
  enum class Kind { Teapot, Lathe, Sphere, Box, Obj } kind = Kind::Sphere;
  std::string file;               // teapot patches or OBJ, resolved path
  int subdivisions = 6;           // teapot
  double radius = 1;              // sphere
  int rings = 16, segments = 24;  // sphere, lathe (segments)
  Vec3d half_extents{1, 1, 1};    // box
  std::vector<Vec2d> profile;     // lathe (radius, height)
  bool closed_profile = true;     // lathe
  double scale = 1;               // uniform scale of the mesh data at load
};

struct ObjectDesc {
  std::string name;
  MeshDesc mesh;
  int material = -1;  // index into SceneDesc::materials
  Motion motion;      // object -> world, applied through the model
  std::string where;  // "file:line" of the object, for messages
};

struct SceneDesc {
  std::string file;  // the scene file
  int width = 320, height = 240;
  int max_depth = 5;
  Vec3d background{0, 0, 0};
  Vec3d ambient{0.1, 0.1, 0.1};
  CameraDesc camera;
  std::vector<LightDesc> lights;
  std::vector<MaterialDesc> materials;
  std::vector<ObjectDesc> objects;
};

// The camera's orthonormal frame: right x up = back, back points from
// look_at to the eye. Throws std::invalid_argument when it is not defined
// (eye at look_at, zero up, up parallel to the view).
struct CameraFrame {
  Vec3d right, up, back;
};
CameraFrame camera_frame(const CameraDesc& camera);

// Parses a scene file (see assets/input_file.hpp for the files refused). Throws InputError "file:line: what is wrong".
SceneDesc parse_scene_file(const std::string& path);
// Parses scene text; `file` names it in messages and is the base directory
// for relative paths.
SceneDesc parse_scene(const std::string& text, const std::string& file);

// Resolves a path named in a scene: absolute as is, else against the scene
// file's directory, else against the compiled-in texture directory. Returns
// the first candidate that exists, or the scene-relative one.
std::string resolve_path(const std::string& name, const std::string& scene_file);

// The loaded assets, in plain numbers, shared by every model.
struct LoadedScene {
  SceneDesc desc;
  std::vector<Mesh> meshes;                                     // one per object, object coordinates
  std::vector<std::size_t> dropped;                             // degenerate triangles dropped, per object
  std::vector<std::shared_ptr<const Texture>> textures, bumps;  // per material (null if none)
  std::size_t triangles() const;
  std::size_t dropped_total() const;
};

// Generates/loads every mesh and texture, and checks the scene's place and
// size against the limits of its local frame (docs/limits.md). Throws InputError.
LoadedScene load_scene(SceneDesc desc);

// The frame every model computes in (docs/raytracer.md, "The local frame"):
// a point x of the scene is given to the model as (x - origin) / unit, with
// the origin at the centre of the objects' bounding box and the unit the
// power of two nearest to its half diagonal, so that the model's numbers are
// about 1 wherever the scene is and whatever its size. Translating by the
// origin costs a rounding in double, before any model; scaling by a power of
// two is exact. So a scene far from the origin keeps float's digits, and a
// tiny or huge one neither underflows nor overflows the models' squares.
struct LocalFrame {
  Vec3d origin{0, 0, 0};
  double unit = 1;
  double half_diagonal = 0;  // of the bounding box, in scene units (0 without vertices)
  Vec3d point(const Vec3d& x) const {
    return {(x[0] - origin[0]) / unit, (x[1] - origin[1]) / unit, (x[2] - origin[2]) / unit};
  }
  double length(double l) const { return l / unit; }
  // An object's motion in the frame; it applies to object coordinates
  // divided by `unit` (the rotation is kept, the translation moved).
  Motion motion(const Motion& m) const {
    Motion out = m;
    out.t = point(m.t);
    return out;
  }
};
// The frame of a loaded scene (plain doubles: each vertex placed by its
// object's Motion). The identity for a scene without vertices.
LocalFrame local_frame(const LoadedScene& scene);

}  // namespace rt
