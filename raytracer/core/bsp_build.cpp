#include "core/bsp_build.hpp"

#include <atomic>
#include <cmath>
#include <numeric>
#include <utility>

#include "core/workers.hpp"

namespace rt {

namespace {

// Wald and Havran's sort-once SAH build (2006): the edges of the triangles'
// boxes are sorted once per axis at the root; a node's sweep reads its
// sorted edges, and its split hands each child its edges in order: those of
// the triangles on one side unchanged, those of the triangles that straddle
// the plane (whose boxes are clipped to the child's cell) sorted on their
// own and merged in. O(n log n) in all. On several threads the top of the
// tree is built first, down to cells of a few triangles per thread, then the
// subtrees below on the threads, each into a tree of its own, spliced in
// depth-first order: node for node the one-thread build's tree.
template <class F>
class Builder {
 public:
  Builder(const std::vector<TriangleCorners>& corners, const BspParams& params, BspTree<F>& out)
      : corners_(corners), params_(params), out_(out) {}

  void build(int threads) {
    std::size_t n = corners_.size();
    Cell root;
    root.prims.resize(n);
    out_.bounds = Box3{};
    for (std::size_t i = 0; i < n; ++i) {
      root.prims[i].id = uint32_t(i);
      for (const auto& c : corners_[i]) root.prims[i].box.add(c), out_.bounds.add(c);
    }
    root.box = out_.bounds;
    threads = std::max(threads, 1);
    std::atomic<bool> stop{false};
    run_workers(std::min(threads, 3), stop, [&](int w) {
      for (int axis = w; axis < 3; axis += std::min(threads, 3)) {
        add_edges(root.prims, 0, axis, root.edges[axis]);
        std::sort(root.edges[axis].begin(), root.edges[axis].end());
      }
    });
    int depth =
        params_.max_depth >= 0 ? params_.max_depth : int(std::lround(8 + 1.3 * std::log2(std::max<std::size_t>(n, 1))));
    root.depth = std::min(depth, kBspStackSize - 1);
    if (threads == 1) return build_node(root);
    // Cells of at most this many triangles become subtrees of their own.
    task_size_ = std::max<std::size_t>(n / (4 * std::size_t(threads)), 1024);
    build_node(root);
    build_tasks(threads);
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

  // A node to build: its cell, its triangles in id order, their edges sorted
  // on each axis, and the depth left.
  struct Cell {
    Box3 box;
    std::vector<Prim> prims;
    std::array<std::vector<Edge>, 3> edges;
    int depth = 0, bad_refines = 0;
  };

  // The edges on `axis` of prims[from ..], unsorted.
  static void add_edges(const std::vector<Prim>& prims, std::size_t from, int axis, std::vector<Edge>& e) {
    e.reserve(e.size() + 2 * (prims.size() - from));
    for (std::size_t i = from; i < prims.size(); ++i) {
      e.push_back({prims[i].box.lo[axis], uint32_t(i), 1});
      e.push_back({prims[i].box.hi[axis], uint32_t(i), 0});
    }
  }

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

  // The cheapest split of `c` by the SAH along its longest axis (the others
  // when that has no plane inside the cell): false when it has none.
  bool best_split(const Cell& c, int& best_axis, double& best_t, double& best_cost) const {
    const Box3& box = c.box;
    std::size_t n = c.prims.size();
    double total = box.area(), inv_total = total > 0 ? 1 / total : 0;
    best_cost = std::numeric_limits<double>::infinity();
    best_axis = -1;
    double d[3] = {box.hi[0] - box.lo[0], box.hi[1] - box.lo[1], box.hi[2] - box.lo[2]};
    int axis = box.longest();
    for (int retries = 0; retries < 3 && best_axis == -1; ++retries, axis = (axis + 1) % 3) {
      const std::vector<Edge>& e = c.edges[axis];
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
          double cost =
              params_.traversal_cost + params_.intersect_cost * (1 - bonus) * (pb * double(below) + pa * double(above));
          if (cost < best_cost) best_cost = cost, best_axis = axis, best_t = t;
        }
        if (e[i].start == 1) ++below;
      }
    }
    return best_axis >= 0;
  }

