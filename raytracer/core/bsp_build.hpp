#pragma once
// The BSP (kd) tree's build, model-neutral: from the triangles' corners in
// plain numbers (Model::coordinates) to axis-aligned splitting planes and
// leaves of triangle indices, by the surface-area heuristic over the
// triangles' bounding boxes clipped to each cell, binned on a large mesh
// and swept exactly on a small one (core/bsp_build.cpp). Deterministic: the
// lowest plane and axis of equal cost wins, and a leaf's triangles are in
// increasing order. The traversal, in the
// model, is core/bsp.hpp's.
#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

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
  // The SAH's costs and the leaf size, chosen on the paper scene's recorded
  // rays (docs/results/bsp-parameters.md): large leaves trade crossings for
  // the leaves' four-at-a-time filtered triangle tests. One tree serves every
  // model, so that all do the same work.
  double traversal_cost = 1, intersect_cost = 80, empty_bonus = 0.1;
  int max_leaf = 24;   // nodes with at most this many triangles become leaves
  int max_depth = -1;  // -1: 8 + 1.3 log2(n)
  // A mesh of at most exact_up_to triangles chooses each plane among all its
  // node's box edges; a larger one among bins - 1 evenly spaced planes per
  // axis (bins at most 256) and the two that cut off empty space.
  int bins = 32, exact_up_to = 8192;
  // A double model's mesh of at least this many triangles keeps its leaves'
  // triangle forms in float (core/bsp.hpp): half the bytes a leaf gathers.
  std::size_t float_forms_from = 65536;
};

// The traversal's stack holds one entry per level: the tree's depth is below it.
inline constexpr int kBspStackSize = 64;

// Depth-first order: the below child of an interior node follows it. The
// split plane's offset is stored in the model's float type F, and the tree
// is built around that value, so that the plane the traversal crosses is the
// plane the triangles were sorted by.
template <class F>
struct BspNode {
  F split = 0;     // interior: the split plane x_axis = split
  uint32_t a = 0;  // leaf: offset of its triangles in the leaf list, or the triangle when count == 1
  uint32_t b = 0;  // (above child << 2) | axis for interior nodes; (count << 2) | 3 for leaves
  bool leaf() const { return (b & 3) == 3; }
  uint32_t count() const { return b >> 2; }
  uint32_t above() const { return b >> 2; }
};

// The tree as built: its nodes, the leaves' triangles (`indices`, a leaf's
// in increasing order; a leaf of one triangle holds it in its node), and the
// triangles' bounding box.
template <class F>
struct BspTree {
  std::vector<BspNode<F>> nodes;
  std::vector<uint32_t> indices;
  Box3 bounds;
};

// A triangle's corners in plain coordinates.
using TriangleCorners = std::array<std::array<double, 3>, 3>;

// The tree over `corners` (triangle i is corners[i]) on `threads` threads
// (core/workers.hpp; the same tree on any number); F is float, double or
// long double (bench/accuracy's reference), instantiated in bsp_build.cpp.
// Throws std::runtime_error when a thread cannot be started.
template <class F>
BspTree<F> build_bsp(const std::vector<TriangleCorners>& corners, const BspParams& params = {}, int threads = 1);

extern template BspTree<float> build_bsp<float>(const std::vector<TriangleCorners>&, const BspParams&, int);
extern template BspTree<double> build_bsp<double>(const std::vector<TriangleCorners>&, const BspParams&, int);

}  // namespace rt
