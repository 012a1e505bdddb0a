#pragma once
// The accuracy tool's view of one ray tracer configuration (a model in one
// implementation and precision): replay rays through it, and render with it.
// Type-erased so that each configuration is compiled in its own generated
// source (bench/accuracy/CMakeLists.txt) and the tool holds them in one list.
#include "app/config.hpp"
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "assets/image.hpp"
#include "core/motion.hpp"
#include "core/render.hpp"
#include "core/scene.hpp"

namespace rt::accuracy {

// The reference's precision (see docs/results/accuracy.md: long double, the
// x87 80-bit format, 64-bit significand, 11 bits beyond double).
using Real = long double;
using Vec3L = std::array<Real, 3>;

// One ray to replay: the line from a towards b. Plain doubles, so that every
// configuration (the reference too) builds its line from the same numbers;
// queried for t in (the configuration's own epsilon, tmax), ignoring `skip`.
struct RayInput {
  std::array<double, 3> a{}, b{};
  double tmax = 0;
  uint32_t skip = kNoFace;
  uint8_t kind = 0;  // RayKind
};

// What a configuration computed for one ray, read back to plain numbers.
struct RayAnswer {
  uint32_t face = kNoFace;  // nearest hit, packed (kNoFace: none)
  bool refracts = false;    // false when there is no hit or on total internal reflection
  Vec3L point{};            // the hit point
  Vec3L reflected{};        // direction of the reflected line, in the face's plane
  Vec3L refracted{};        // direction of the refracted line (when refracts)
};

// What a configuration's sphere test (M::intersect(line, sphere)) reported
// for one line, read back to plain numbers.
struct SphereAnswer {
  bool hit = false;
  double t0 = 0, t1 = 0;  // when hit
};

// A configuration's name on the command line and in the JSON: its name
// (as Config::name()), or "reference" for the long double reference.
inline std::string config_id(const rt::Config& c) {
  return c.precision == rt::Precision::long_double ? "reference" : c.name();
}
// "MODEL/IMPL/PRECISION": the key of figure4's JSON rows.
inline std::string figure4_key(const rt::Config& c) {
  return std::string(c.model) + "/" + std::string(rt::impl_name(c.impl)) + "/" +
         std::string(rt::precision_name(c.precision));
}

class Config {
 public:
  virtual ~Config() = default;
  virtual const rt::Config& info() const = 0;
  // Builds the model's world (BSP included) for `scene`, which must outlive
  // the configuration or the next build.
  virtual void build(const LoadedScene& scene, const RenderSettings& rs) = 0;
  // One full render on the calling thread (World/BSP build excluded, as in
  // figure4's "full render"); returns its seconds.
  virtual double render(Image& image) const = 0;
  // Rays and answers are in the world's local frame (core/scene.hpp), as
  // the reference records them; frame() converts from the scene's own
  // coordinates (after build).
  virtual void trace(const std::vector<RayInput>& rays, std::vector<RayAnswer>& out) const = 0;
  virtual const LocalFrame& frame() const = 0;
  // The model's own sphere test of the line from ray.a towards ray.b against
  // the sphere (centre, radius); needs no world.
  virtual SphereAnswer sphere(const RayInput& ray, const std::array<double, 3>& centre, double radius) const = 0;
  virtual void release() = 0;  // frees the world
  // Case 7 of the stability suite (bench/stability): `steps` compositions,
  // in the model's own operator (M::compose), of the motions of `cycle` in
  // turn, each followed by M::renormalize when `renormalize`; returns where
  // the composed motion moves the origin and the points e1, e2, e3.
  virtual std::array<Vec3L, 4> chain(const std::vector<Motion>& cycle, std::size_t steps, bool renormalize) const = 0;
};

// Every registered configuration (generated from rt_add_model's
// RT_MODEL_CONFIGS), in no particular order.
std::vector<std::unique_ptr<Config>> make_all_configs();

}  // namespace rt::accuracy
