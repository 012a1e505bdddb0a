#pragma once
// One BSP (kd) tree per mesh, built once per model by core/bsp_build.hpp from
// the model's points in plain numbers (Model::coordinates), and traversed
// here in the model: every splitting plane is axis-aligned, x_axis = split,
// and every traversal predicate is a model computation: the crossing with a
// split plane by the model's traversal form of the line (Model::axis_line
// once per line, Model::cross(form, axis, split) per node), the triangles by
// Model::intersect, behind the four-at-a-time filter of core/lanes.hpp where
// the model has triangle forms. Only the loop is shared.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>
#include <vector>

#include "core/bsp_build.hpp"
#include "core/lanes.hpp"
#include "core/model.hpp"

namespace rt {

// Whether a hit at t on face f replaces the nearest so far (at best_t, on
// best_face): it is nearer by more than `tie`, or within `tie` of it (one
// surface) on a lower face. Faces are a tree's indices or the world's
// packed ones.
template <class F>
constexpr bool replaces(F t, uint32_t f, F best_t, uint32_t best_face, F tie) {
  return t < best_t - tie || f < best_face;
}
// How far a hit may lie: the bound t, and once a hit is found (at t), past
// it by the tie tolerance.
template <class F>
constexpr F reach(bool found, F t, F tie) {
  return found ? t + tie : t;
}

template <Model M>
class Bsp {
 public:
  using F = typename M::Scalar;
  using Line = typename M::Line;
  using Triangle = typename M::Triangle;

  using Node = BspNode<F>;

  Bsp() = default;

  // corners: the triangles' vertices' plain coordinates; tris: the same
  // triangles in the model (their forms go into the leaves of a LaneModel);
  // threads: the build's (the same tree on any number).
  void build(const std::vector<TriangleCorners>& corners, const Triangle* tris, BspParams params = {},
             int threads = 1) {
    BspTree<F> tree = build_bsp<F>(corners, params, threads);
    bounds_ = tree.bounds;
    nodes_ = std::move(tree.nodes);
    indices_ = std::move(tree.indices);
    packs_.clear();
    float_packs_.clear();
    if constexpr (LaneModel<M>) {
      // The leaves' triangles' forms in the leaves' order, four to a pack
      // with their faces (a leaf's `a` is its first pack; the last pack's
      // unused lanes repeat its first), so that a leaf reads its forms as
      // they lie, with no index to follow: in float for a double model's
      // large mesh (docs/raytracer.md, the tree). Every leaf of more than one
      // triangle is in the packs, and the index list is left empty.
      const bool in_float = std::is_same_v<F, double> && corners.size() >= params.float_forms_from;
      std::size_t packs = 0;
      for (const Node& nd : nodes_)
        if (nd.leaf() && nd.count() > 1) packs += (nd.count() + 3) / 4;
      in_float ? float_packs_.reserve(packs) : packs_.reserve(packs);
      for (Node& nd : nodes_) {
        if (!nd.leaf() || nd.count() <= 1) continue;
        const uint32_t from = nd.a, n = nd.count();
        nd.a = uint32_t(in_float ? float_packs_.size() : packs_.size());
        for (uint32_t i = 0; i < n; i += 4) {
          const int used = int(std::min<uint32_t>(4, n - i));
          const uint32_t* faces = &indices_[from + i];
          TriangleForm<F> unit[4];
          TriangleForm<float> rounded[4];
          const TriangleForm<F>* four[4];
          const TriangleForm<float>* four_f[4];
          for (int j = 0; j < used; ++j) {
            unit[j] = unit_form(M::triangle_form(tris[faces[j]]));
            if (in_float) rounded[j] = form_cast<float>(unit[j]);
            four[j] = &unit[j], four_f[j] = &rounded[j];
          }
          if (in_float)
            float_packs_.push_back(pack_forms(four_f, faces, used));
          else
            packs_.push_back(pack_forms(four, faces, used));
        }
      }
      indices_.clear();
    }
    nodes_.shrink_to_fit();
    indices_.shrink_to_fit();
    packs_.shrink_to_fit();
    float_packs_.shrink_to_fit();
    // The box the traversal clips each line to, in the model's float type:
    // widened by 1e-4 of its diagonal, so that the rounding of the box to F
    // and of the crossings never clips a hit off (a relative margin: the tree
    // behaves alike at every scale). No clipping for a box of one point.
    const std::size_t n = corners.size();
    double dx = bounds_.hi[0] - bounds_.lo[0], dy = bounds_.hi[1] - bounds_.lo[1], dz = bounds_.hi[2] - bounds_.lo[2];
    double margin = 1e-4 * std::sqrt(dx * dx + dy * dy + dz * dz);
    const F inf = std::numeric_limits<F>::infinity();
    const bool clip = n > 0 && margin > 0 && std::isfinite(margin);
    extent_ = 0;
    for (int k = 0; k < 3; ++k) {
      box_lo_[k] = clip ? F(bounds_.lo[k] - margin) : -inf;
      box_hi_[k] = clip ? F(bounds_.hi[k] + margin) : inf;
      if (n > 0) extent_ = std::max({extent_, F(std::abs(bounds_.lo[k])), F(std::abs(bounds_.hi[k]))});
    }
  }

