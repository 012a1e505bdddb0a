#include "cases.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <stdexcept>

#include "assets/primitives.hpp"
#include "errors.hpp"
#include "tools/image_compare.hpp"

namespace rt::stability {

using accuracy::Config;
using accuracy::RayAnswer;
using accuracy::RayInput;
using accuracy::Real;

namespace {

constexpr double kPi = 3.14159265358979323846;

bool is_double(const Config& c) { return c.info().precision != rt::Precision::f32; }

Vec3d add(const Vec3d& a, const Vec3d& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3d mul(double s, const Vec3d& a) { return {s * a[0], s * a[1], s * a[2]}; }
double norm(const Vec3d& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
Vec3d unit(const Vec3d& a) { return mul(1 / norm(a), a); }

// The line from a along d, as RayInput (b one length unit of d away).
RayInput ray(const Vec3d& a, const Vec3d& d) {
  RayInput r;
  r.a = {a[0], a[1], a[2]};
  Vec3d b = add(a, d);
  r.b = {b[0], b[1], b[2]};
  r.tmax = std::numeric_limits<double>::infinity();
  return r;
}

MaterialDesc material(const std::string& name, double transparency = 0, double ior = 1, double reflectivity = 0) {
  MaterialDesc m;
  m.name = name;
  m.transparency = transparency;
  m.ior = ior;
  m.reflectivity = reflectivity;
  if (transparency > 0) m.diffuse = {0.02, 0.02, 0.02};
  return m;
}

// A scene of the given meshes (object space = world space), each with its
// material, one light above, the default camera.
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

// A square grid of 2 n^2 triangles over [-h, h]^2 at y = 0, facing +y.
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

// The cases' rays are in the scene's coordinates; a configuration traces in
// its world's local frame, and its hit points come back from it.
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

RenderSettings trace_settings() {
  RenderSettings rs;
  rs.width = 16, rs.height = 12;
  return rs;
}

// The rays (in the scene's coordinates) traced through c's world of `scene`.
std::vector<RayAnswer> trace_in(Config& c, const LoadedScene& scene, const std::vector<RayInput>& rays) {
  return with_world(c, scene, trace_settings(), [&] { return trace(c, rays); });
}

void violate(CaseRow& row, std::size_t count, const std::string& what) {
  if (count) row.violations.push_back(std::to_string(count) + " " + what);
}

}  // namespace

// Case 2: rays grazing a plane of triangles, parallel to it, in it, with a
// -0.0 component, and starting exactly on the kd-tree's split planes (the
// grid lines, where its candidate planes are).
CaseResult grazing_rays(Configs& configs) {
  CaseResult res{"grazing and parallel rays",
                 "A 10x10 grid of squares (200 triangles) over [-5, 5]^2 in "
                 "the plane y = 0. Rays through a point "
                 "P of the plane with d.n = +-1e-8 and +-1e-15 (|d| ~ 1) from "
                 "10 units away must hit at P; rays "
                 "parallel to the plane 1 unit above it (d.n = 0 and -0.0) "
                 "must miss; rays in the plane must give "
                 "no NaN (hit or miss both allowed); rays starting exactly on "
                 "a split plane (x = 1, z = -2) and "
                 "going straight down, onto a shared edge, must hit.",
                 {"rays", "NaN", "missed", "false hits", "max |p - P|"},
                 {"float: the rays with d.n = +-1e-15 are not asserted (the "
                  "line's direction is rounded to 2^-24 "
                  "relative, so its crossing with the plane can move by 10 x "
                  "2^-24 / 1e-15 ~ 1e9 units); their "
                  "results are counted in the table."},
                 {}};
  LoadedScene scene = scene_of({grid(10, 5)}, {material("plane")}, {0});
  struct Expect {
    RayInput r;
    enum { Hit, Miss, Any } what;
    Vec3d at;
    bool float_asserted = true;
  };
  std::vector<Expect> rays;
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-4.5, 4.5);
  for (int k = 0; k < 40; ++k) {
    Vec3d P{u(rng), 0, u(rng)};
    for (double s : {1e-8, -1e-8, 1e-15, -1e-15}) {
      Vec3d d = unit({1, s, 0.25});
      rays.push_back({ray(sub(P, mul(10, d)), d), Expect::Hit, P, std::abs(s) > 1e-12});
    }
    rays.push_back({ray({P[0], 1, P[2]}, {1, 0, 0.3}), Expect::Miss, {}});
    rays.push_back({ray({P[0], 1, P[2]}, {-1, -0.0, -0.0}), Expect::Miss, {}});
    rays.push_back({ray({P[0], 0, P[2]}, {1, 0, 0.3}), Expect::Any, {}});
    rays.push_back({ray({P[0], -0.0, P[2]}, {-0.0, 0, 1}), Expect::Any, {}});
  }
  for (double z : {-3.7, 0.4, 2.2}) {
    rays.push_back({ray({1, 3, z}, {0, -1, 0}), Expect::Hit, {1, 0, z}});
    rays.push_back({ray({1, 3, z}, {-0.0, -1, -0.0}), Expect::Hit, {1, 0, z}});
    rays.push_back({ray({z, 3, -2}, {0, -1, 0}), Expect::Hit, {z, 0, -2}});
  }
  for (auto& c : configs) {
    std::vector<RayInput> in;
    for (const auto& e : rays) in.push_back(e.r);
    std::vector<RayAnswer> out = trace_in(*c, scene, in);
    CaseRow row = row_of(*c);
    std::size_t nan = 0, missed = 0, false_hits = 0;
    double worst = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Expect& e = rays[i];
      bool asserted = is_double(*c) || e.float_asserted;
      if (!finite(out[i])) ++nan;
      if (e.what == Expect::Hit) {
        if (out[i].face == kNoFace) {
          if (asserted) ++missed;
        } else if (asserted) {
          worst = std::max(worst, distance(out[i].point, e.at));
        }
      }
      if (e.what == Expect::Miss && out[i].face != kNoFace) ++false_hits;
    }
    row.values = {double(rays.size()), double(nan), double(missed), double(false_hits), worst};
    violate(row, nan, "answers with a NaN or Inf");
    violate(row, missed, "grazing or split-plane rays missed the plane");
    violate(row, false_hits, "parallel rays hit the plane");
    // A hit point is off by the crossing's rounding: |P| eps / |d.n| for
    // the 1e-8 rays, eps the type's epsilon.
    double tol = (is_double(*c) ? 1e-16 : 6e-8) * 20 / 1e-8;
    if (worst > tol) row.violations.push_back("a grazing hit is " + std::to_string(worst) + " from P");
    res.rows.push_back(row);
  }
  return res;
}

// Case 3: closed meshes hit through their shared edges and vertices, by
// rays aimed at each vertex and edge midpoint from outside, jittered by a
// few ulps. Every ray enters the closed surface, so a miss is a leak.
CaseResult shared_edges(Configs& configs) {
  CaseResult res{"shared edges and vertices",
                 "A sphere mesh (radius 1, 16 rings, 24 segments) and a box (half extents 1, 0.5, 2) are the "
                 "closed meshes. For each "
                 "vertex and edge midpoint Q, rays from "
                 "3 Q + (0.1, 0.2, 0.3) towards Q, with Q jittered by up to 4 "
                 "ulps per coordinate (seed 3), enter "
                 "the mesh; a ray with no hit is a leak.",
                 {"rays", "leaks", "NaN"},
                 {"float: leaks are counted, not asserted. The model computes "
                  "in float from double inputs, so a "
                  "jitter of 4 double ulps is below its resolution; a float "
                  "leak is a crack of the float "
                  "model's own edge test."},
                 {}};
  std::vector<Mesh> meshes{make_sphere(1, 16, 24), make_box({1, 0.5, 2})};
  for (auto& p : meshes[1].positions) p = add(p, {3, 0, 0});
  for (auto& p : meshes[0].positions) p = add(p, {-3, 0, 0});
  std::vector<RayInput> rays;
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> ulps(-4, 4);
  auto jitter = [&](Vec3d q) {
    for (double& c : q) c = c == 0 ? ulps(rng) * 4.9e-324 : c * (1 + ulps(rng) * 0x1p-53);
    return q;
  };
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const Mesh& mesh = meshes[m];
    Vec3d centre = m == 0 ? Vec3d{-3, 0, 0} : Vec3d{3, 0, 0};
    std::set<std::pair<uint32_t, uint32_t>> edges;
    for (const auto& t : mesh.triangles)
      for (int j = 0; j < 3; ++j) edges.insert(std::minmax(t[j], t[(j + 1) % 3]));
    std::vector<Vec3d> targets(mesh.positions.begin(), mesh.positions.end());
    for (const auto& [a, b] : edges) targets.push_back(mul(0.5, add(mesh.positions[a], mesh.positions[b])));
    for (const Vec3d& q : targets) {
      Vec3d Q = jitter(q);
      Vec3d from = add(centre, add(mul(3, sub(q, centre)), {0.1, 0.2, 0.3}));
      rays.push_back(ray(from, sub(Q, from)));
    }
  }
  LoadedScene scene = scene_of(std::move(meshes), {material("solid")}, {0, 0});
  for (auto& c : configs) {
    std::vector<RayAnswer> out = trace_in(*c, scene, rays);
    CaseRow row = row_of(*c);
    std::size_t leaks = 0, nan = 0;
    for (const auto& a : out) {
      if (a.face == kNoFace) ++leaks;
      if (!finite(a)) ++nan;
    }
    row.values = {double(rays.size()), double(leaks), double(nan)};
    if (is_double(*c)) violate(row, leaks, "rays leaked through shared edges or vertices");
    violate(row, nan, "answers with a NaN or Inf");
    res.rows.push_back(row);
  }
  return res;
}

