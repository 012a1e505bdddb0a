#pragma once
// Compile-time features of the ray tracer core: what a per-scene build leaves
// out (docs/raytracer.md, "Per-scene builds"). CMake's RT_FEATURES (default
// all) becomes RT_FEATURES_BUILT, a comma-separated list of the names below;
// without it every feature is built. The core tests kBuilt with `if
// constexpr`, so a feature left out is not compiled, its model functions are
// not instantiated and its loaders are not linked, and the full build is the
// code it was. A scene is checked against kBuilt before anything is loaded.
#include <stdexcept>
#include <string>
#include <string_view>

namespace rt {

struct SceneDesc;

// One bit each, in the order --print-features lists them.
enum class Feature : unsigned {
  Box = 1u << 0,         // box meshes (assets/primitives)
  Sphere = 1u << 1,      // UV-sphere meshes (assets/primitives)
  Lathe = 1u << 2,       // surfaces of revolution (assets/primitives)
  Teapot = 1u << 3,      // Bezier-patch teapots (assets/bezier_patches)
  Obj = 1u << 4,         // mesh files: OBJ (tinyobjloader), other formats (Assimp); assets/mesh_file
  Specular = 1u << 5,    // Phong highlights (M::reflect for the highlight direction)
  Reflection = 1u << 6,  // reflected rays (M::reflect); also total internal reflection
  Refraction = 1u << 7,  // refracted rays (M::refract); needs reflection
  Texture = 1u << 8,     // colour maps (PNG read, Texture::sample)
  Bump = 1u << 9,        // bump maps (PNG read, world gradients, Texture::gradient)
};

struct FeatureName {
  Feature feature;
  std::string_view name;
};
inline constexpr FeatureName kFeatureNames[] = {{Feature::Box, "box"},
                                                {Feature::Sphere, "sphere"},
                                                {Feature::Lathe, "lathe"},
                                                {Feature::Teapot, "teapot"},
                                                {Feature::Obj, "obj"},
                                                {Feature::Specular, "specular"},
                                                {Feature::Reflection, "reflection"},
                                                {Feature::Refraction, "refraction"},
                                                {Feature::Texture, "texture"},
                                                {Feature::Bump, "bump"}};
inline constexpr unsigned kAllFeatures = (1u << std::size(kFeatureNames)) - 1;

// "box,sphere" -> its bits; an unknown name throws, which at compile time is
// an error at the throw below ("RT_FEATURES_BUILT names an unknown feature").
constexpr unsigned parse_features(std::string_view list, char separator) {
  unsigned bits = 0;
  while (!list.empty()) {
    std::size_t end = list.find(separator);
    std::string_view name = list.substr(0, end);
    bool known = false;
    for (const FeatureName& f : kFeatureNames)
      if (f.name == name) bits |= unsigned(f.feature), known = true;
    if (!known && name != "none") throw std::invalid_argument("unknown feature '" + std::string(name) + "'");
    list = end == std::string_view::npos ? std::string_view() : list.substr(end + 1);
  }
  return bits;
}

#ifdef RT_FEATURES_BUILT
inline constexpr unsigned kBuilt = parse_features(RT_FEATURES_BUILT, ',');
#else
inline constexpr unsigned kBuilt = kAllFeatures;
#endif
static_assert(!(kBuilt & unsigned(Feature::Refraction)) || (kBuilt & unsigned(Feature::Reflection)),
              "refraction needs reflection (total internal reflection)");

constexpr bool built(Feature f) { return (kBuilt & unsigned(f)) != 0; }

// The features as RT_FEATURES takes them: "box;sphere;specular", "all" for
// every feature, "none" for none.
std::string feature_list(unsigned bits);

// What the scene needs: an object's mesh source, the specular colour,
// reflectivity and transparency of its material, and every material's
// texture and bump map (load_scene reads them all, used or not).
unsigned scene_features(const SceneDesc& scene);

// Throws InputError when the scene needs a feature `built` leaves out:
// "file:line: ... needs 'refraction', which this build leaves out", the other
// missing ones, and the cmake option to rebuild with.
void check_features(const SceneDesc& scene, unsigned built = kBuilt);

}  // namespace rt
