#pragma once
// One BSP (kd) tree per mesh, built once per model with the surface-area
// heuristic (pbrt-style sweep over the triangles' bounding boxes clipped to
// the cell; deterministic:
// ties broken by position, edge kind and triangle index). The bounding boxes
// come from the model's points in plain numbers (Model::coordinates); every
// splitting plane is axis-aligned, x_axis = split, and every traversal
// predicate is a model computation: the crossing with a split plane by the
// model's traversal form of the line (Model::axis_line once per line,
// Model::cross(form, axis, split) per node), the triangles by
// Model::intersect, behind the four-at-a-time filter of core/lanes.hpp where
// the model has triangle forms. Only the loop is shared.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/lanes.hpp"
#include "core/model.hpp"

namespace rt {

struct Box3 {
  std::array<double, 3> lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::infinity()};
  std::array<double, 3> hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()};
  void add(const std::array<double, 3>& p) {
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
  }
  double area() const {
    double d[3];
    for (int i = 0; i < 3; ++i) d[i] = std::max(0.0, hi[i] - lo[i]);
    return 2 * (d[0] * d[1] + d[1] * d[2] + d[2] * d[0]);
  }
  int longest() const {
    double d0 = hi[0] - lo[0], d1 = hi[1] - lo[1], d2 = hi[2] - lo[2];
    return d0 >= d1 && d0 >= d2 ? 0 : (d1 >= d2 ? 1 : 2);
  }
};

struct BspParams {
  // Measured on the paper scene's recorded rays (embree_compare, 2026-12-22),
  // Mrays/s of 3dla double / 4dga generic double / 5dga specialized double,
  // with the leaves' four-at-a-time filter (core/lanes.hpp):
  //   empty_bonus 0.1, max_leaf 12: 3.80 / 1.24 / 3.69
  //   empty_bonus 0.1, max_leaf 16: 3.99 / 1.19 / 3.67
  //   empty_bonus 0.1, max_leaf 20: 4.09 / 1.16 / 3.93
  //   empty_bonus 0.1, max_leaf 24: 4.22 / 1.13 / 3.96 (kept)
  //   empty_bonus 0.1, max_leaf 32: 3.96 / 1.02 / 3.82
  //   empty_bonus 0.3, max_leaf 24: 3.88 / 1.13 / 3.66
  // (before the filter, max_leaf 16 was best for 3dla, and empty_bonus 0.1
  // against pbrt's 0.5 gave 3.46 against 3.20). Larger leaves trade
  // crossings for triangle tests, which suits the filtered leaves and costs
  // the generic models, whose triangle test is dearer; one tree serves every
  // model, so that all do the same work.
  double traversal_cost = 1, intersect_cost = 80, empty_bonus = 0.1;
  int max_leaf = 24;   // nodes with at most this many triangles become leaves
  int max_depth = -1;  // -1: 8 + 1.3 log2(n)
};

template <Model M>
class Bsp {
 public:
  using F = typename M::Scalar;
  using Line = typename M::Line;
  using Triangle = typename M::Triangle;

  // Depth-first order: the below child of an interior node follows it. The
  // split plane's offset is stored in the model's float type, and the tree
  // is built around that value (build_node), so that the plane the
  // traversal crosses is the plane the triangles were sorted by.
  struct Node {
    F split = 0;     // interior: the split plane x_axis = split
    uint32_t a = 0;  // leaf: offset into indices, or into lanes (LaneModel), or the triangle when count == 1
    uint32_t b = 0;  // (above child << 2) | axis for interior nodes; (count << 2) | 3 for leaves
    bool leaf() const { return (b & 3) == 3; }
    uint32_t count() const { return b >> 2; }
    uint32_t above() const { return b >> 2; }
  };

  Bsp() = default;

