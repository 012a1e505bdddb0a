#include "core/bsp_build.hpp"

#include <atomic>
#include <cmath>
#include <numeric>
#include <utility>

#include "core/workers.hpp"

namespace rt {

namespace {

// The SAH build of a kd-tree over the triangles' boxes clipped to each
// cell ("perfect splits", Havran; Wald and Havran 2006), every node's plane
// the cheapest over the three axes. A large mesh is binned (Wald 2007;
// Shevtsov et al. 2007 for kd-trees): a node's candidates are `bins` - 1
// evenly spaced planes per axis and the two that cut off the empty space
// beside its triangles, costed from counts of the boxes' starts and ends per
// bin, in O(n) a node. A small mesh sweeps every box edge instead (the exact
// SAH; sorted per node): on the paper scene it cuts the rays' crossings and
// tests, where at 10^6 triangles the bins give as good a tree. The children's
// triangles go to two buffers per level, kept from node to node (no
// allocation once warm). On several threads the top of the tree is built
// first, down to cells of a few triangles per thread, then the subtrees below
// on the threads, each into a tree of its own, spliced in depth-first order:
// node for node the one-thread build's tree.
template <class F>
class Builder {
 public:
  Builder(const std::vector<TriangleCorners>& corners, const BspParams& params, BspTree<F>& out)
      : corners_(corners), params_(params), out_(out), levels_(kBspStackSize + 1) {}

  void build(int threads) {
    std::size_t n = corners_.size();
    std::vector<Prim>& root = levels_[0];
    root.resize(n);
    out_.bounds = Box3{};
    for (std::size_t i = 0; i < n; ++i) {
      root[i].id = uint32_t(i);
      for (const auto& c : corners_[i]) root[i].box.add(c), out_.bounds.add(c);
    }
    int depth =
        params_.max_depth >= 0 ? params_.max_depth : int(std::lround(8 + 1.3 * std::log2(std::max<std::size_t>(n, 1))));
    Cell cell{out_.bounds, std::min(depth, kBspStackSize - 1), 0};
    out_.nodes.reserve(n / 4 + 16);
    out_.indices.reserve(2 * n);
    exact_ = n <= std::size_t(params_.exact_up_to);
    threads = std::max(threads, 1);
    if (threads > 1) task_size_ = std::max<std::size_t>(n / (4 * std::size_t(threads)), 1024);
    build_node(root.data(), n, cell, 0);
    if (threads > 1) build_tasks(threads);
  }

 private:
  // The split plane at a box edge at t as the node stores it, in the
  // model's float type, rounded so that the edge's own triangle stays on its
  // side: down at a start (a box's low side), up at an end.
  static double plane_at(double t, bool start) {
    F f = F(t);
    if (start && double(f) > t) f = std::nextafter(f, -std::numeric_limits<F>::infinity());
    if (!start && double(f) < t) f = std::nextafter(f, std::numeric_limits<F>::infinity());
    return double(f);
  }

  // A triangle in a node: its bounding box clipped to the node's cell, so
  // that long thin triangles (fans around an axis) stop crowding every cell
  // their unclipped box overlaps.
  struct Prim {
    uint32_t id;
    Box3 box;
  };

  // A node's cell and the depth left.
  struct Cell {
    Box3 box;
    int depth = 0, bad_refines = 0;
  };

  // A subtree left for the threads: its cell and its triangles.
  struct Task {
    Cell cell;
    std::vector<Prim> prims;
  };

