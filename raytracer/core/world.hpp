#pragma once
// The scene in a model: every mesh's triangles, shading normals and bump
// gradients moved to world space by the model's own transformation, one BSP
// tree and one bounding sphere per mesh, the lights as model points, and the
// camera as a model transformation. Nearest-hit and shadow queries over all
// meshes (bounding sphere first, then the mesh's tree). All of it in the
// scene's local frame (core/scene.hpp, LocalFrame), unless built without.
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "assets/error.hpp"
#include "core/bsp.hpp"
#include "core/features.hpp"
#include "core/model.hpp"
#include "core/scene.hpp"

namespace rt {

// A face of a mesh, packed: mesh index in the top 8 bits, face in the low 24.
constexpr uint32_t kNoFace = 0xffffffffu;
inline uint32_t pack_face(uint32_t mesh, uint32_t face) { return (mesh << 24) | face; }
inline uint32_t face_mesh(uint32_t packed) { return packed >> 24; }
inline uint32_t face_index(uint32_t packed) { return packed & 0xffffffu; }

// The constructor and the queries are defined below the struct, not inline,
// so that each configuration's World compiles once (see Renderer, core/render.hpp).
template <Model M>
struct World {
  using F = typename M::Scalar;
  using Point = typename M::Point;
  using Direction = typename M::Direction;
  using Line = typename M::Line;

  struct MeshData {
    std::vector<typename M::Triangle> tris;
    std::vector<Direction> normals;         // 3 per triangle: corner shading normals
    std::vector<Direction> grad_u, grad_v;  // per triangle: world gradients of u and v (bump maps only)
    std::vector<std::array<Vec2d, 3>> uvs;  // per triangle corners
    typename M::Sphere bound;
    Bsp<M> bsp;
    int material = 0;
  };

  std::vector<MeshData> meshes;
  std::vector<Point> lights;
  typename M::Transform camera;
  LocalFrame frame;   // the model's coordinates are frame.point(world coordinates)
  double radius = 1;  // of the whole scene, in the frame, for epsilons
  std::size_t triangles = 0;

  // `local_frame` false: the model computes in the scene's own coordinates
  // (stability --world-frame measures each model's own digits so).
  // build_threads: the trees' build's (core/bsp_build.hpp; the same trees on any number).
  explicit World(const LoadedScene& scene, bool local_frame = true, int build_threads = 1);

  // Nearest hit over all meshes with tmin < t; `skip` is a packed face to ignore.
  bool nearest(const Line& line, F tmin, uint32_t skip, TriangleHit<M>& hit, uint32_t& packed) const {
    return nearest(line, tmin, std::numeric_limits<F>::infinity(), skip, hit, packed);
  }
  // The same, bounded: the nearest hit with tmin < t < tmax. Hits within
  // tmin of each other are one surface, in one mesh or across meshes: the
  // lower packed face wins (Bsp::nearest, replaces()).
  bool nearest(const Line& line, F tmin, F tmax, uint32_t skip, TriangleHit<M>& hit, uint32_t& packed) const;

  // Any hit with tmin < t < tmax; the face found goes to `packed`.
  bool occluded(const Line& line, F tmin, F tmax, uint32_t skip, uint32_t& packed) const;

  std::size_t bsp_bytes() const {
    std::size_t n = 0;
    for (const auto& m : meshes) n += m.bsp.memory_bytes();
    return n;
  }