// Case 4: zero-area triangles must never be hit; needles and tiny
// triangles are hit where the reference hits them.
CaseResult degenerate_triangles(Configs& configs) {
  CaseResult res{"degenerate triangles",
                 "Zero-area triangles (three collinear corners, exactly: corners on a "
                 "2^-10 grid and their midpoint; "
                 "two equal corners; all three equal) hit by rays "
                 "aimed at points of their segment; needles of aspect ratio 1e6 (length "
                 "1, width 1e-6) hit at "
                 "their centroid; triangles with edges of 1e-6 seen from 1e3 away, aimed "
                 "at their centroid. Not "
                 "through load_scene, which drops zero-area triangles: these reach the "
                 "models.",
                 {"rays", "degenerate hits", "needle misses", "tiny misses", "NaN"},
                 {"float: the tiny triangles seen from 1e3 away are not asserted: the "
                  "ray's origin rounds to "
                  "2^-24 x 1e3 = 6e-5, sixty times the triangle's size.",
                  "float: needle misses are counted, not asserted: a width of 1e-6 at "
                  "coordinates near 1 is 16 "
                  "float ulps, and the edge tests round by several."},
                 {}};
  Mesh degenerate, needles, tiny;
  std::vector<RayInput> rays;
  std::vector<int> kind;  // 0 degenerate, 1 needle, 2 tiny
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  // Corners on a grid of 2^-10, so that b - a, the midpoint and every
  // model's products of them are exact: the triangles are exactly flat.
  auto dyadic = [&] { return std::round(u(rng) * 1024) / 1024; };
  for (int k = 0; k < 30; ++k) {
    Vec3d a{dyadic(), dyadic(), dyadic()}, b{dyadic(), dyadic(), dyadic()};
    uint32_t base = uint32_t(degenerate.positions.size());
    degenerate.positions.insert(degenerate.positions.end(), {a, b, mul(0.5, add(a, b)), a, b, a, a, a});
    degenerate.triangles.push_back({base, base + 1, base + 2});      // collinear
    degenerate.triangles.push_back({base + 3, base + 4, base + 5});  // two equal corners
    degenerate.triangles.push_back({base + 5, base + 6, base + 7});  // a point
    for (double w : {0.1, 0.5, 0.9}) {
      Vec3d q = add(mul(w, a), mul(1 - w, b));
      Vec3d from = add(q, {0.3, 2, 0.1});
      rays.push_back(ray(from, sub(q, from)));
      kind.push_back(0);
    }
    rays.push_back(ray(add(a, {0, 1, 0}), {0, -1, 0}));
    kind.push_back(0);
  }
  for (int k = 0; k < 30; ++k) {
    Vec3d a{u(rng), u(rng), 5 + u(rng)}, axis = unit({u(rng), u(rng), 0}), side{-axis[1], axis[0], 0};
    uint32_t base = uint32_t(needles.positions.size());
    Vec3d b = add(a, axis), c = add(a, add(mul(0.5, axis), mul(1e-6, side)));
    needles.positions.insert(needles.positions.end(), {a, b, c});
    needles.triangles.push_back({base, base + 1, base + 2});
    Vec3d centroid = mul(1.0 / 3, add(a, add(b, c)));
    rays.push_back(ray(add(centroid, {0, 0, 2}), {0, 0, -1}));
    kind.push_back(1);
  }
  for (int k = 0; k < 30; ++k) {
    Vec3d a{-20 + u(rng), u(rng), u(rng)};
    uint32_t base = uint32_t(tiny.positions.size());
    Vec3d b = add(a, {1e-6, 0, 0}), c = add(a, {0, 1e-6, 0});
    tiny.positions.insert(tiny.positions.end(), {a, b, c});
    tiny.triangles.push_back({base, base + 1, base + 2});
    Vec3d centroid = mul(1.0 / 3, add(a, add(b, c)));
    Vec3d from = add(centroid, mul(1e3, unit({0.2, 0.1, 1})));
    rays.push_back(ray(from, sub(centroid, from)));
    kind.push_back(2);
  }
  // The flat triangles in a scene of their own: its frame's origin is then
  // the centre of their grid-aligned box, so they stay exactly flat in it.
  LoadedScene flat = scene_of({degenerate}, {material("m")}, {0});
  LoadedScene thin = scene_of({needles, tiny}, {material("m")}, {0, 0});
  for (auto& c : configs) {
    std::vector<RayInput> flat_rays, thin_rays;
    for (std::size_t i = 0; i < rays.size(); ++i) (kind[i] == 0 ? flat_rays : thin_rays).push_back(rays[i]);
    std::vector<RayAnswer> out = trace_in(*c, flat, flat_rays);
    for (RayAnswer a : trace_in(*c, thin, thin_rays)) {
      if (a.face != kNoFace) a.face = pack_face(face_mesh(a.face) + 1, face_index(a.face));  // meshes 1, 2 as before
      out.push_back(a);
    }
    std::vector<int> kinds;
    for (int k : kind)
      if (k == 0) kinds.push_back(k);
    for (int k : kind)
      if (k != 0) kinds.push_back(k);
    CaseRow row = row_of(*c);
    std::size_t hits = 0, needle = 0, small = 0, nan = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const RayAnswer& a = out[i];
      if (!finite(a)) ++nan;
      if (kinds[i] == 0 && a.face != kNoFace) ++hits;
      if (kinds[i] == 1 && (a.face == kNoFace || face_mesh(a.face) != 1)) ++needle;
      if (kinds[i] == 2 && (a.face == kNoFace || face_mesh(a.face) != 2)) ++small;
    }
    row.values = {double(rays.size()), double(hits), double(needle), double(small), double(nan)};
    violate(row, hits, "hits on zero-area triangles");
    violate(row, nan, "answers with a NaN or Inf");
    if (is_double(*c)) {
      violate(row, needle, "needles missed at their centroid");
      violate(row, small, "tiny triangles missed from 1e3 away");
    }
    res.rows.push_back(row);
  }
  return res;
}

