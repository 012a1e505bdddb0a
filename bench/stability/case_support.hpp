#pragma once
// What the stiff cases of the stability suite (cases/*.cpp) share: their
// rays, materials and scenes, tracing through a configuration's world in its
// local frame, and the checks and counts of their rows.
#include <cstddef>
#include <string>
#include <vector>

#include "assets/detail/vec_ops.hpp"
#include "cases.hpp"

namespace rt::stability {

using accuracy::Config;
using accuracy::RayAnswer;
using accuracy::RayInput;
using accuracy::Real;
using detail::add;
using detail::normalized;
using detail::scale;
using detail::sub;

bool is_double(const Config& c);

// The line from a along d, as RayInput (b one length unit of d away).
RayInput ray(const Vec3d& a, const Vec3d& d);

MaterialDesc material(const std::string& name, double transparency = 0, double ior = 1, double reflectivity = 0);

// A scene of the given meshes (object space = world space), each with its
// material, one light above, the default camera.
LoadedScene scene_of(std::vector<Mesh> meshes, std::vector<MaterialDesc> materials,
                     const std::vector<int>& material_of);

// A square grid of 2 n^2 triangles over [-h, h]^2 at y = 0, facing +y.
Mesh grid(int n, double h);

bool finite(const accuracy::Vec3L& v);
bool finite(const RayAnswer& a);
double distance(const accuracy::Vec3L& a, const Vec3d& b);

CaseRow row_of(const Config& c);

// The cases' rays are in the scene's coordinates; a configuration traces in
// its world's local frame, and its hit points come back from it.
std::vector<RayInput> in_frame(const Config& c, std::vector<RayInput> rays);
std::vector<RayAnswer> trace(const Config& c, const std::vector<RayInput>& scene_rays);

// Builds c's world for `scene`, runs f(), and releases the world (also when
// f throws).
template <class F>
auto with_world(Config& c, const LoadedScene& scene, const RenderSettings& rs, F&& f) {
  struct Release {
    Config& c;
    ~Release() { c.release(); }
  };
  c.build(scene, rs);
  Release release{c};
  return f();
}

RenderSettings trace_settings();

// The rays (in the scene's coordinates) traced through c's world of `scene`.
std::vector<RayAnswer> trace_in(Config& c, const LoadedScene& scene, const std::vector<RayInput>& rays);

// Adds "count what" to the row's violations when count is not zero.
void violate(CaseRow& row, std::size_t count, const std::string& what);

}  // namespace rt::stability