  // Splits c's triangles and edges into the children below and above the
  // plane x_axis = split (c is emptied).
  void split_cell(Cell& c, int axis, double split, Cell& lo, Cell& hi) const {
    lo.box = c.box, hi.box = c.box;
    lo.box.hi[axis] = split;
    hi.box.lo[axis] = split;
    // Each triangle's index in the children (kNone: not there); the
    // straddling ones come last in each child's list of new edges.
    constexpr uint32_t kNone = 0xffffffffu;
    std::size_t n = c.prims.size();
    std::vector<uint32_t> to_lo(n, kNone), to_hi(n, kNone);
    std::vector<uint8_t> straddles(n, 0);
    uint32_t below_count = 0, above_count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Prim& p = c.prims[i];
      double a = p.box.lo[axis], b = p.box.hi[axis];
      // A triangle that only touches the plane goes to its own side (a
      // neighbour through a shared vertex is not duplicated); one flat in
      // the plane goes below.
      bool below = a < split || (a == split && b == split), above = b > split;
      if (below) to_lo[i] = below_count++;
      if (above) to_hi[i] = above_count++;
      straddles[i] = below && above;
    }
    lo.prims.resize(below_count);
    hi.prims.resize(above_count);
    for (std::size_t i = 0; i < n; ++i) {
      if (to_lo[i] != kNone) lo.prims[to_lo[i]] = c.prims[i];
      if (to_hi[i] != kNone) hi.prims[to_hi[i]] = c.prims[i];
    }
    // The straddling triangles' boxes clipped to the child cells.
    for (std::size_t i = 0; i < n; ++i)
      if (straddles[i]) {
        Prim& l = lo.prims[to_lo[i]];
        l.box = clipped_box(l.id, lo.box, l.box);
        Prim& h = hi.prims[to_hi[i]];
        h.box = clipped_box(h.id, hi.box, h.box);
      }
    for (int k = 0; k < 3; ++k) {
      std::vector<Edge> lo_new, hi_new;
      for (std::size_t i = 0; i < n; ++i)
        if (straddles[i]) {
          const Box3 &bl = lo.prims[to_lo[i]].box, &bh = hi.prims[to_hi[i]].box;
          lo_new.push_back({bl.lo[k], to_lo[i], 1}), lo_new.push_back({bl.hi[k], to_lo[i], 0});
          hi_new.push_back({bh.lo[k], to_hi[i], 1}), hi_new.push_back({bh.hi[k], to_hi[i], 0});
        }
      // The other triangles' edges, in order, then the new ones merged in.
      lo.edges[k].reserve(2 * lo.prims.size());
      hi.edges[k].reserve(2 * hi.prims.size());
      for (const Edge& e : c.edges[k]) {
        if (straddles[e.prim]) continue;
        if (to_lo[e.prim] != kNone) lo.edges[k].push_back({e.t, to_lo[e.prim], e.start});
        if (to_hi[e.prim] != kNone) hi.edges[k].push_back({e.t, to_hi[e.prim], e.start});
      }
      std::vector<Edge>().swap(c.edges[k]);
      for (auto [child, added] : {std::pair{&lo, &lo_new}, std::pair{&hi, &hi_new}}) {
        std::vector<Edge>& e = child->edges[k];
        std::sort(added->begin(), added->end());
        std::size_t kept = e.size();
        e.insert(e.end(), added->begin(), added->end());
        std::inplace_merge(e.begin(), e.begin() + std::ptrdiff_t(kept), e.end());
      }
    }
    std::vector<Prim>().swap(c.prims);
    lo.depth = hi.depth = c.depth - 1;
    lo.bad_refines = hi.bad_refines = c.bad_refines;
  }

  void build_node(Cell& c) {
    std::size_t n = c.prims.size();
    if (n <= std::size_t(params_.max_leaf) || c.depth == 0) return make_leaf(c.prims);
    if (n <= task_size_) {  // a subtree for the threads (build_tasks), its node a placeholder
      task_at_.push_back(uint32_t(out_.nodes.size()));
      out_.nodes.emplace_back();
      tasks_.push_back(std::move(c));
      return;
    }
    int axis;
    double t = 0, cost, old_cost = params_.intersect_cost * double(n);
    bool found = best_split(c, axis, t, cost);
    if (cost > old_cost) ++c.bad_refines;
    if ((cost > 4 * old_cost && n < 16) || !found || c.bad_refines == 3) return make_leaf(c.prims);

    // The splitting plane x_axis = split, in the model's float type (the
    // node stores it; the sweep only proposes values inside the cell); the
    // triangles are sorted to the children by that value, so that what the
    // traversal crosses is the plane the tree was built on.
    const F split = F(t);  // exact: t is an Edge::plane()
    Cell lo, hi;
    split_cell(c, axis, double(split), lo, hi);
    uint32_t me = uint32_t(out_.nodes.size());
    out_.nodes.push_back({split, 0, uint32_t(axis)});
    build_node(lo);
    out_.nodes[me].b = (uint32_t(out_.nodes.size()) << 2) | uint32_t(axis);
    build_node(hi);
  }

