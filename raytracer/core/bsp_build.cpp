#include "core/bsp_build.hpp"

#include <cmath>

namespace rt {

namespace {

// pbrt's sweep over the edges of the triangles' boxes, sorted at each node.
template <class F>
class Builder {
 public:
  Builder(const std::vector<TriangleCorners>& corners, const BspParams& params, BspTree<F>& out)
      : corners_(corners), params_(params), out_(out) {}

  void build() {
    std::size_t n = corners_.size();
    std::vector<Prim> prims(n);
    out_.bounds = Box3{};
    for (std::size_t i = 0; i < n; ++i) {
      prims[i].id = uint32_t(i);
      for (const auto& c : corners_[i]) prims[i].box.add(c), out_.bounds.add(c);
    }
    int depth = params_.max_depth >= 0 ? params_.max_depth
                                       : int(std::lround(8 + 1.3 * std::log2(std::max<std::size_t>(n, 1))));
    depth = std::min(depth, kBspStackSize - 1);
    for (auto& e : edges_) e.resize(2 * n);
    build_node(out_.bounds, prims, depth, 0);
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
    for (int j = 0; j < 3; ++j) poly[j] = corners_[id][j];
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
    BspNode<F> nd;
    nd.b = (uint32_t(prims.size()) << 2) | 3;
    if (prims.size() == 1) {
      nd.a = prims[0].id;
    } else {
      nd.a = uint32_t(out_.indices.size());
      for (const Prim& p : prims) out_.indices.push_back(p.id);
    }
    out_.nodes.push_back(nd);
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

    uint32_t me = uint32_t(out_.nodes.size());
    out_.nodes.push_back({split_f, 0, uint32_t(best_axis)});

    build_node(below_box, lo_prims, depth - 1, bad_refines);
    out_.nodes[me].b = (uint32_t(out_.nodes.size()) << 2) | uint32_t(best_axis);
    build_node(above_box, hi_prims, depth - 1, bad_refines);
  }

  const std::vector<TriangleCorners>& corners_;
  const BspParams& params_;
  BspTree<F>& out_;
  std::array<std::vector<Edge>, 3> edges_;
};

}  // namespace

template <class F>
BspTree<F> build_bsp(const std::vector<TriangleCorners>& corners, const BspParams& params) {
  BspTree<F> tree;
  Builder<F>(corners, params, tree).build();
  return tree;
}

template BspTree<float> build_bsp<float>(const std::vector<TriangleCorners>&, const BspParams&);
template BspTree<double> build_bsp<double>(const std::vector<TriangleCorners>&, const BspParams&);

}  // namespace rt
