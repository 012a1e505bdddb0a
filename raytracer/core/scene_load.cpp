// Loading a parsed scene: every mesh generated or read, with its checks and
// the scene's limits, and every texture read once.
#include <algorithm>
#include <unordered_map>

#include "assets/detail/vec_ops.hpp"
#include "assets/error.hpp"
#include "assets/limits.hpp"
#include "assets/mesh_file.hpp"
#include "assets/primitives.hpp"
#include "core/features.hpp"
#include "core/scene.hpp"

namespace rt {
using detail::length;

namespace {

// The scene's place and size against what its local frame needs
// (limits.hpp, docs/limits.md); each refusal names the line to change.
void check_frame(const LoadedScene& scene) {
  const SceneDesc& d = scene.desc;
  if (d.objects.empty()) return;
  const LocalFrame frame = local_frame(scene);
  const double r = frame.half_diagonal;
  const std::string size = "the objects' half diagonal (" + limits::number_text(r) + ")";
  // The object placed farthest from the origin is the one to move.
  const ObjectDesc* farthest = &d.objects.front();
  for (const ObjectDesc& o : d.objects)
    if (length(o.motion.t) > length(farthest->motion.t)) farthest = &o;
  if (!(r >= limits::kMinExtent))
    throw InputError(farthest->where + ": the objects are " + limits::number_text(2 * r) +
                     " across, under the limit of " + limits::number_text(2 * limits::kMinExtent));
  const double offset = length(frame.origin);
  if (!(offset <= limits::kMaxOffsetRatio * r))
    throw InputError(farthest->where + ": the objects' centre is " + limits::number_text(offset) +
                     " from the origin, over the limit of " + limits::number_text(limits::kMaxOffsetRatio) + " times " +
                     size + ": too far for double to place a scene of this size");
  auto near = [&](const Vec3d& p, const std::string& where, const std::string& what) {
    const double distance = length(detail::sub(p, frame.origin));
    if (!(distance <= limits::kMaxViewRatio * r))
      throw InputError(where + ": " + what + " is " + limits::number_text(distance) +
                       " from the objects' centre, over the limit of " + limits::number_text(limits::kMaxViewRatio) +
                       " times " + size);
  };
  near(d.camera.position, d.camera.where.empty() ? d.file : d.camera.where, "the camera position");
  for (const LightDesc& l : d.lights) near(l.position, l.where.empty() ? d.file : l.where, "the light");
}

}  // namespace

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
  out.desc = std::move(desc);
  const SceneDesc& d = out.desc;
  std::uint64_t triangles = 0;
  std::int64_t texture_pixels = 0;  // all textures together, against limits::kMaxTexturePixels
  for (const ObjectDesc& o : d.objects) {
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
          if constexpr (built(Feature::Obj)) m = load_mesh_file(o.mesh.file);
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
    if (!(reach + length(o.motion.t) <= limits::kMaxMagnitude))
      throw InputError(o.where + ": object '" + o.name + "' reaches beyond " + limits::magnitude_limit_text());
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
  check_frame(out);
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
  for (const MaterialDesc& m : d.materials) {
    out.textures.push_back(built(Feature::Texture) ? texture(m.texture, m.texture_where) : nullptr);
    out.bumps.push_back(built(Feature::Bump) ? texture(m.bump, m.bump_where) : nullptr);
  }
  return out;
}

}  // namespace rt