  // The scene in the model's representation, from the sizes of its types:
  // what differs between models (the paper's memory column). The texture
  // coordinates and the scene description, the same in every model, are left out.
  struct Bytes {
    std::size_t triangles = 0;  // M::Triangle: whatever the model keeps per face (planes, edges, ...)
    std::size_t normals = 0;    // shading normals and bump gradients, M::Direction
    std::size_t spheres = 0;    // the bounding spheres, M::Sphere
    std::size_t lights = 0;     // M::Point per light, and the camera's M::Transform
    std::size_t tree = 0;       // the BSP trees
    std::size_t total() const { return triangles + normals + spheres + lights + tree; }
  };
  Bytes scene_bytes() const {
    Bytes b;
    for (const auto& m : meshes) {
      b.triangles += m.tris.size() * sizeof(typename M::Triangle);
      b.normals += (m.normals.size() + m.grad_u.size() + m.grad_v.size()) * sizeof(Direction);
      b.spheres += sizeof(typename M::Sphere);
      b.tree += m.bsp.memory_bytes();
    }
    b.lights = lights.size() * sizeof(Point) + sizeof(typename M::Transform);
    return b;
  }
};

template <Model M>
World<M>::World(const LoadedScene& scene, bool local_frame, int build_threads) {
  if (local_frame) frame = rt::local_frame(scene);
  const double unit = frame.unit;
  const SceneDesc& d = scene.desc;
  if (scene.meshes.size() > 255) throw InputError(d.file + ": more than 255 objects");
  Box3 all;
  meshes.resize(scene.meshes.size());
  for (std::size_t k = 0; k < scene.meshes.size(); ++k) {
    const Mesh& mesh = scene.meshes[k];
    const ObjectDesc& obj = d.objects[k];
    if (mesh.triangles.size() >= (1u << 24)) throw InputError(obj.where + ": more than 2^24 triangles");
    MeshData& md = meshes[k];
    md.material = obj.material;
    bool bump = built(Feature::Bump) && scene.bumps[obj.material] != nullptr;
    typename M::Transform T = M::transform(frame.motion(obj.motion));
    // The first of the paper's computations: vertices moved by the model.
    std::vector<Point> world(mesh.positions.size());
    for (std::size_t i = 0; i < world.size(); ++i) {
      const Vec3d& p = mesh.positions[i];
      world[i] = M::apply(T, M::point(F(p[0] / unit), F(p[1] / unit), F(p[2] / unit)));
    }
    std::vector<Direction> vnormals(mesh.normals.size());
    for (std::size_t i = 0; i < vnormals.size(); ++i) {
      const Vec3d& n = mesh.normals[i];
      vnormals[i] = M::rotate(T, M::direction(F(n[0]), F(n[1]), F(n[2])));
    }
    std::vector<std::array<std::array<double, 3>, 3>> corners;
    std::size_t nt = mesh.triangles.size();
    corners.reserve(nt);
    md.tris.reserve(nt);
    md.normals.reserve(3 * nt);
    md.uvs.reserve(nt);
    for (const auto& t : mesh.triangles) {
      md.tris.push_back(M::triangle(world[t[0]], world[t[1]], world[t[2]]));
      std::array<std::array<double, 3>, 3> c{M::coordinates(world[t[0]]), M::coordinates(world[t[1]]),
                                             M::coordinates(world[t[2]])};
      corners.push_back(c);
      for (const auto& p : c) all.add(p);
      // Shading normals: the mesh's, or the face's when it has none.
      const Vec3d &p0 = mesh.positions[t[0]], &p1 = mesh.positions[t[1]], &p2 = mesh.positions[t[2]];
      Vec3d e1{p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]}, e2{p2[0] - p0[0], p2[1] - p0[1], p2[2] - p0[2]};
      Vec3d N{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
      for (int j = 0; j < 3; ++j) {
        if (vnormals.size() == mesh.positions.size())
          md.normals.push_back(vnormals[t[j]]);
        else
          md.normals.push_back(M::rotate(T, M::direction(F(N[0]), F(N[1]), F(N[2]))));
      }
      std::array<Vec2d, 3> uv{};
      if (mesh.uvs.size() == mesh.positions.size()) uv = {mesh.uvs[t[0]], mesh.uvs[t[1]], mesh.uvs[t[2]]};
      md.uvs.push_back(uv);
      if (bump) {
        // Gradients of u and v over the face (object space, then rotated by
        // the model): grad f = (f1 - f0) m1 + (f2 - f0) m2 with
        // m1 = (e2 x N) / |N|^2 and m2 = (N x e1) / |N|^2, times the
        // frame's unit (a gradient is per length).
        double N2 = (N[0] * N[0] + N[1] * N[1] + N[2] * N[2]) / unit;
        Vec3d m1{0, 0, 0}, m2{0, 0, 0};
        if (N2 > 0) {
          m1 = {(e2[1] * N[2] - e2[2] * N[1]) / N2, (e2[2] * N[0] - e2[0] * N[2]) / N2,
                (e2[0] * N[1] - e2[1] * N[0]) / N2};
          m2 = {(N[1] * e1[2] - N[2] * e1[1]) / N2, (N[2] * e1[0] - N[0] * e1[2]) / N2,
                (N[0] * e1[1] - N[1] * e1[0]) / N2};
        }
        double du1 = uv[1][0] - uv[0][0], du2 = uv[2][0] - uv[0][0];
        double dv1 = uv[1][1] - uv[0][1], dv2 = uv[2][1] - uv[0][1];
        auto g = [&](double a, double b) {
          return M::rotate(T,
                           M::direction(F(a * m1[0] + b * m2[0]), F(a * m1[1] + b * m2[1]), F(a * m1[2] + b * m2[2])));
        };
        md.grad_u.push_back(g(du1, du2));
        md.grad_v.push_back(g(dv1, dv2));
      }
    }
    // Bounding sphere around the mesh's box centre (plain numbers in, model sphere out).
    Box3 b;
    for (const auto& c : corners)
      for (const auto& p : c) b.add(p);
    std::array<double, 3> centre{(b.lo[0] + b.hi[0]) / 2, (b.lo[1] + b.hi[1]) / 2, (b.lo[2] + b.hi[2]) / 2};
    double r2 = 0;
    for (const auto& c : corners)
      for (const auto& p : c)
        r2 = std::max(r2, (p[0] - centre[0]) * (p[0] - centre[0]) + (p[1] - centre[1]) * (p[1] - centre[1]) +
                              (p[2] - centre[2]) * (p[2] - centre[2]));
    // Room for the model's rounding of the centre and radius, relative to both.
    double r = std::sqrt(r2);
    r = r * (1 + 1e-5) + 1e-6 * (std::abs(centre[0]) + std::abs(centre[1]) + std::abs(centre[2]));
    md.bound = M::sphere(M::point(F(centre[0]), F(centre[1]), F(centre[2])), F(r));
    md.bsp.build(corners, md.tris.data(), {}, build_threads);
    triangles += nt;
  }
  for (const LightDesc& l : d.lights) {
    Vec3d p = frame.point(l.position);
    lights.push_back(M::point(F(p[0]), F(p[1]), F(p[2])));
  }
  // Camera: a right-handed frame (right, up, back) at the eye, as a model transformation.
  const auto [right, up, back] = camera_frame(d.camera);
  std::array<std::array<double, 3>, 3> R{
      {{right[0], up[0], back[0]}, {right[1], up[1], back[1]}, {right[2], up[2], back[2]}}};
  camera = M::transform(Motion::from_matrix(R, frame.point(d.camera.position)));
  // Relative to the scene only: an absolute floor would stop tolerances
  // from scaling with a tiny scene. A scene of one point gets 1.
  double dx = all.hi[0] - all.lo[0], dy = all.hi[1] - all.lo[1], dz = all.hi[2] - all.lo[2];
  radius = 0.5 * std::sqrt(dx * dx + dy * dy + dz * dz);
  if (!(radius > 0 && std::isfinite(radius))) radius = 1;
}

template <Model M>
bool World<M>::nearest(const Line& line, F tmin, F tmax, uint32_t skip, TriangleHit<M>& hit, uint32_t& packed) const {
  hit.t = tmax;
  bool found = false;
  // The meshes whose bounding sphere the line enters within (tmin, tmax),
  // in the order it enters them, so that a near hit cuts the later ones.
  struct Entered {
    F t0, t1;
    uint32_t k;
  };
  Entered order[256];
  std::size_t n = 0;
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    F t0, t1;
    if (!M::intersect(line, meshes[k].bound, t0, t1)) continue;  // the bounding sphere test
    if (!(t1 > tmin && t0 < tmax)) continue;
    std::size_t i = n++;
    for (; i > 0 && order[i - 1].t0 > t0; --i) order[i] = order[i - 1];
    order[i] = {t0, t1, uint32_t(k)};
  }
  if (n == 0) return false;
  const AxisLine<F> axes = M::axis_line(line);  // the traversal form, once per line
  TriangleHit<M> h;
  for (std::size_t i = 0; i < n && order[i].t0 < reach(found, hit.t, tmin); ++i) {
    uint32_t k = order[i].k;
    const MeshData& md = meshes[k];
    uint32_t skip_face = face_mesh(skip) == k ? face_index(skip) : kNoFace;
    uint32_t f = kNoFace;
    h.t = reach(found, hit.t, tmin);
    if (!md.bsp.nearest(line, axes, md.tris.data(), tmin, order[i].t0, order[i].t1, skip_face, h, f)) continue;
    if (found && !replaces(h.t, pack_face(k, f), hit.t, packed, tmin)) continue;
    hit = h;
    packed = pack_face(k, f);
    found = true;
  }
  return found;
}

template <Model M>
bool World<M>::occluded(const Line& line, F tmin, F tmax, uint32_t skip, uint32_t& packed) const {
  const AxisLine<F> axes = M::axis_line(line);
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const MeshData& md = meshes[k];
    F t0, t1;
    if (!M::intersect(line, md.bound, t0, t1)) continue;
    if (!(t1 > tmin && t0 < tmax)) continue;
    uint32_t skip_face = face_mesh(skip) == k ? face_index(skip) : kNoFace;
    uint32_t f;
    if (md.bsp.any(line, axes, md.tris.data(), tmin, tmax, t0, t1, skip_face, f)) {
      packed = pack_face(uint32_t(k), f);
      return true;
    }
  }
  return false;
}

}  // namespace rt
