#include "core/features.hpp"

#include <vector>

#include "assets/error.hpp"
#include "core/scene.hpp"

namespace rt {

#ifdef RT_FEATURES_KNOWN
// CMake's RT_ALL_FEATURES (raytracer/CMakeLists.txt) names every feature, and only those.
static_assert(parse_features(RT_FEATURES_KNOWN, ',') == kAllFeatures, "RT_ALL_FEATURES differs from kFeatureNames");
#endif

namespace {

// Where the scene first needs a feature, and why ("object 'glass'").
struct Use {
  Feature feature;
  std::string where, why;
};

// Every use, materials first, then objects, each in file order.
std::vector<Use> uses(const SceneDesc& d) {
  std::vector<Use> out;
  for (const MaterialDesc& m : d.materials) {
    const std::string mat = "material '" + m.name + "'";
    if (m.specular[0] > 0 || m.specular[1] > 0 || m.specular[2] > 0)
      out.push_back({Feature::Specular, m.where, mat + " has a specular highlight"});
    // Transparency needs reflection too: total internal reflection reflects it.
    if (m.reflectivity > 0 || m.transparency > 0)
      out.push_back({Feature::Reflection, m.where, mat + (m.reflectivity > 0 ? " is reflective" : " is transparent")});
    if (m.transparency > 0) out.push_back({Feature::Refraction, m.where, mat + " is transparent"});
    if (!m.texture.empty()) out.push_back({Feature::Texture, m.texture_where, mat + " has a texture"});
    if (!m.bump.empty()) out.push_back({Feature::Bump, m.bump_where, mat + " has a bump map"});
  }
  for (const ObjectDesc& o : d.objects) {
    const std::string obj = "object '" + o.name + "'";
    switch (o.mesh.kind) {
      case MeshDesc::Kind::Box: out.push_back({Feature::Box, o.where, obj + " is a box"}); break;
      case MeshDesc::Kind::Sphere: out.push_back({Feature::Sphere, o.where, obj + " is a sphere"}); break;
      case MeshDesc::Kind::Lathe: out.push_back({Feature::Lathe, o.where, obj + " is a lathe"}); break;
      case MeshDesc::Kind::Teapot: out.push_back({Feature::Teapot, o.where, obj + " is a teapot"}); break;
      case MeshDesc::Kind::Obj: out.push_back({Feature::Obj, o.where, obj + " is an OBJ file"}); break;
    }
  }
  return out;
}

std::string_view name_of(Feature f) {
  for (const FeatureName& n : kFeatureNames)
    if (n.feature == f) return n.name;
  return "?";
}

}  // namespace

std::string feature_list(unsigned bits) {
  if (bits == kAllFeatures) return "all";
  std::string s;
  for (const FeatureName& f : kFeatureNames)
    if (bits & unsigned(f.feature)) {
      if (!s.empty()) s += ';';
      s += f.name;
    }
  return s.empty() ? "none" : s;
}

unsigned scene_features(const SceneDesc& scene) {
  unsigned bits = 0;
  for (const Use& u : uses(scene)) bits |= unsigned(u.feature);
  return bits;
}

void check_features(const SceneDesc& scene, unsigned built) {
  const std::vector<Use> all = uses(scene);
  const Use* first = nullptr;
  std::string others;
  for (const FeatureName& f : kFeatureNames) {
    if (built & unsigned(f.feature)) continue;
    for (const Use& u : all)
      if (u.feature == f.feature) {
        if (!first) first = &u;
        else {
          if (!others.empty()) others += ", ";
          others += std::string(f.name) + " (" + u.where + ")";
        }
        break;
      }
  }
  if (!first) return;
  // The lists as cmake takes them (quoted for the shell: ';').
  throw InputError(first->where + ": " + first->why + ": it needs '" + std::string(name_of(first->feature)) +
                   "', which this build of the ray tracer leaves out (-DRT_FEATURES=\"" + feature_list(built) + "\")" +
                   (others.empty() ? "" : "; also missing: " + others) +
                   "\n  rebuild with -DRT_FEATURES=all (the default), or for this scene with -DRT_FEATURES=\"" +
                   feature_list(scene_features(scene)) + "\" (scripts/scene-build.sh " + scene.file + " DIR)");
}

}  // namespace rt
