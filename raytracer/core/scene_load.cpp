// Loading a parsed scene: every mesh generated or read, with its checks and
// the scene's limits, and every texture read once.
#include <algorithm>
#include <unordered_map>

#include "assets/detail/vec_ops.hpp"
#include "assets/error.hpp"
#include "assets/limits.hpp"
#include "assets/obj_loader.hpp"
#include "assets/primitives.hpp"
#include "core/features.hpp"
#include "core/scene.hpp"

namespace rt {
using detail::length;

std::size_t LoadedScene::triangles() const {
  std::size_t n = 0;
  for (const Mesh& m : meshes) n += m.triangles.size();
  return n;
}
std::size_t LoadedScene::dropped_total() const {
  std::size_t n = 0;
  for (std::size_t d : dropped) n += d;
  return n;
}

LoadedScene load_scene(SceneDesc desc) {
  check_features(desc);  // before anything is loaded: a per-scene build refuses what it left out
  LoadedScene out;
  std::uint64_t triangles = 0;
  std::int64_t texture_pixels = 0;  // all textures together, against limits::kMaxTexturePixels
  for (const ObjectDesc& o : desc.objects) {
    Mesh m;
    try {
      // A mesh source left out is never called (check_features), so not linked.
      switch (o.mesh.kind) {
        case MeshDesc::Kind::Teapot:
          if constexpr (built(Feature::Teapot)) m = make_teapot(o.mesh.file, o.mesh.subdivisions);
          break;
        case MeshDesc::Kind::Sphere:
          if constexpr (built(Feature::Sphere)) m = make_sphere(o.mesh.radius, o.mesh.rings, o.mesh.segments);
          break;
        case MeshDesc::Kind::Box:
          if constexpr (built(Feature::Box)) m = make_box(o.mesh.half_extents);
          break;
        case MeshDesc::Kind::Lathe:
          if constexpr (built(Feature::Lathe)) m = make_lathe(o.mesh.profile, o.mesh.segments, o.mesh.closed_profile);
          break;
        case MeshDesc::Kind::Obj:
          if constexpr (built(Feature::Obj)) m = load_obj(o.mesh.file);
          break;
      }
    } catch (const InputError& e) {
      throw InputError(o.where + ": object '" + o.name + "': " + e.what());
    } catch (const std::invalid_argument& e) {
      throw InputError(o.where + ": object '" + o.name + "': " + e.what());
    }
    if (o.mesh.scale != 1)
      for (Vec3d& p : m.positions)
        for (double& c : p) c *= o.mesh.scale;
    // A rotation keeps distances from the origin, the translation adds at most its length.
    double reach = 0;
    for (const Vec3d& p : m.positions) reach = std::max(reach, length(p));
    if (!(reach + length(o.motion.t) <= limits::kMaxCoordinate))
      throw InputError(o.where + ": object '" + o.name + "' reaches beyond " + limits::coordinate_limit_text());
    out.dropped.push_back(drop_degenerate_triangles(m));
    if (m.triangles.empty()) throw InputError(o.where + ": object '" + o.name + "' has no triangles");
    triangles += m.triangles.size();
    try {
      limits::check_triangle_count("the objects up to this one", triangles);
    } catch (const InputError& e) {
      throw InputError(o.where + ": object '" + o.name + "': " + e.what());
    }
    out.meshes.push_back(std::move(m));
  }
  std::unordered_map<std::string, std::shared_ptr<const Texture>> cache;
  auto texture = [&](const std::string& path, const std::string& where) -> std::shared_ptr<const Texture> {
    if (path.empty()) return nullptr;
    if (auto it = cache.find(path); it != cache.end()) return it->second;
    auto t = std::make_shared<Texture>();
    try {
      t->image = read_png(path, limits::kMaxTexturePixels);
    } catch (const std::exception& e) {
      throw InputError(where + ": texture: " + e.what());
    }
    texture_pixels += std::int64_t(t->image.width) * t->image.height;
    if (texture_pixels > limits::kMaxTexturePixels)
      throw InputError(where + ": texture: the scene's textures together have " + std::to_string(texture_pixels) +
                       " pixels, over the limit of " + std::to_string(limits::kMaxTexturePixels));
    cache[path] = t;
    return t;
  };
  for (const MaterialDesc& m : desc.materials) {
    out.textures.push_back(built(Feature::Texture) ? texture(m.texture, m.texture_where) : nullptr);
    out.bumps.push_back(built(Feature::Bump) ? texture(m.bump, m.bump_where) : nullptr);
  }
  out.desc = std::move(desc);
  return out;
}

}  // namespace rt