// Case 5: the model's own sphere test (M::intersect(line, sphere), the
// bounding spheres of the core): tangent lines, origins on the surface and
// inside. In the conformal model a tangent line is the point pair of radius^2 ~ 0.
CaseResult spheres(Configs& configs) {
  CaseResult res{"spheres",
                 "A sphere of radius 1.7 at (0.3, -0.2, 0.1) (seed 5): lines "
                 "tangent to it moved inwards or "
                 "outwards by 1e-12 and 1e-6 of the radius (in the conformal model, point "
                 "pairs with r.r ~ 0), origins on the "
                 "surface and halfway inside. Inward tangents must hit; "
                 "origins inside and on the surface must "
                 "hit with t0 <= 0 <= t1 (on the surface to within 4 sqrt(eps) "
                 "of the radius, eps the type's unit roundoff: a root near "
                 "tangency keeps half the digits); no NaN. Outward "
                 "tangents that hit are counted: the Model concept allows a "
                 "looser interval.",
                 {"lines", "NaN", "inner misses", "inside wrong", "outer hits"},
                 {"float: the tangents moved by 1e-12 are not asserted (below "
                  "float's 2^-24 resolution), nor "
                  "those by 1e-6 (16 float ulps of the radius; the squared "
                  "terms of a sphere test leave about "
                  "half the digits)."},
                 {}};
  const std::array<double, 3> c{0.3, -0.2, 0.1};
  const double r = 1.7;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  struct Line {
    RayInput in;
    int kind;  // 0 inner tangent 1e-12, 1 outer 1e-12, 2 inner 1e-6, 3 outer
               // 1e-6, 4 on the surface, 5 inside
  };
  std::vector<Line> lines;
  Vec3d C{c[0], c[1], c[2]};
  for (int k = 0; k < 50; ++k) {
    Vec3d n = unit({g(rng), g(rng), g(rng)}), t = unit({g(rng), g(rng), g(rng)});
    double nt = t[0] * n[0] + t[1] * n[1] + t[2] * n[2];
    Vec3d d = unit(sub(t, mul(nt, n)));  // tangent direction
    const double offsets[4] = {1 - 1e-12, 1 + 1e-12, 1 - 1e-6, 1 + 1e-6};
    for (int j = 0; j < 4; ++j) lines.push_back({ray(sub(add(C, mul(r * offsets[j], n)), mul(5, d)), d), j});
    lines.push_back({ray(add(C, mul(r, n)), t), 4});
    lines.push_back({ray(add(C, mul(0.5 * r, n)), t), 5});
  }
  for (auto& cfg : configs) {
    CaseRow row = row_of(*cfg);
    std::size_t nan = 0, inner = 0, inside = 0, outer = 0;
    bool dbl = is_double(*cfg);
    // Near tangency a sphere test's square root leaves half the digits: 4
    // sqrt(eps).
    const double surface_tol = 4 * std::sqrt(dbl ? 0x1p-53 : 0x1p-24);
    for (const Line& l : lines) {
      accuracy::SphereAnswer a = cfg->sphere(l.in, c, r);
      if (a.hit && (std::isnan(a.t0) || std::isnan(a.t1))) ++nan;
      if (l.kind == 0 && dbl && !a.hit) ++inner;
      if (l.kind == 2 && dbl && !a.hit) ++inner;
      if (l.kind == 1 || l.kind == 3) outer += a.hit;
      if (l.kind == 4 && (!a.hit || a.t0 > surface_tol * r || a.t1 < -surface_tol * r)) ++inside;
      if (l.kind == 5 && (!a.hit || !(a.t0 < 0 && a.t1 > 0))) ++inside;
    }
    row.values = {double(lines.size()), double(nan), double(inner), double(inside), double(outer)};
    violate(row, nan, "sphere intervals with a NaN");
    violate(row, inner, "lines just inside the sphere reported as missing it");
    violate(row, inside, "origins inside or on the sphere without 0 in [t0, t1]");
    res.rows.push_back(row);
  }
  return res;
}

