#include "core/features.hpp"

#include <vector>

#include "assets/error.hpp"
#include "assets/mesh_file.hpp"
#include "core/scene.hpp"

namespace rt {

#ifdef RT_FEATURES_KNOWN
// CMake's RT_ALL_FEATURES (raytracer/CMakeLists.txt) names every feature, and only those.
static_assert(parse_features(RT_FEATURES_KNOWN, ',') == kAllFeatures, "RT_ALL_FEATURES differs from kFeatureNames");
#endif

namespace {

// A place the scene needs a feature: "file:line: <kind> '<name>' [of material
// '<material>'] <what>". Pointers into the SceneDesc: the strings are made
// only for a refusal.
struct Use {
  Feature feature;
  const std::string* where;
  const char* kind;
  const std::string* name;
  const char* what;
  const std::string* material = nullptr;  // an object's, for its shading
};

// Every use, in file order: the textures and bump maps of every material
// (load_scene reads them all), then each object's mesh and the shading of
// its material, located at the object (SceneDesc keeps no material lines:
// a larger SceneDesc or MaterialDesc changes GCC's code for Renderer::trace).
std::vector<Use> uses(const SceneDesc& d) {
  std::vector<Use> out;
  for (const MaterialDesc& m : d.materials) {
    if (!m.texture.empty()) out.push_back({Feature::Texture, &m.texture_where, "material", &m.name, "has a texture"});
    if (!m.bump.empty()) out.push_back({Feature::Bump, &m.bump_where, "material", &m.name, "has a bump map"});
  }
  for (const ObjectDesc& o : d.objects) {
    auto use = [&](Feature f, const char* what) { out.push_back({f, &o.where, "object", &o.name, what}); };
    switch (o.mesh.kind) {
      case MeshDesc::Kind::Box:
        use(Feature::Box, "is a box");
        break;
      case MeshDesc::Kind::Sphere:
        use(Feature::Sphere, "is a sphere");
        break;
      case MeshDesc::Kind::Lathe:
        use(Feature::Lathe, "is a lathe");
        break;
      case MeshDesc::Kind::Teapot:
        use(Feature::Teapot, "is a teapot");
        break;
      case MeshDesc::Kind::Obj:
        use(Feature::Obj, is_obj_file(o.mesh.file) ? "is an OBJ file" : "is a mesh file");
        break;
    }
    if (o.material < 0 || o.material >= int(d.materials.size())) continue;
    const MaterialDesc& m = d.materials[o.material];
    auto shade = [&](Feature f, const char* what) { out.push_back({f, &o.where, "object", &o.name, what, &m.name}); };
    if (m.specular[0] > 0 || m.specular[1] > 0 || m.specular[2] > 0)
      shade(Feature::Specular, "has a specular highlight");
    // Transparency needs reflection too: total internal reflection reflects it.
    if (m.reflectivity > 0 || m.transparency > 0)
      shade(Feature::Reflection, m.reflectivity > 0 ? "is reflective" : "is transparent");
    if (m.transparency > 0) shade(Feature::Refraction, "is transparent");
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
        if (!first)
          first = &u;
        else {
          if (!others.empty()) others += ", ";
          others += std::string(f.name) + " (" + *u.where + ")";
        }
        break;
      }
  }
  if (!first) return;
  // The lists as cmake takes them (quoted for the shell: ';').
  const std::string of = first->material ? " of material '" + *first->material + "'" : "";
  throw InputError(*first->where + ": " + first->kind + " '" + *first->name + "'" + of + " " + first->what +
                   ": it needs '" + std::string(name_of(first->feature)) +
                   "', which this build of the ray tracer leaves out (-DRT_FEATURES=\"" + feature_list(built) + "\")" +
                   (others.empty() ? "" : "; also missing: " + others) +
                   "\n  rebuild with -DRT_FEATURES=all (the default), or for this scene with -DRT_FEATURES=\"" +
                   feature_list(scene_features(scene)) + "\" (scripts/scene-build.sh " + scene.file + " DIR)");
}

}  // namespace rt