  // The bounding box of triangle `id` clipped to `cell` (Sutherland-Hodgman
  // against those of the cell's six planes that cut the triangle's box),
  // within `within`. Conservative: when rounding clips the polygon away, the
  // unclipped box within the cell.
  Box3 clipped_box(uint32_t id, const Box3& cell, const Box3& within) const {
    std::array<std::array<double, 3>, 9> buffers[2];
    std::array<double, 3>*poly = buffers[0].data(), *next = buffers[1].data();
    const TriangleCorners& tri = corners_[id];
    int count = 3;
    for (int j = 0; j < 3; ++j) poly[j] = tri[j];
    for (int axis = 0; axis < 3 && count > 0; ++axis)
      for (int side = 0; side < 2 && count > 0; ++side) {
        double bound = side ? cell.hi[axis] : cell.lo[axis];
        auto inside = [&](const std::array<double, 3>& p) { return side ? p[axis] <= bound : p[axis] >= bound; };
        if (inside(tri[0]) && inside(tri[1]) && inside(tri[2])) continue;  // the plane misses the triangle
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
        std::swap(poly, next);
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

  void make_leaf(const Prim* prims, std::size_t n) {
    BspNode<F> nd;
    nd.b = (uint32_t(n) << 2) | 3;
    if (n == 1) {
      nd.a = prims[0].id;
    } else {
      nd.a = uint32_t(out_.indices.size());
      for (std::size_t i = 0; i < n; ++i) out_.indices.push_back(prims[i].id);
    }
    out_.nodes.push_back(nd);
  }

  // The SAH cost of the plane x_axis = t in `box` with `below` and `above`
  // triangles on its sides.
  struct Sah {
    double lo, hi, cap, side, scale, empty;  // the children's areas: cap + side * length
    double traversal;
    Sah(const Box3& box, int axis, const BspParams& p) {
      int o0 = (axis + 1) % 3, o1 = (axis + 2) % 3;
      double d0 = box.hi[o0] - box.lo[o0], d1 = box.hi[o1] - box.lo[o1], total = box.area();
      lo = box.lo[axis], hi = box.hi[axis], cap = 2 * d0 * d1, side = 2 * (d0 + d1);
      scale = p.intersect_cost * (total > 0 ? 1 / total : 0), empty = 1 - p.empty_bonus, traversal = p.traversal_cost;
    }
    double operator()(double t, std::size_t below, std::size_t above) const {
      double c = (cap + (t - lo) * side) * double(below) + (cap + (hi - t) * side) * double(above);
      return traversal + scale * (above == 0 || below == 0 ? empty : 1) * c;
    }
  };

  // The exact SAH sweep over the box edges of prims[0 .. n-1] on `axis`:
  // the starts and the ends sorted apart and merged, a start before an end
  // at the same t.
  void sweep(const Prim* prims, std::size_t n, const Box3& box, int axis, int& best_axis, double& best_t,
             double& best_cost) {
    starts_.resize(n), ends_.resize(n);
    for (std::size_t i = 0; i < n; ++i) starts_[i] = prims[i].box.lo[axis], ends_[i] = prims[i].box.hi[axis];
    std::sort(starts_.begin(), starts_.end());
    std::sort(ends_.begin(), ends_.end());
    const Sah sah(box, axis, params_);
    std::size_t below = 0, above = n;
    for (std::size_t i = 0, j = 0; j < n;) {
      const bool start = i < n && starts_[i] <= ends_[j];
      const double edge = start ? starts_[i++] : ends_[j++];
      if (!start) --above;
      double t = plane_at(edge, start);
      if (t > box.lo[axis] && t < box.hi[axis]) {
        double cost = sah(t, below, above);
        if (cost < best_cost) best_cost = cost, best_axis = axis, best_t = t;
      }
      if (start) ++below;
    }
  }

  // The binned SAH on `axis`: planes p[1 .. B-1] evenly spaced over the cell
  // (in F); a box [a, b] counts below p when a < p and above when b > p.
  void binned(const Prim* prims, std::size_t n, const Box3& box, int axis, int& best_axis, double& best_t,
              double& best_cost) {
    const int bins = std::clamp(params_.bins, 2, kMaxBins);
    const double lo = box.lo[axis], hi = box.hi[axis], width = hi - lo;
    if (!(width > 0)) return;
    double p[kMaxBins + 1];
    for (int i = 1; i < bins; ++i) p[i] = double(F(lo + width * i / bins));
    uint32_t starts[kMaxBins] = {}, ends[kMaxBins] = {};
    const double scale = bins / width;
    // The number of planes at or below x (at_or_below) or below x (not).
    auto bin = [&](double x, bool at_or_below) {
      int k = std::clamp(int((x - lo) * scale), 0, bins - 1);
      while (k < bins - 1 && (at_or_below ? p[k + 1] <= x : p[k + 1] < x)) ++k;
      while (k > 0 && (at_or_below ? p[k] > x : p[k] >= x)) --k;
      return k;
    };
    double first = hi, last = lo;  // the triangles' extent
    for (std::size_t i = 0; i < n; ++i) {
      double a = prims[i].box.lo[axis], b = prims[i].box.hi[axis];
      ++starts[bin(a, true)];
      ++ends[bin(b, false)];
      first = std::min(first, a), last = std::max(last, b);
    }
    const Sah sah(box, axis, params_);
    auto consider = [&](double t, std::size_t below, std::size_t above) {
      if (!(t > lo && t < hi)) return;
      double cost = sah(t, below, above);
      if (cost < best_cost) best_cost = cost, best_axis = axis, best_t = t;
    };
    // The planes that cut off the empty space on either side, as the exact
    // sweep finds them.
    consider(plane_at(first, true), 0, n);
    std::size_t below = 0, above = n;
    for (int i = 1; i < bins; ++i) {
      below += starts[i - 1];
      above -= ends[i - 1];
      consider(p[i], below, above);
    }
    consider(plane_at(last, false), n, 0);
  }

  // The cheapest split of the cell by the SAH over the three axes (the
  // lowest axis of equal cost): false when no plane lies inside the cell.
  bool best_split(const Prim* prims, std::size_t n, const Box3& box, int& best_axis, double& best_t,
                  double& best_cost) {
    best_cost = std::numeric_limits<double>::infinity();
    best_axis = -1;
    for (int axis = 0; axis < 3; ++axis) {
      if (exact_)
        sweep(prims, n, box, axis, best_axis, best_t, best_cost);
      else
        binned(prims, n, box, axis, best_axis, best_t, best_cost);
    }
    return best_axis >= 0;
  }

  // Splits prims[0 .. n-1] by the plane x_axis = split: those below stay
  // in prims, compacted (the first nl), those above go to `hi`, each in id
  // order, as they came. Returns nl.
  std::size_t split_prims(Prim* prims, std::size_t n, int axis, double split, const Box3& lo_box, const Box3& hi_box,
                          std::vector<Prim>& hi) const {
    // A triangle that only touches the plane goes to its own side (a
    // neighbour through a shared vertex is not duplicated); one flat in the
    // plane goes below.
    auto below = [&](const Prim& q) {
      double a = q.box.lo[axis], b = q.box.hi[axis];
      return a < split || (a == split && b == split);
    };
    auto above = [&](const Prim& q) { return q.box.hi[axis] > split; };
    std::size_t nh = 0;
    for (std::size_t i = 0; i < n; ++i) nh += above(prims[i]);
    // The buffer only grows (a fresh allocation each node measured a fifth
    // of the build in page faults).
    hi.clear();
    if (hi.capacity() < nh) hi.reserve(std::max(nh, 2 * hi.capacity()));
    std::size_t nl = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Prim q = prims[i];  // a copy: prims[nl] may be prims[i]
      bool b = below(q), a = above(q);
      if (b && a) {
        prims[nl++] = {q.id, clipped_box(q.id, lo_box, q.box)};
        hi.push_back({q.id, clipped_box(q.id, hi_box, q.box)});
      } else if (b) {
        prims[nl++] = q;
      } else {
        hi.push_back(q);
      }
    }
    return nl;
  }

  // The subtree of prims[0 .. n-1] in `cell` (overwritten: the node's
  // triangles below its plane take their place, and those above go to
  // levels_[level + 1], untouched while the subtree below is built).
  void build_node(Prim* prims, std::size_t n, const Cell& cell, int level) {
    if (n <= std::size_t(params_.max_leaf) || cell.depth == 0) return make_leaf(prims, n);
    if (n <= task_size_) {  // a subtree for the threads (build_tasks), its node a placeholder
      task_at_.push_back(uint32_t(out_.nodes.size()));
      out_.nodes.emplace_back();
      tasks_.push_back({cell, std::vector<Prim>(prims, prims + n)});
      return;
    }
    int axis;
    double t = 0, cost, old_cost = params_.intersect_cost * double(n);
    bool found = best_split(prims, n, cell.box, axis, t, cost);
    int bad_refines = cell.bad_refines + (cost > old_cost);
    if ((cost > 4 * old_cost && n < 16) || !found || bad_refines == 3) return make_leaf(prims, n);

    // The splitting plane x_axis = split, in the model's float type (the
    // node stores it; the candidates are all values of F inside the cell);
    // the triangles are sorted to the children by that value, so that what
    // the traversal crosses is the plane the tree was built on.
    const F split = F(t);  // exact: t is a value of F
    Cell lo{cell.box, cell.depth - 1, bad_refines}, hi{cell.box, cell.depth - 1, bad_refines};
    lo.box.hi[axis] = double(split);
    hi.box.lo[axis] = double(split);
    std::vector<Prim>& hi_prims = levels_[level + 1];
    std::size_t nl = split_prims(prims, n, axis, double(split), lo.box, hi.box, hi_prims);
    uint32_t me = uint32_t(out_.nodes.size());
    out_.nodes.push_back({split, 0, uint32_t(axis)});
    build_node(prims, nl, lo, level + 1);
    out_.nodes[me].b = (uint32_t(out_.nodes.size()) << 2) | uint32_t(axis);
    build_node(hi_prims.data(), hi_prims.size(), hi, level + 1);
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
        b.exact_ = exact_;
        Task& task = tasks_[order[i]];
        b.build_node(task.prims.data(), task.prims.size(), task.cell, 0);
      }
    });
    std::vector<Task>().swap(tasks_);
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
  static constexpr int kMaxBins = 256;
  bool exact_ = false;                     // sweep, not bins
  std::vector<std::vector<Prim>> levels_;  // per level: the triangles above the parent's plane
  std::vector<double> starts_, ends_;      // sweep's
  std::size_t task_size_ = 0;              // 0: no tasks (one thread)
  std::vector<Task> tasks_;                // the subtrees left for the threads
  std::vector<uint32_t> task_at_;          // their placeholders in out_.nodes, increasing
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
