#include "case_support.hpp"

#include <cmath>
#include <limits>

namespace rt::stability {

bool is_double(const Config& c) { return c.info().precision != rt::Precision::f32; }

RayInput ray(const Vec3d& a, const Vec3d& d) {
  RayInput r;
  r.a = {a[0], a[1], a[2]};
  Vec3d b = add(a, d);
  r.b = {b[0], b[1], b[2]};
  r.tmax = std::numeric_limits<double>::infinity();
  return r;
}

MaterialDesc material(const std::string& name, double transparency, double ior, double reflectivity) {
  MaterialDesc m;
  m.name = name;
  m.transparency = transparency;
  m.ior = ior;
  m.reflectivity = reflectivity;
  if (transparency > 0) m.diffuse = {0.02, 0.02, 0.02};
  return m;
}

LoadedScene scene_of(std::vector<Mesh> meshes, std::vector<MaterialDesc> materials,
                     const std::vector<int>& material_of) {
  LoadedScene s;
  s.desc.file = "stability";
  s.desc.materials = std::move(materials);
  s.desc.lights.push_back(LightDesc{});
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    ObjectDesc o;
    o.name = "mesh" + std::to_string(i);
    o.material = material_of[i];
    o.where = "stability:" + std::to_string(i);
    s.desc.objects.push_back(o);
    s.dropped.push_back(0);
  }
  s.meshes = std::move(meshes);
  s.textures.resize(s.desc.materials.size());
  s.bumps.resize(s.desc.materials.size());
  return s;
}

Mesh grid(int n, double h) {
  Mesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.positions.push_back({-h + 2 * h * i / n, 0, -h + 2 * h * j / n});
  auto v = [&](int i, int j) { return uint32_t(i * (n + 1) + j); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      m.triangles.push_back({v(i, j), v(i, j + 1), v(i + 1, j + 1)});
      m.triangles.push_back({v(i, j), v(i + 1, j + 1), v(i + 1, j)});
    }
  return m;
}

bool finite(const accuracy::Vec3L& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }
bool finite(const RayAnswer& a) {
  if (a.face == kNoFace) return true;
  return finite(a.point) && finite(a.reflected) && (!a.refracts || finite(a.refracted));
}
double distance(const accuracy::Vec3L& a, const Vec3d& b) {
  Real dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return double(std::sqrt(dx * dx + dy * dy + dz * dz));
}

CaseRow row_of(const Config& c) { return CaseRow{c.info(), {}, {}}; }

std::vector<RayInput> in_frame(const Config& c, std::vector<RayInput> rays) {
  const LocalFrame& f = c.frame();
  for (RayInput& r : rays) {
    Vec3d a = f.point({r.a[0], r.a[1], r.a[2]}), b = f.point({r.b[0], r.b[1], r.b[2]});
    r.a = {a[0], a[1], a[2]}, r.b = {b[0], b[1], b[2]};
  }
  return rays;
}
std::vector<RayAnswer> trace(const Config& c, const std::vector<RayInput>& scene_rays) {
  std::vector<RayAnswer> out;
  c.trace(in_frame(c, scene_rays), out);
  const LocalFrame& f = c.frame();
  for (RayAnswer& a : out)
    for (int i = 0; i < 3; ++i) a.point[i] = Real(f.origin[i]) + Real(f.unit) * a.point[i];
  return out;
}

RenderSettings trace_settings() {
  RenderSettings rs;
  rs.width = 16, rs.height = 12;
  return rs;
}

std::vector<RayAnswer> trace_in(Config& c, const LoadedScene& scene, const std::vector<RayInput>& rays) {
  return with_world(c, scene, trace_settings(), [&] { return trace(c, rays); });
}

void violate(CaseRow& row, std::size_t count, const std::string& what) {
  if (count) row.violations.push_back(std::to_string(count) + " " + what);
}

}  // namespace rt::stability