  const Box3& bounds() const { return bounds_; }
  std::size_t node_count() const { return nodes_.size(); }
  std::size_t memory_bytes() const {
    return nodes_.capacity() * sizeof(Node) + indices_.capacity() * sizeof(uint32_t) +
           packs_.capacity() * sizeof(FormPack<F>) + float_packs_.capacity() * sizeof(FormPack<float>);
  }

  // Nearest hit along `line` with tmin < t < best.t (best.t is the incoming
  // upper bound and, on return, the nearest hit's t). Triangles `skip` is
  // ignored (the face a secondary ray leaves from). Hits within tmin of each
  // other are one surface (coincident faces, as real meshes have): of those
  // the lower face wins, so that every model takes the same face whatever
  // its rounding. The traversal starts
  // with the parameter interval [t0, t1] of the mesh's bounding sphere;
  // `axes` is M::axis_line(line) (computed once per line by the caller).
  bool nearest(const Line& line, const AxisLine<F>& axes, const Triangle* tris, F tmin, F t0, F t1, uint32_t skip,
               TriangleHit<M>& best, uint32_t& face) const {
    return traverse<false>(line, axes, tris, tmin, t0, t1, skip, best, face);
  }
  bool nearest(const Line& line, const Triangle* tris, F tmin, F t0, F t1, uint32_t skip, TriangleHit<M>& best,
               uint32_t& face) const {
    return nearest(line, M::axis_line(line), tris, tmin, t0, t1, skip, best, face);
  }
  // Whether any triangle is hit with tmin < t < tmax.
  bool any(const Line& line, const AxisLine<F>& axes, const Triangle* tris, F tmin, F tmax, F t0, F t1, uint32_t skip,
           uint32_t& face) const {
    TriangleHit<M> h;
    h.t = tmax;
    return traverse<true>(line, axes, tris, tmin, t0, t1, skip, h, face);
  }
  bool any(const Line& line, const Triangle* tris, F tmin, F tmax, F t0, F t1, uint32_t skip, uint32_t& face) const {
    return any(line, M::axis_line(line), tris, tmin, tmax, t0, t1, skip, face);
  }