// Case 6: refraction at and around the critical angle, at normal incidence,
// with eta = 1, at grazing entry, and through a flat slab.
CaseResult refraction(Configs& configs) {
  const double ior = 1.5, critical = std::asin(1 / ior);
  CaseResult res{"refraction",
                 "A glass slab (ior 1.5, 1 unit thick, |x|, |z| < 5) and one "
                 "of ior 1. From inside the slab, rays "
                 "meet its top face at the critical angle asin(1/1.5) and 1e-9 "
                 "and 1e-6 rad past it (total "
                 "internal reflection) and 1e-6 rad before it (refracts); from "
                 "outside, at normal incidence "
                 "(refracted = incident), at 89.9999 degrees (grazing entry: a "
                 "unit direction at about the "
                 "critical angle), and through ior 1 (refracted = incident). "
                 "Through the slab, each model follows "
                 "its own refracted line to the bottom face: the exit "
                 "direction must equal the entry direction and "
                 "the exit point be displaced by the analytic offset.",
                 {"rays", "NaN", "wrong TIR", "max |u - u_exact|", "slab: max |u_out - u_in|", "slab: max exit error"},
                 {"float: rays 1e-9 rad past the critical angle are not "
                  "asserted (cos of the angle in float moves "
                  "by 6e-8, more than 1e-9); float's tolerances are 1e-5 for "
                  "directions and exit points, double's "
                  "1e-12."},
                 {}};
  Mesh slab = make_box({5, 0.5, 5}), thin = make_box({5, 0.5, 5});
  for (auto& p : thin.positions) p = add(p, {0, -10, 0});
  LoadedScene scene = scene_of({slab, thin}, {material("glass", 1, ior), material("air", 1, 1)}, {0, 1});
  struct Ray {
    RayInput in;
    int kind;  // 0 TIR expected, 1 refracts to u, 2 no NaN only, 3 TIR expected
               // in double only, 4 refracts
    Vec3d u;
  };
  std::vector<Ray> rays;
  auto inside = [&](double theta, double phi) {
    Vec3d d{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
    return ray({0.1, 0, 0.2}, d);
  };
  for (double phi : {0.0, 0.7, 2.1, 4.0}) {
    rays.push_back({inside(critical, phi), 2, {}});
    rays.push_back({inside(critical + 1e-9, phi), 3, {}});
    rays.push_back({inside(critical + 1e-6, phi), 0, {}});
    rays.push_back({inside(critical + 0.2, phi), 0, {}});
    rays.push_back({inside(critical - 1e-6, phi), 4, {}});
    Vec3d down{0, -1, 0};
    rays.push_back({ray({std::cos(phi), 3, std::sin(phi)}, down), 1, down});
    Vec3d through = unit({std::cos(phi), -1, std::sin(phi)});
    rays.push_back({ray(sub({0, -9.5, 0}, mul(2, through)), through), 1, through});
    double g = (90 - 1e-4) * kPi / 180;
    rays.push_back({ray({-4 * std::cos(phi), 0.5 + 4 * std::cos(g) / std::sin(g), -4 * std::sin(phi)},
                        {std::cos(phi) * std::sin(g), -std::cos(g), std::sin(phi) * std::sin(g)}),
                    2,
                    {}});
  }
  // The slab: entry at angle a from the normal, in the plane of phi.
  std::vector<RayInput> entries;
  std::vector<Vec3d> entry_dirs, exits;
  for (double a : {0.1, 0.5, 0.9, 1.3})
    for (double phi : {0.3, 2.5}) {
      Vec3d d{std::sin(a) * std::cos(phi), -std::cos(a), std::sin(a) * std::sin(phi)};
      Vec3d hit{0.2, 0.5, -0.1};
      entries.push_back(ray(sub(hit, mul(2, d)), d));
      entry_dirs.push_back(d);
      // Snell: sin b = sin a / ior; the exit is 1 unit down, tan b sideways.
      double b = std::asin(std::sin(a) / ior);
      exits.push_back({hit[0] + std::tan(b) * std::cos(phi), -0.5, hit[2] + std::tan(b) * std::sin(phi)});
    }
  for (auto& c : configs) {
    bool dbl = is_double(*c);
    double tol = dbl ? 1e-12 : 1e-5;
    std::vector<RayInput> in;
    for (const auto& r : rays) in.push_back(r.in);
    // The rays; then through the slab: the model's own refracted line, from
    // its own hit point, in its own frame.
    std::vector<RayAnswer> out, first, second;
    with_world(*c, scene, trace_settings(), [&] {
      out = trace(*c, in);
      c->trace(in_frame(*c, entries), first);
      std::vector<RayInput> inner;
      for (const auto& a : first) {
        RayInput r;
        r.a = {double(a.point[0]), double(a.point[1]), double(a.point[2])};
        r.b = {double(a.point[0] + a.refracted[0]), double(a.point[1] + a.refracted[1]),
               double(a.point[2] + a.refracted[2])};
        r.tmax = std::numeric_limits<double>::infinity();
        r.skip = a.face;
        inner.push_back(r);
      }
      c->trace(inner, second);
      const LocalFrame& f = c->frame();
      for (RayAnswer& a : second)
        for (int i = 0; i < 3; ++i) a.point[i] = Real(f.origin[i]) + Real(f.unit) * a.point[i];
    });
    std::size_t nan = 0, tir = 0, missed = 0;
    double worst = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const RayAnswer& a = out[i];
      if (!finite(a)) ++nan;
      if (a.face == kNoFace) {
        ++missed;  // every one of these rays meets a slab
        continue;
      }
      if ((rays[i].kind == 0 || (rays[i].kind == 3 && dbl)) && a.refracts) ++tir;
      if (rays[i].kind == 4 && !a.refracts) ++tir;
      if (rays[i].kind == 1) {
        if (!a.refracts)
          ++tir;
        else
          worst = std::max(worst, distance(a.refracted, rays[i].u));
      }
    }
    double parallel = 0, offset = 0;
    std::size_t lost = 0;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      if (!first[i].refracts || !second[i].refracts) {
        ++lost;
        continue;
      }
      parallel = std::max(parallel, distance(second[i].refracted, entry_dirs[i]));
      offset = std::max(offset, distance(second[i].point, exits[i]));
    }
    CaseRow row = row_of(*c);
    row.values = {double(rays.size() + 2 * entries.size()), double(nan), double(tir), worst, parallel, offset};
    violate(row, nan, "answers with a NaN or Inf");
    violate(row, tir,
            "rays with total internal reflection where there is none, or none "
            "where there is");
    violate(row, missed, "rays missed the slab");
    violate(row, lost, "slab rays that did not pass through");
    if (worst > tol) row.violations.push_back("a refracted direction is " + std::to_string(worst) + " off");
    if (parallel > tol) row.violations.push_back("a slab's exit direction is " + std::to_string(parallel) + " off");
    if (offset > tol) row.violations.push_back("a slab's exit point is " + std::to_string(offset) + " off");
    res.rows.push_back(row);
  }
  return res;
}