  // corners: the triangles' vertices' plain coordinates; tris: the same
  // triangles in the model (their forms go into the leaves of a LaneModel).
  void build(const std::vector<std::array<std::array<double, 3>, 3>>& corners, const Triangle* tris,
             BspParams params = {}) {
    nodes_.clear();
    indices_.clear();
    lanes_.clear();
    if constexpr (LaneModel<M>) {
      forms_.resize(corners.size());
      for (std::size_t i = 0; i < corners.size(); ++i) forms_[i] = M::triangle_form(tris[i]);
    }
    std::size_t n = corners.size();
    params_ = params;
    corners_ = &corners;
    std::vector<Prim> prims(n);
    bounds_ = Box3{};
    for (std::size_t i = 0; i < n; ++i) {
      prims[i].id = uint32_t(i);
      for (const auto& c : corners[i]) prims[i].box.add(c), bounds_.add(c);
    }
    int depth = params.max_depth >= 0 ? params.max_depth : int(std::lround(8 + 1.3 * std::log2(std::max<std::size_t>(n, 1))));
    depth = std::min(depth, kStackSize - 1);  // the traversal's stack holds one entry per level
    for (auto& e : edges_) e.resize(2 * n);
    build_node(bounds_, prims, depth, 0);
    // The box the traversal clips each line to, in the model's float type:
    // widened by 1e-4 of its diagonal, so that the rounding of the box to F
    // and of the crossings never clips a hit off (a relative margin: the tree
    // behaves alike at every scale). No clipping for a box of one point.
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
    for (auto& e : edges_) e = {};
    std::vector<TriangleForm<F>>().swap(forms_);
    corners_ = nullptr;
  }

  const Box3& bounds() const { return bounds_; }
  std::size_t node_count() const { return nodes_.size(); }
  std::size_t memory_bytes() const {
    return nodes_.capacity() * sizeof(Node) + indices_.capacity() * sizeof(uint32_t) +
           lanes_.capacity() * sizeof(TriangleLanes<F>);
  }