 private:
  template <bool AnyHit>
  bool traverse(const Line& line, const AxisLine<F>& axes, const Triangle* tris, F tmin, F t0, F t1, uint32_t skip,
                TriangleHit<M>& best, uint32_t& face) const {
    struct Todo {
      uint32_t node;
      F lo, hi;
    };
    Todo stack[kStackSize];
    int top = 0;
    F lo = std::max(tmin, t0), hi = std::min(best.t, t1);
    // Clipped to the tree's box: the line's crossings with its six axis
    // planes, by the model. A NaN crossing (the line in a face's plane) or
    // an infinite one (parallel) leaves that axis unclipped or empty.
    for (int k = 0; k < 3; ++k) {
      F ta = M::cross(axes, k, box_lo_[k]).t, tb = M::cross(axes, k, box_hi_[k]).t;
      if (ta != ta || tb != tb) continue;
      lo = std::max(lo, std::min(ta, tb));
      hi = std::min(hi, std::max(ta, tb));
    }
    if (!(lo <= hi) || nodes_.empty()) return false;
    bool found = false;
    uint32_t node = 0;
    TriangleHit<M> h;
    // The filter in F, or in float over float_packs_.
    const bool in_float = !float_packs_.empty();
    AxisLine<float> axes_f{};
    if (in_float) axes_f = axis_cast<float>(axes);
    LaneWindow<F> window{};
    LaneWindow<float> window_f{};
    auto open_window = [&](F t) {
      if (in_float)
        window_f = lane_window(axes_f, float(extent_), float(tmin), float(t));
      else
        window = lane_window(axes, extent_, tmin, t);
    };
    if constexpr (LaneModel<M>) open_window(best.t);
    for (;;) {
      const Node& nd = nodes_[node];
      if (!nd.leaf()) {
        // One crossing, three outcomes: inside (lo, hi) the far child is
        // pushed and the near one taken; before lo only the far child; after
        // hi, parallel or in the plane (NaN) only the near one. The far
        // child's entry is written every time and kept only in the first
        // case, so that the outcome is a selection rather than nested
        // branches (measured: 8% more rays/s). Fully branch-free selection by
        // masks measured 5% slower than this. The far child is fetched into
        // the cache meanwhile, for when it is popped (docs/raytracer.md, the tree).
        Crossing<F> c = M::cross(axes, int(nd.b & 3), nd.split);
        uint32_t below = node + 1, above = nd.above();
        uint32_t first = c.positive_first ? above : below, second = c.positive_first ? below : above;
        bool split = c.t > lo && c.t < hi;
        __builtin_prefetch(&nodes_[second]);
        stack[top] = {second, c.t, hi};
        top += split;
        node = c.t <= lo ? second : first;
        hi = split ? c.t : hi;
        continue;
      }
      uint32_t cnt = nd.count();
      if (LaneModel<M> && cnt > 1) {
        // Four triangles at a time through the filter; the model's own test
        // decides on each triangle the filter keeps.
        for (uint32_t i = 0; i < cnt; i += 4) {
          int n = int(std::min<uint32_t>(4, cnt - i));
          const uint32_t pack = nd.a + i / 4;
          unsigned keep = in_float ? candidate_lanes<true>(axes_f, float_packs_[pack], n, window_f)
                                   : candidate_lanes(axes, packs_[pack], n, window);
          const uint32_t* faces = in_float ? float_packs_[pack].face : packs_[pack].face;
          for (; keep; keep &= keep - 1) {
            uint32_t f = faces[std::countr_zero(keep)];
            if (f == skip || !M::intersect(line, tris[f], tmin, reach(found, best.t, tmin), h)) continue;
            if (!AnyHit && found && !replaces(h.t, f, best.t, face, tmin)) continue;
            best = h;
            face = f;
            found = true;
            if constexpr (AnyHit) return true;
            open_window(best.t + tmin);
          }
        }
      } else {
        // (An empty leaf's `a` indexes nothing.)
        const uint32_t* ids = cnt <= 1 ? &nd.a : indices_.data() + nd.a;
        for (uint32_t i = 0; i < cnt; ++i) {
          uint32_t f = ids[i];
          if (f == skip) continue;
          if (M::intersect(line, tris[f], tmin, reach(found, best.t, tmin), h)) {
            if (!AnyHit && found && !replaces(h.t, f, best.t, face, tmin)) continue;
            best = h;
            face = f;
            found = true;
            if constexpr (AnyHit) return true;
          }
        }
      }
      do {  // the next interval, skipping those that begin beyond the nearest hit so far
        if (top == 0) return found;
        --top;
        node = stack[top].node;
        lo = stack[top].lo;
        hi = stack[top].hi;
      } while (best.t + tmin < lo);
    }
    return found;
  }

  static constexpr int kStackSize = kBspStackSize;
  Box3 bounds_;
  F box_lo_[3] = {}, box_hi_[3] = {};  // bounds_, widened (build)
  F extent_ = 0;                       // the largest magnitude of a coordinate in bounds_
  std::vector<Node> nodes_;
  std::vector<uint32_t> indices_;             // the leaves' triangles (empty for a LaneModel: in the packs)
  std::vector<FormPack<F>> packs_;            // LaneModel: the leaves' unit forms, four to a pack
  std::vector<FormPack<float>> float_packs_;  // or those rounded to float (a double model's large mesh)
};

}  // namespace rt