// Case 7: long chains of motions in each model's own operator (rotor,
// versor, matrix, outermorphism): M::compose and M::renormalize.
CaseResult motion_chains(Configs& configs, std::size_t steps) {
  CaseResult res{"long chains of motions",
                 "A cycle of 1000 small motions (seed 7: 500 random rotations of up to 0.05 rad about random axes, "
                 "each with a random translation of up to 0.01 per coordinate, then their inverses in reverse order, "
                 "so that every full cycle is exactly the identity) composed " +
                     std::to_string(steps) +
                     " times by the model's M::compose, without and with M::renormalize after each composition. "
                     "The composed motion moves the origin o and the points e_i to p_o and p_i; with c_i = p_i - p_o, "
                     "orthogonality is max |c_i . c_j| (i != j), length max ||c_i| - 1|, position max |p - p_exact| "
                     "(the exact motion is the identity).",
                 {"steps", "orthogonality", "length", "position", "renormalized: orthogonality", "renormalized: length",
                  "renormalized: position"},
                 {"Asserted: no NaN or Inf, and with renormalization orthogonality and length within 16 times the "
                  "float type's epsilon; without it, and the positions, are measured, not asserted: "
                  "they grow with the chain, which is what renormalization is for."},
                 {}};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Motion> cycle;
  for (int i = 0; i < 500; ++i) {
    Motion m = Motion::rotation({u(rng), u(rng), u(rng)}, 0.05 * u(rng));
    m.t = {0.01 * u(rng), 0.01 * u(rng), 0.01 * u(rng)};
    cycle.push_back(m);
  }
  for (int i = 499; i >= 0; --i) {  // the inverses: q conjugated, t' = -R^T t
    Motion inv;
    const Motion& m = cycle[std::size_t(i)];
    inv.q = {m.q[0], -m.q[1], -m.q[2], -m.q[3]};
    Vec3d r = inv.rotate(m.t);
    inv.t = {-r[0], -r[1], -r[2]};
    cycle.push_back(inv);
  }
  const accuracy::Vec3L exact[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  struct Drift {
    double orthogonality = 0, length = 0, position = 0;
    bool finite = true;
  };
  auto drift = [&](const std::array<accuracy::Vec3L, 4>& p) {
    Drift d;
    accuracy::Vec3L c[3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) c[i][k] = p[i + 1][k] - p[0][k];
    auto dot = [](const accuracy::Vec3L& a, const accuracy::Vec3L& b) {
      return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    };
    for (int i = 0; i < 3; ++i) {
      d.length = std::max(d.length, double(std::abs(std::sqrt(dot(c[i], c[i])) - 1)));
      for (int j = 0; j < i; ++j) d.orthogonality = std::max(d.orthogonality, double(std::abs(dot(c[i], c[j]))));
    }
    for (int i = 0; i < 4; ++i) {
      d.finite = d.finite && finite(p[i]);
      Real dx = p[i][0] - exact[i][0], dy = p[i][1] - exact[i][1], dz = p[i][2] - exact[i][2];
      d.position = std::max(d.position, double(std::sqrt(dx * dx + dy * dy + dz * dz)));
    }
    return d;
  };
  for (auto& c : configs) {
    Drift raw = drift(c->chain(cycle, steps, false)), renormalized = drift(c->chain(cycle, steps, true));
    CaseRow row = row_of(*c);
    row.values = {double(steps),       raw.orthogonality,    raw.length, raw.position, renormalized.orthogonality,
                  renormalized.length, renormalized.position};
    if (!raw.finite || !renormalized.finite) row.violations.push_back("a composed motion moved a point to NaN or Inf");
    const double bound = 16 * (c->info().precision == rt::Precision::f32   ? 0x1p-23
                               : c->info().precision == rt::Precision::f64 ? 0x1p-52
                                                                           : 0x1p-63);
    if (renormalized.orthogonality > bound || renormalized.length > bound)
      row.violations.push_back("renormalized, the motion is not rigid: orthogonality " +
                               std::to_string(renormalized.orthogonality) + ", length " +
                               std::to_string(renormalized.length));
    res.rows.push_back(row);
  }
  return res;
}

// Case 8: recursion: two facing mirrors, glass inside glass.
CaseResult deep_recursion(Configs& configs) {
  CaseResult res{
      "deep recursion",
      "Two facing mirrors (reflectivity 1, so no ray falls under "
      "the weight cutoff) seen at a slant, at "
      "depth 10 and 60, and glass spheres nested three deep (ior "
      "1.5, 1.33, 1.5) at depth 20, rendered "
      "at 40x30 and compared with the reference's render; depth "
      "1000 must be refused with the limit "
      "(limits.hpp: 64).",
      {"pixels", "NaN pixels", "mirrors d10 > 2/255", "mirrors d60 > 2/255", "nested > 2/255", "d1000 refused"},
      {"The image columns are counted, not asserted: a slanted ray "
       "bouncing 60 times between mirrors "
       "magnifies its rounding by the bounces; NaN pixels and the "
       "refusal are asserted."},
      {}};
  Mesh a = make_box({3, 3, 0.1}), b = make_box({3, 3, 0.1});
  for (auto& p : a.positions) p = add(p, {0, 0, -2});
  for (auto& p : b.positions) p = add(p, {0, 0, 2});
  LoadedScene mirrors = scene_of({a, b}, {material("mirror", 0, 1, 1)}, {0, 0});
  mirrors.desc.camera.position = {0.3, 0.2, 1.5};
  mirrors.desc.camera.look_at = {0.5, 0.3, -2};
  mirrors.desc.lights[0].position = {0, 2.5, 0};
  mirrors.desc.background = {0.3, 0.3, 0.4};
  LoadedScene nested = scene_of(
      {make_sphere(1, 24, 32), make_sphere(0.7, 24, 32), make_sphere(0.4, 24, 32), grid(4, 6)},
      {material("glass", 0.9, 1.5, 0.05), material("water", 0.9, 1.33, 0.05), material("floor")}, {0, 1, 0, 2});
  for (auto& p : nested.meshes[3].positions) p = add(p, {0, -1.2, 0});
  nested.desc.camera.position = {0.5, 1.5, 4};
  nested.desc.camera.look_at = {0, 0, 0};
  auto render = [](Config& c, const LoadedScene& s, int depth) {
    RenderSettings rs;
    rs.width = 40, rs.height = 30, rs.max_depth = depth;
    Image im;
    with_world(c, s, rs, [&] { c.render(im); });
    return im;
  };
  auto nan_pixels = [](const Image& im) {
    std::size_t n = 0;
    for (float v : im.rgb) n += !std::isfinite(v);
    return n;
  };
  Config& ref = *configs[0];
  Image r10 = render(ref, mirrors, 10), r60 = render(ref, mirrors, 60), rn = render(ref, nested, 20);
  for (auto& c : configs) {
    Image i10 = render(*c, mirrors, 10), i60 = render(*c, mirrors, 60), in = render(*c, nested, 20);
    bool refused = false;
    try {
      render(*c, mirrors, 1000);
    } catch (const std::invalid_argument&) {
      refused = true;
    }
    std::size_t nan = nan_pixels(i10) + nan_pixels(i60) + nan_pixels(in);
    CaseRow row = row_of(*c);
    row.values = {double(3 * 40 * 30),
                  double(nan),
                  double(compare_images(r10, i10).pixels_over_2_of_255),
                  double(compare_images(r60, i60).pixels_over_2_of_255),
                  double(compare_images(rn, in).pixels_over_2_of_255),
                  refused ? 1.0 : 0.0};
    violate(row, nan, "pixels with a NaN or Inf");
    if (!refused) row.violations.push_back("depth 1000 was not refused");
    res.rows.push_back(row);
  }
  return res;
}

std::vector<CaseResult> run_cases(Configs& configs, std::size_t chain_steps) {
  return {grazing_rays(configs),  shared_edges(configs), degenerate_triangles(configs),
          spheres(configs),       refraction(configs),   motion_chains(configs, chain_steps),
          deep_recursion(configs)};
}

}  // namespace rt::stability