  // Nearest hit along `line` with tmin < t < best.t (best.t is the incoming
  // upper bound and, on return, the nearest hit's t). Triangles `skip` is
  // ignored (the face a secondary ray leaves from). The traversal starts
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
  struct Edge {
    double t;
    uint32_t prim;  // index into the node's prims
    uint8_t start;  // 1 = start (low side), 0 = end; starts sort before ends at equal t
    // The split plane at this edge as the node stores it, in the model's
    // float type, rounded so that the edge's own triangle stays on its side:
    // down at a start, up at an end.
    F plane() const {
      F f = F(t);
      if (start && double(f) > t) f = std::nextafter(f, -std::numeric_limits<F>::infinity());
      if (!start && double(f) < t) f = std::nextafter(f, std::numeric_limits<F>::infinity());
      return f;
    }
    bool operator<(const Edge& o) const {
      if (t != o.t) return t < o.t;
      if (start != o.start) return start > o.start;
      return prim < o.prim;
    }
  };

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
    LaneWindow<F> window{};
    if constexpr (LaneModel<M>) window = lane_window(axes, extent_, tmin, best.t);
    for (;;) {
      const Node& nd = nodes_[node];
      if (!nd.leaf()) {
        // One crossing, three outcomes: inside (lo, hi) the far child is
        // pushed and the near one taken; before lo only the far child; after
        // hi, parallel or in the plane (NaN) only the near one. The far
        // child's entry is written every time and kept only in the first
        // case, so that the outcome is a selection rather than nested
        // branches (measured: 8% more rays/s). Fully branch-free selection by
        // masks measured 5% slower than this.
        Crossing<F> c = M::cross(axes, int(nd.b & 3), nd.split);
        uint32_t below = node + 1, above = nd.above();
        uint32_t first = c.positive_first ? above : below, second = c.positive_first ? below : above;
        bool split = c.t > lo && c.t < hi;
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
        for (uint32_t k = nd.a, end = nd.a + (cnt + 3) / 4; k < end; ++k) {
          const TriangleLanes<F>& l = lanes_[k];
          for (unsigned keep = candidate_lanes(axes, l, window); keep; keep &= keep - 1) {
            uint32_t f = l.face[std::countr_zero(keep)];
            if (f == skip || !M::intersect(line, tris[f], tmin, best.t, h)) continue;
            best = h;
            face = f;
            found = true;
            if constexpr (AnyHit) return true;
            window = lane_window(axes, extent_, tmin, best.t);
          }
        }
      } else {
        // (An empty leaf's `a` indexes nothing: of a LaneModel's tree, lanes.)
        const uint32_t* ids = cnt <= 1 ? &nd.a : indices_.data() + nd.a;
        for (uint32_t i = 0; i < cnt; ++i) {
          uint32_t f = ids[i];
          if (f == skip) continue;
          if (M::intersect(line, tris[f], tmin, best.t, h)) {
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
      } while (best.t < lo);
    }
    return found;
  }

  // A triangle in a node: its bounding box clipped to the node's cell, so
  // that long thin triangles (fans around an axis) stop crowding every cell
  // their unclipped box overlaps ("perfect splits", Havran; Wald & Havran 2006).
  struct Prim {
    uint32_t id;
    Box3 box;
  };

  // The bounding box of triangle `id` clipped to `cell` (Sutherland-Hodgman
  // against the cell's six planes), within `within`. Conservative: when
  // rounding clips the polygon away, the unclipped box within the cell.
  Box3 clipped_box(uint32_t id, const Box3& cell, const Box3& within) const {
    std::array<std::array<double, 3>, 9> poly, next;
    int count = 3;
    for (int j = 0; j < 3; ++j) poly[j] = (*corners_)[id][j];
    for (int axis = 0; axis < 3 && count > 0; ++axis)
      for (int side = 0; side < 2 && count > 0; ++side) {
        double bound = side ? cell.hi[axis] : cell.lo[axis];
        auto inside = [&](const std::array<double, 3>& p) { return side ? p[axis] <= bound : p[axis] >= bound; };
        int m = 0;
        for (int j = 0; j < count; ++j) {
          const auto &a = poly[j], &b = poly[(j + 1) % count];
          if (inside(a)) next[m++] = a;
          if (inside(a) != inside(b) && m < 9) {
            double u = (bound - a[axis]) / (b[axis] - a[axis]);
            std::array<double, 3> x{a[0] + u * (b[0] - a[0]), a[1] + u * (b[1] - a[1]), a[2] + u * (b[2] - a[2])};
            x[axis] = bound;
            next[m++] = x;
          }
        }
        poly = next;
        count = m;
      }
    Box3 out;
    for (int j = 0; j < count; ++j) out.add(poly[j]);
    if (count == 0) out = within;
    for (int k = 0; k < 3; ++k) {
      out.lo[k] = std::max({out.lo[k], cell.lo[k], within.lo[k]});
      out.hi[k] = std::min({out.hi[k], cell.hi[k], within.hi[k]});
      if (out.lo[k] > out.hi[k]) out.lo[k] = out.hi[k] = std::clamp(within.lo[k], cell.lo[k], cell.hi[k]);
    }
    return out;
  }

  void make_leaf(const std::vector<Prim>& prims) {
    Node nd;
    nd.b = (uint32_t(prims.size()) << 2) | 3;
    if (prims.size() == 1) {
      nd.a = prims[0].id;
    } else if constexpr (LaneModel<M>) {
      nd.a = uint32_t(lanes_.size());
      for (std::size_t i = 0; i < prims.size(); i += 4) {
        TriangleForm<F> f[4];
        uint32_t ids[4];
        int n = int(std::min<std::size_t>(4, prims.size() - i));
        for (int j = 0; j < n; ++j) f[j] = forms_[prims[i + j].id], ids[j] = prims[i + j].id;
        lanes_.push_back(make_lanes(f, ids, n));
      }
    } else {
      nd.a = uint32_t(indices_.size());
      for (const Prim& p : prims) indices_.push_back(p.id);
    }
    nodes_.push_back(nd);
  }

  void sweep_edges(const std::vector<Prim>& prims, int axis) {
    std::vector<Edge>& e = edges_[axis];
    for (std::size_t i = 0; i < prims.size(); ++i) {
      e[2 * i] = {prims[i].box.lo[axis], uint32_t(i), 1};
      e[2 * i + 1] = {prims[i].box.hi[axis], uint32_t(i), 0};
    }
    std::sort(e.begin(), e.begin() + 2 * prims.size());
  }

  void build_node(const Box3& box, std::vector<Prim>& prims, int depth, int bad_refines) {
    std::size_t n = prims.size();
    if (n <= std::size_t(params_.max_leaf) || depth == 0) return make_leaf(prims);
    double total = box.area(), inv_total = total > 0 ? 1 / total : 0;
    double best_cost = std::numeric_limits<double>::infinity(), old_cost = params_.intersect_cost * double(n);
    int best_axis = -1;
    double best_t = 0;
    double d[3] = {box.hi[0] - box.lo[0], box.hi[1] - box.lo[1], box.hi[2] - box.lo[2]};
    int axis = box.longest();
    for (int retries = 0; retries < 3 && best_axis == -1; ++retries, axis = (axis + 1) % 3) {
      sweep_edges(prims, axis);
      const std::vector<Edge>& e = edges_[axis];
      std::size_t below = 0, above = n;
      int o0 = (axis + 1) % 3, o1 = (axis + 2) % 3;
      for (std::size_t i = 0; i < 2 * n; ++i) {
        if (e[i].start == 0) --above;
        double t = e[i].plane();
        if (t > box.lo[axis] && t < box.hi[axis]) {
          double below_area = 2 * (d[o0] * d[o1] + (t - box.lo[axis]) * (d[o0] + d[o1]));
          double above_area = 2 * (d[o0] * d[o1] + (box.hi[axis] - t) * (d[o0] + d[o1]));
          double pb = below_area * inv_total, pa = above_area * inv_total;
          double bonus = (above == 0 || below == 0) ? params_.empty_bonus : 0;
          double cost = params_.traversal_cost +
                        params_.intersect_cost * (1 - bonus) * (pb * double(below) + pa * double(above));
          if (cost < best_cost) best_cost = cost, best_axis = axis, best_t = t;
        }
        if (e[i].start == 1) ++below;
      }
    }
    if (best_cost > old_cost) ++bad_refines;
    if ((best_cost > 4 * old_cost && n < 16) || best_axis == -1 || bad_refines == 3) return make_leaf(prims);

    // The splitting plane x_axis = split, in the model's float type (the
    // node stores it; the sweep above only proposes values inside the cell);
    // the triangles are sorted to the children by that value, so that what
    // the traversal crosses is the plane the tree was built on. Each
    // triangle's box is clipped to the child cell it goes to.
    const F split_f = F(best_t);  // exact: best_t is an Edge::plane()
    const double split = split_f;
    Box3 below_box = box, above_box = box;
    below_box.hi[best_axis] = split;
    above_box.lo[best_axis] = split;
    std::vector<Prim> lo_prims, hi_prims;  // in id order, as prims are
    for (const Prim& p : prims) {
      double lo = p.box.lo[best_axis], hi = p.box.hi[best_axis];
      // A triangle that only touches the plane goes to its own side (a
      // neighbour through a shared vertex is not duplicated); one flat in
      // the plane goes below.
      if (lo < split || (lo == split && hi == split)) lo_prims.push_back(p);
      if (hi > split) hi_prims.push_back(p);
    }
    for (Prim& p : lo_prims) p.box = clipped_box(p.id, below_box, p.box);
    for (Prim& p : hi_prims) p.box = clipped_box(p.id, above_box, p.box);
    std::vector<Prim>().swap(prims);

    uint32_t me = uint32_t(nodes_.size());
    nodes_.push_back({split_f, 0, uint32_t(best_axis)});

    build_node(below_box, lo_prims, depth - 1, bad_refines);
    nodes_[me].b = (uint32_t(nodes_.size()) << 2) | uint32_t(best_axis);
    build_node(above_box, hi_prims, depth - 1, bad_refines);
  }

  static constexpr int kStackSize = 64;
  BspParams params_;
  Box3 bounds_;
  F box_lo_[3] = {}, box_hi_[3] = {};  // bounds_, widened (build)
  F extent_ = 0;                       // the largest magnitude of a coordinate in bounds_
  std::vector<Node> nodes_;
  std::vector<uint32_t> indices_;
  std::vector<TriangleLanes<F>> lanes_;  // LaneModel: each leaf's triangles, four to an entry
  std::vector<TriangleForm<F>> forms_;   // during build only
  std::array<std::vector<Edge>, 3> edges_;
  const std::vector<std::array<std::array<double, 3>, 3>>* corners_ = nullptr;  // during build only
};

}  // namespace rt
