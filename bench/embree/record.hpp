#pragma once
// Recording the rays of a render through the renderer's observer hook
// (core/ray_record.hpp, Renderer::observe). Works for any model whose Line
// exposes its reference point and unit direction as plain fields q and u
// (3dla: rt::LA3D<F>, raytracer/models/la3d.hpp).
#include <cmath>
#include <limits>
#include <stdexcept>

#include "core/ray_record.hpp"
#include "core/render.hpp"
#include "core/scene.hpp"
#include "ray_file.hpp"

namespace rt::embree_bench {

template <class M>
concept PlainLineModel = Model<M> && requires(const typename M::Line& l) {
  { l.q.x } -> std::convertible_to<double>;
  { l.u.x } -> std::convertible_to<double>;
};

struct RecordStats {
  uint64_t by_kind[4] = {0, 0, 0, 0};
  uint64_t hits = 0;
  uint64_t shadow_verdicts_inconsistent = 0;  // any-hit said X, nearest query said not X (should be 0)
};

template <PlainLineModel M>
class Recorder final : public RayObserver<M> {
 public:
  using F = typename M::Scalar;
  Recorder(const World<M>& world, std::vector<RayRecord>& out, RecordStats& stats)
      : world_(world), out_(out), stats_(stats) {}

  void ray(RayKind kind, int depth, const typename M::Line& l, F tmin, F tmax, uint32_t skip, uint32_t face,
           F t) override {
    RayRecord r{};
    r.origin[0] = double(l.q.x), r.origin[1] = double(l.q.y), r.origin[2] = double(l.q.z);
    r.direction[0] = double(l.u.x), r.direction[1] = double(l.u.y), r.direction[2] = double(l.u.z);
    r.tmin = double(tmin);
    r.tmax = double(tmax);
    r.kind = uint8_t(kind);
    r.depth = uint8_t(depth);
    set(r.skip_mesh, r.skip_tri, skip);
    if (kind == RayKind::Shadow) {
      // The renderer asked "any hit?"; the record holds the nearest one, by the
      // same traversal, bounded to the same interval.
      TriangleHit<M> hit;
      uint32_t nearest = kNoFace;
      bool found = world_.nearest(l, tmin, tmax, skip, hit, nearest);
      if (found != (face != kNoFace)) ++stats_.shadow_verdicts_inconsistent;
      face = found ? nearest : kNoFace;
      t = found ? hit.t : std::numeric_limits<F>::infinity();
    }
    set(r.mesh, r.tri, face);
    r.t = face == kNoFace ? std::numeric_limits<double>::infinity() : double(t);
    ++stats_.by_kind[int(kind)];
    if (face != kNoFace) ++stats_.hits;
    out_.push_back(r);
  }

 private:
  static void set(int32_t& mesh, int32_t& tri, uint32_t packed) {
    if (packed == kNoFace) {
      mesh = tri = -1;
    } else {
      mesh = int32_t(face_mesh(packed));
      tri = int32_t(face_index(packed));
    }
  }
  const World<M>& world_;
  std::vector<RayRecord>& out_;
  RecordStats& stats_;
};

// Every ray of the render of `scene` at its own size and depth, traced on the
// calling thread.
template <PlainLineModel M>
RayFile record_rays(const LoadedScene& scene, const std::string& name, RecordStats* stats_out = nullptr) {
  RenderSettings rs;
  rs.width = scene.desc.width;
  rs.height = scene.desc.height;
  rs.max_depth = scene.desc.max_depth;
  Renderer<M> renderer(scene, rs);
  RayFile f;
  f.scene = name;
  f.width = uint32_t(rs.width);
  f.height = uint32_t(rs.height);
  RecordStats stats;
  Recorder<M> rec(renderer.world(), f.rays, stats);
  RayCounts c = renderer.observe(rec);
  if (c.total() != f.rays.size()) throw std::logic_error("record_rays: ray count differs from the renderer's");
  if (stats_out) *stats_out = stats;
  return f;
}

}  // namespace rt::embree_bench
