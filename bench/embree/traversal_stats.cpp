#include "traversal_stats.hpp"

#include "core/world.hpp"
#include "models/la3d.hpp"
#include "replay.hpp"

namespace rt::embree_bench {

namespace {

// The counters of the one replay in flight (traversal_stats is not reentrant).
struct Counters {
  uint64_t spheres = 0, crossings = 0, triangles = 0;
  const void* mesh_lo[256] = {};
  const void* mesh_hi[256] = {};
  uint64_t by_mesh[256] = {};
  std::size_t meshes = 0;
};
Counters* g_counters = nullptr;

// LA3D<double> with counted intersections (all else inherited).
struct CountingLA3D : LA3D<double> {
  using B = LA3D<double>;
  // Every triangle of a visited leaf through intersect, so that each is
  // counted (LA3D's four-at-a-time filter would hide those it drops).
  static void triangle_form(const Triangle&) = delete;
  static Crossing<double> cross(const Line& l, const Plane& p) {
    ++g_counters->crossings;
    return B::cross(l, p);
  }
  static Crossing<double> cross(const AxisLine<double>& a, int axis, double delta) {
    ++g_counters->crossings;
    return B::cross(a, axis, delta);
  }
  static bool intersect(const Line& l, const Triangle& tri, double tmin, double tmax, TriangleHit<CountingLA3D>& hit) {
    Counters& c = *g_counters;
    ++c.triangles;
    for (std::size_t k = 0; k < c.meshes; ++k)
      if (static_cast<const void*>(&tri) >= c.mesh_lo[k] && static_cast<const void*>(&tri) < c.mesh_hi[k])
        ++c.by_mesh[k];
    TriangleHit<B> h;
    if (!B::intersect(l, tri, tmin, tmax, h)) return false;
    hit.t = h.t, hit.b1 = h.b1, hit.b2 = h.b2, hit.point = h.point;
    return true;
  }
  static bool intersect(const Line& l, const Sphere& s, double& t0, double& t1) {
    ++g_counters->spheres;
    return B::intersect(l, s, t0, t1);
  }
};
static_assert(Model<CountingLA3D>);

}  // namespace

TraversalStats traversal_stats(const LoadedScene& scene, const std::vector<RayRecord>& rays) {
  using M = CountingLA3D;
  Counters c;
  g_counters = &c;
  World<M> world(scene);
  c.meshes = std::min<std::size_t>(world.meshes.size(), 256);
  for (std::size_t k = 0; k < c.meshes; ++k) {
    c.mesh_lo[k] = world.meshes[k].tris.data();
    c.mesh_hi[k] = world.meshes[k].tris.data() + world.meshes[k].tris.size();
  }
  TraversalStats s;
  for (const RayRecord& r : rays) {
    uint64_t s0 = c.spheres, n0 = c.crossings, t0 = c.triangles;
    M::Line line =
        M::line(M::point(r.origin[0], r.origin[1], r.origin[2]),
                M::point(r.origin[0] + r.direction[0], r.origin[1] + r.direction[1], r.origin[2] + r.direction[2]));
    TriangleHit<M> hit;
    uint32_t face;
    world.nearest(line, r.tmin, r.tmax,
                  r.skip_mesh < 0 ? kNoFace : pack_face(uint32_t(r.skip_mesh), uint32_t(r.skip_tri)), hit, face);
    TraversalStats::Counts& k = s.by_kind[r.kind & 3];
    ++k.rays;
    k.spheres += c.spheres - s0;
    k.crossings += c.crossings - n0;
    k.triangles += c.triangles - t0;
  }
  s.all = {rays.size(), c.spheres, c.crossings, c.triangles};
  for (std::size_t k = 0; k < c.meshes; ++k) {
    s.triangles_by_mesh.push_back(c.by_mesh[k]);
    s.mesh_names.push_back(scene.desc.objects[k].name);
    s.mesh_triangles.push_back(world.meshes[k].tris.size());
    s.mesh_nodes.push_back(world.meshes[k].bsp.node_count());
  }
  g_counters = nullptr;
  return s;
}

}  // namespace rt::embree_bench