  // The subtrees of tasks_ on `threads` threads, the largest first, then
  // spliced into out_ at their placeholders.
  void build_tasks(int threads) {
    std::vector<BspTree<F>> sub(tasks_.size());
    std::vector<std::size_t> order(tasks_.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return tasks_[a].prims.size() > tasks_[b].prims.size(); });
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    run_workers(std::min<int>(threads, int(tasks_.size())), stop, [&](int) {
      for (std::size_t i; !stop && (i = next++) < order.size();) {
        Builder b(corners_, params_, sub[order[i]]);
        b.build_node(tasks_[order[i]]);
      }
    });
    std::vector<Cell>().swap(tasks_);
    splice(sub);
  }

  // out_ with task k's tree in place of the placeholder at task_at_[k]:
  // every node's children and leaf offsets moved to their place in the
  // depth-first order.
  void splice(std::vector<BspTree<F>>& sub) {
    BspTree<F> top;
    std::swap(top.nodes, out_.nodes);
    std::swap(top.indices, out_.indices);
    std::size_t total = top.nodes.size(), refs = top.indices.size();
    for (const BspTree<F>& t : sub) total += t.nodes.size(), refs += t.indices.size();
    out_.nodes.reserve(total);
    out_.indices.reserve(refs);
    std::vector<uint32_t> at(top.nodes.size());  // a top node's place in out_
    auto move_leaf = [&](BspNode<F> nd, const std::vector<uint32_t>& indices) {
      if (nd.leaf() && nd.count() != 1) {
        uint32_t from = nd.a;
        nd.a = uint32_t(out_.indices.size());
        out_.indices.insert(out_.indices.end(), indices.begin() + from, indices.begin() + from + nd.count());
      }
      return nd;
    };
    for (std::size_t j = 0, k = 0; j < top.nodes.size(); ++j) {
      at[j] = uint32_t(out_.nodes.size());
      if (k < task_at_.size() && task_at_[k] == j) {
        for (BspNode<F> nd : sub[k].nodes) {
          if (!nd.leaf()) nd.b = ((nd.above() + at[j]) << 2) | (nd.b & 3);
          out_.nodes.push_back(move_leaf(nd, sub[k].indices));
        }
        std::vector<BspNode<F>>().swap(sub[k].nodes);
        std::vector<uint32_t>().swap(sub[k].indices);
        ++k;
      } else {
        out_.nodes.push_back(move_leaf(top.nodes[j], top.indices));
      }
    }
    for (std::size_t j = 0; j < top.nodes.size(); ++j)
      if (const BspNode<F>& nd = top.nodes[j]; !nd.leaf() && !std::binary_search(task_at_.begin(), task_at_.end(), j))
        out_.nodes[at[j]].b = (at[nd.above()] << 2) | (nd.b & 3);
  }

  const std::vector<TriangleCorners>& corners_;
  const BspParams& params_;
  BspTree<F>& out_;
  std::size_t task_size_ = 0;      // 0: no tasks (one thread)
  std::vector<Cell> tasks_;        // the subtrees left for the threads
  std::vector<uint32_t> task_at_;  // their placeholders in out_.nodes, increasing
};

}  // namespace

template <class F>
BspTree<F> build_bsp(const std::vector<TriangleCorners>& corners, const BspParams& params, int threads) {
  BspTree<F> tree;
  Builder<F>(corners, params, tree).build(threads);
  return tree;
}

template BspTree<float> build_bsp<float>(const std::vector<TriangleCorners>&, const BspParams&, int);
template BspTree<double> build_bsp<double>(const std::vector<TriangleCorners>&, const BspParams&, int);
template BspTree<long double> build_bsp<long double>(const std::vector<TriangleCorners>&, const BspParams&, int);

}  // namespace rt
