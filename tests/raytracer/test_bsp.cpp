// The BSP tree against brute force: 10^5 seeded random rays per case, the
// same first face (or, where two faces meet at the hit, the same t), and t
// within tolerance. Also through World (bounding spheres + trees, all meshes).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <type_traits>

#include "../models/traversal_checks.hpp"
#include "assets/primitives.hpp"
#include "core/bsp.hpp"
#include "core/scene.hpp"
#include "core/world.hpp"
#include "models/la3d.hpp"

#ifndef RT_TEST_DATA_DIR
#error RT_TEST_DATA_DIR
#endif

namespace {

template <class F>
struct Soup {
  using M = rt::LA3D<F>;
  std::vector<typename M::Triangle> tris;
  std::vector<std::array<std::array<double, 3>, 3>> corners;
  void add(const std::array<std::array<double, 3>, 3>& c) {
    corners.push_back(c);
    tris.push_back(M::triangle(M::point(F(c[0][0]), F(c[0][1]), F(c[0][2])),
                               M::point(F(c[1][0]), F(c[1][1]), F(c[1][2])),
                               M::point(F(c[2][0]), F(c[2][1]), F(c[2][2]))));
  }
};

rt::Mesh teapot() {
  rt::Mesh m = rt::make_teapot(std::string(RT_SCENE_DATA_DIR) + "/teapot.bpt", 6);
  rt::drop_degenerate_triangles(m);
  return m;
}

template <class F>
void compare(const Soup<F>& soup, uint64_t seed, int rays, double t_tol, double max_mismatch_fraction,
             const rt::BspParams& params = {}) {
  using M = rt::LA3D<F>;
  rt::Bsp<M> bsp;
  bsp.build(soup.corners, soup.tris.data(), params);
  const rt::Box3& b = bsp.bounds();
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> n;
  int hits = 0, mismatches = 0;
  for (int i = 0; i < rays; ++i) {
    // From a point in a box 1.5 times the mesh's towards a point inside it.
    std::array<double, 3> o, p;
    for (int k = 0; k < 3; ++k) {
      double c = (b.lo[k] + b.hi[k]) / 2, h = (b.hi[k] - b.lo[k]) / 2;
      o[k] = c + 1.5 * h * (2 * u(g) - 1);
      p[k] = c + h * (2 * u(g) - 1);
    }
    if (i % 7 == 0) p = {o[0] + n(g), o[1] + n(g), o[2] + n(g)};  // random directions too
    if (i % 11 == 0) p = {o[0] + 1, o[1], o[2]};                  // axis-parallel rays
    // Onto the tree's box, which the traversal clips each line to (the
    // teapot's flat base lies in its bottom face): aimed at a point of a
    // face, and lying in a face's plane.
    int k = i % 3;
    double face_k = i % 2 ? b.lo[k] : b.hi[k];
    if (i % 13 == 0) p[k] = face_k;
    if (i % 17 == 0) o[k] = p[k] = face_k;
    auto line = M::line(M::point(F(o[0]), F(o[1]), F(o[2])), M::point(F(p[0]), F(p[1]), F(p[2])));
    F tmin = F(1e-6);
    rt::TriangleHit<M> brute, h;
    brute.t = std::numeric_limits<F>::infinity();
    uint32_t brute_face = rt::kNoFace;
    for (uint32_t f = 0; f < soup.tris.size(); ++f)
      if (M::intersect(line, soup.tris[f], tmin, brute.t, h)) brute = h, brute_face = f;
    rt::TriangleHit<M> best;
    best.t = std::numeric_limits<F>::infinity();
    uint32_t face = rt::kNoFace;
    F inf = std::numeric_limits<F>::infinity();
    bool found = bsp.nearest(line, soup.tris.data(), tmin, -inf, inf, rt::kNoFace, best, face);
    bool ok = found == (brute_face != rt::kNoFace);
    if (ok && found) {
      ++hits;
      ok = std::abs(double(best.t) - double(brute.t)) <= t_tol * (1 + std::abs(double(brute.t)));
      // A different face is fine only at a shared edge, where both report the same t.
      if (face != brute_face && !ok) ok = false;
    }
    if (!ok) ++mismatches;
    if (max_mismatch_fraction == 0) {
      ASSERT_TRUE(ok) << "ray " << i << ": bsp " << found << " face " << face << " t " << best.t << ", brute face "
                      << brute_face << " t " << brute.t;
    }
    // A shadow query agrees with the nearest hit.
    if (i % 5 == 0) {
      uint32_t any_face;
      bool any = bsp.any(line, soup.tris.data(), tmin, brute.t * F(0.999), -inf, inf, rt::kNoFace, any_face);
      if (max_mismatch_fraction == 0) {
        ASSERT_FALSE(any && brute_face != rt::kNoFace && brute.t > F(1e-3));
      }
      bool any2 = bsp.any(line, soup.tris.data(), tmin, inf, -inf, inf, rt::kNoFace, any_face);
      if (max_mismatch_fraction == 0) {
        ASSERT_EQ(any2, brute_face != rt::kNoFace);
      }
    }
  }
  EXPECT_GT(hits, rays / 10);
  EXPECT_LE(mismatches, max_mismatch_fraction * rays);
}

template <class F>
Soup<F> teapot_soup() {
  rt::Mesh m = teapot();
  Soup<F> s;
  for (const auto& t : m.triangles) s.add({m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]});
  return s;
}

template <class F>
Soup<F> random_soup(uint64_t seed, int n) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-5, 5), small(-0.6, 0.6);
  Soup<F> s;
  for (int i = 0; i < n; ++i) {
    std::array<double, 3> c{u(g), u(g), u(g)};
    std::array<std::array<double, 3>, 3> t;
    for (auto& v : t) v = {c[0] + small(g), c[1] + small(g), c[2] + small(g)};
    if (i % 50 == 0) t[2] = t[1];                  // some degenerate ones, which must never be hit
    if (i % 13 == 0) t[1][1] = t[2][1] = t[0][1];  // axis-aligned ones, in a splitting plane
    s.add(t);
  }
  return s;
}

// The tree of a large mesh (bins, and in a double model the leaves' forms
// in float) on small ones, beside the exact sweep's.
rt::BspParams binned() {
  rt::BspParams p;
  p.exact_up_to = 0;
  p.float_forms_from = 0;
  return p;
}
TEST(Bsp, TeapotMatchesBruteForceDouble) { compare(teapot_soup<double>(), 11, 100000, 1e-9, 0, binned()); }
TEST(Bsp, RandomSoupMatchesBruteForceDouble) { compare(random_soup<double>(7, 1500), 12, 100000, 1e-9, 0); }
// In float a ray grazing a splitting plane may see a tiny difference; allow 0.1%.
TEST(Bsp, TeapotMatchesBruteForceFloat) { compare(teapot_soup<float>(), 13, 100000, 1e-4, 1e-3, binned()); }

// The traversal form and axis crossing against 3D LA's general crossing
// (../models/traversal_checks.hpp), and no leak through shared edges.
TEST(Bsp, AxisCrossingsDouble) { rt::test::expect_axis_crossings_match_la3d<rt::LA3D<double>>(10, 1e-9); }
TEST(Bsp, AxisCrossingsFloat) { rt::test::expect_axis_crossings_match_la3d<rt::LA3D<float>>(10, 1e-4); }
TEST(Bsp, WatertightDouble) {
  rt::test::expect_watertight<rt::LA3D<double>>(11, rt::test::watertight_jitters<double>());
  rt::test::expect_watertight<rt::LA3D<double>>(11, rt::test::watertight_jitters<double>(), binned());
}
TEST(Bsp, CoincidentFacesDouble) { rt::test::expect_coincident_faces_take_the_lower<rt::LA3D<double>>(13); }
TEST(Bsp, CoincidentFacesFloat) { rt::test::expect_coincident_faces_take_the_lower<rt::LA3D<float>>(13); }
TEST(Bsp, WatertightFloat) {
  rt::test::expect_watertight<rt::LA3D<float>>(11, rt::test::watertight_jitters<float>());
  rt::test::expect_watertight<rt::LA3D<float>>(11, rt::test::watertight_jitters<float>(), binned());
}

// The four-at-a-time filter (core/lanes.hpp) keeps every hit of 3D LA's own test.
TEST(Bsp, LanesKeepEveryHitDouble) { rt::test::expect_lanes_keep_every_hit<rt::LA3D<double>>(12, 1e-9); }
TEST(Bsp, LanesKeepEveryHitFloat) { rt::test::expect_lanes_keep_every_hit<rt::LA3D<float>>(12, 1e-4); }

// Triangles with edges of `edge` about 20 from the origin, seen from 1e3
// away (stability's case, 1e-6 in double): the tree finds every hit the
// model's own test finds, with the leaves' forms in the model's precision
// and in float (BspParams::float_forms_from), whose rounding the filter's
// bounds must cover.
template <class M>
void expect_tiny_triangles_from_afar_found(double edge, rt::BspParams params = {}) {
  using F = typename M::Scalar;
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<rt::TriangleCorners> corners;
  std::vector<typename M::Triangle> tris;
  std::vector<typename M::Line> lines;
  for (int k = 0; k < 30; ++k) {
    std::array<double, 3> a{-20 + u(rng), u(rng), u(rng)}, b{a[0] + edge, a[1], a[2]}, c{a[0], a[1] + edge, a[2]};
    corners.push_back({a, b, c});
    auto p = [](const std::array<double, 3>& q) { return M::point(F(q[0]), F(q[1]), F(q[2])); };
    tris.push_back(M::triangle(p(a), p(b), p(c)));
    std::array<double, 3> g{a[0] + edge / 3, a[1] + edge / 3, a[2]},
        from{g[0] + 1e3 * 0.2, g[1] + 1e3 * 0.1, g[2] + 1e3};
    lines.push_back(M::line(p(from), p(g)));
  }
  rt::Bsp<M> bsp;
  bsp.build(corners, tris.data(), params);
  const F inf = std::numeric_limits<F>::infinity();
  int own_hits = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    rt::TriangleHit<M> own, h;
    if (!M::intersect(lines[i], tris[i], 0, inf, own)) continue;
    ++own_hits;
    h.t = inf;
    uint32_t f = rt::kNoFace;
    EXPECT_TRUE(bsp.nearest(lines[i], tris.data(), F(1e-9), -inf, inf, rt::kNoFace, h, f)) << "triangle " << i;
  }
  EXPECT_GT(own_hits, 0);
  if constexpr (std::is_same_v<F, double>) {
    EXPECT_EQ(own_hits, 30);
  }
}
rt::BspParams float_forms() {
  rt::BspParams p;
  p.float_forms_from = 0;
  return p;
}
TEST(Bsp, TinyTrianglesFromAfarDouble) { expect_tiny_triangles_from_afar_found<rt::LA3D<double>>(1e-6); }
TEST(Bsp, TinyTrianglesFromAfarDoubleWithFloatForms) {
  expect_tiny_triangles_from_afar_found<rt::LA3D<double>>(1e-6, float_forms());
}
TEST(Bsp, TinyTrianglesFromAfarFloat) { expect_tiny_triangles_from_afar_found<rt::LA3D<float>>(1e-4); }

// 3D LA without its triangle forms: the tree's leaves test triangle by triangle.
struct LA3DWithoutLanes : rt::LA3D<double> {
  using B = rt::LA3D<double>;
  static void triangle_form(const Triangle&) = delete;
  static bool intersect(const Line& l, const Triangle& tri, double tmin, double tmax,
                        rt::TriangleHit<LA3DWithoutLanes>& hit) {
    rt::TriangleHit<B> h;
    if (!B::intersect(l, tri, tmin, tmax, h)) return false;
    hit.t = h.t, hit.b1 = h.b1, hit.b2 = h.b2, hit.point = h.point;
    return true;
  }
  using B::intersect;
};
static_assert(rt::LaneModel<rt::LA3D<double>> && !rt::LaneModel<LA3DWithoutLanes>);

// With and without the filter, the same tree gives the same answers, bit for
// bit: the filter only drops triangles the model's test would not hit.
TEST(Bsp, LanesGiveTheAnswersOfTheTriangleLoop) {
  auto soup = teapot_soup<double>();
  rt::Bsp<rt::LA3D<double>> lanes;
  rt::Bsp<LA3DWithoutLanes> loop;
  lanes.build(soup.corners, soup.tris.data());
  loop.build(soup.corners, soup.tris.data());
  ASSERT_EQ(lanes.node_count(), loop.node_count());
  const rt::Box3& b = lanes.bounds();
  std::mt19937_64 g(14);
  std::uniform_real_distribution<double> u(0, 1);
  const double inf = std::numeric_limits<double>::infinity();
  int hits = 0;
  for (int i = 0; i < 50000; ++i) {
    std::array<double, 3> o, p;
    for (int k = 0; k < 3; ++k) {
      double span = b.hi[k] - b.lo[k];
      o[k] = b.lo[k] - span + 3 * span * u(g);
      p[k] = b.lo[k] + span * u(g);
    }
    using M = rt::LA3D<double>;
    auto line = M::line(M::point(o[0], o[1], o[2]), M::point(p[0], p[1], p[2]));
    rt::TriangleHit<M> h1;
    rt::TriangleHit<LA3DWithoutLanes> h2;
    h1.t = h2.t = inf;
    uint32_t f1 = rt::kNoFace, f2 = rt::kNoFace;
    bool a =
        lanes.nearest(line, soup.tris.data(), 1e-6, -inf, inf, uint32_t(i % 7 == 0 ? i % 4000 : rt::kNoFace), h1, f1);
    bool c =
        loop.nearest(line, soup.tris.data(), 1e-6, -inf, inf, uint32_t(i % 7 == 0 ? i % 4000 : rt::kNoFace), h2, f2);
    ASSERT_EQ(a, c) << i;
    ASSERT_EQ(f1, f2) << i;
    if (a) {
      ++hits;
      ASSERT_EQ(h1.t, h2.t) << i;
    }
  }
  EXPECT_GT(hits, 5000);
}

TEST(Bsp, IsDeterministic) {
  auto s = random_soup<double>(9, 800);
  using M = rt::LA3D<double>;
  rt::Bsp<M> a, b;
  a.build(s.corners, s.tris.data());
  b.build(s.corners, s.tris.data());
  EXPECT_EQ(a.node_count(), b.node_count());
  EXPECT_EQ(a.memory_bytes(), b.memory_bytes());
}

// FNV-1a over the tree, node for node: each split's bits, children, counts,
// and every leaf's triangles.
template <class F>
uint64_t tree_hash(const rt::BspTree<F>& t) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) h = (h ^ static_cast<const unsigned char*>(p)[i]) * 1099511628211ull;
  };
  for (const rt::BspNode<F>& nd : t.nodes) {
    mix(&nd.split, sizeof nd.split);
    mix(&nd.a, sizeof nd.a);
    mix(&nd.b, sizeof nd.b);
    if (nd.leaf() && nd.count() > 1) mix(t.indices.data() + nd.a, sizeof(uint32_t) * nd.count());
  }
  return h;
}

// The build on several threads gives the one-thread build's tree, on random
// soups of several sizes (the smallest one task, the largest many) and the teapot.
template <class F>
void expect_same_tree_on_threads(const std::vector<rt::TriangleCorners>& corners) {
  rt::BspTree<F> one = rt::build_bsp<F>(corners, {}, 1);
  ASSERT_GT(one.nodes.size(), 1u);
  const uint64_t h = tree_hash(one);
  for (int threads : {2, 8}) {
    rt::BspTree<F> many = rt::build_bsp<F>(corners, {}, threads);
    EXPECT_EQ(tree_hash(many), h) << threads << " threads, " << corners.size() << " triangles";
    EXPECT_EQ(many.nodes.size(), one.nodes.size());
    EXPECT_EQ(many.indices, one.indices);
  }
}
TEST(Bsp, ParallelBuildGivesTheOneThreadTree) {
  for (int n : {300, 5000, 20000}) {
    auto soup = random_soup<double>(uint64_t(n), n);
    expect_same_tree_on_threads<double>(soup.corners);
    expect_same_tree_on_threads<float>(soup.corners);
  }
  auto teapot = teapot_soup<double>();
  expect_same_tree_on_threads<double>(teapot.corners);
  expect_same_tree_on_threads<float>(teapot.corners);
}
// The hash tells other trees apart: of smaller leaves, and with one
// triangle moved out of the soup's box.
TEST(Bsp, TreeHashTellsTreesApart) {
  auto soup = random_soup<double>(5, 5000);
  const uint64_t h = tree_hash(rt::build_bsp<double>(soup.corners, {}, 2));
  rt::BspParams small;
  small.max_leaf = 12;
  EXPECT_NE(tree_hash(rt::build_bsp<double>(soup.corners, small, 2)), h);
  for (auto& c : soup.corners[1234]) c[0] += 20;
  EXPECT_NE(tree_hash(rt::build_bsp<double>(soup.corners, {}, 2)), h);
}

// Two meshes with the same faces (one sphere given twice, the second turned
// a whole turn about a skew axis, so that its points differ by rounding):
// every hit is the first mesh's, as the tie rule across meshes says
// (World::nearest).
TEST(World, CoincidentMeshesTakeTheLower) {
  using M = rt::LA3D<double>;
  auto object = [](const char* name, const char* turn) {
    return std::string("object ") + name + "\n  sphere 1 12 16\n  material m\n" + turn +
           "  translate 0.1 0.2 0.3\nend\n";
  };
  rt::LoadedScene scene =
      rt::load_scene(rt::parse_scene("camera\n  position 0 0 5\n  look_at 0 0 0\nend\nlight\n  position 3 3 "
                                     "3\nend\nmaterial m\n  diffuse 1 1 1\nend\n" +
                                         object("a", "") + object("b", "  rotate 1 2 3 360\n"),
                                     "twice.scene"));
  rt::World<M> w(scene);
  ASSERT_EQ(w.meshes.size(), 2u);
  std::mt19937_64 g(22);
  std::normal_distribution<double> n;
  int hits = 0;
  for (int i = 0; i < 5000; ++i) {
    rt::Vec3d o = w.frame.point({4 * n(g), 4 * n(g), 4 * n(g)}),
              x = w.frame.point({0.5 * n(g), 0.5 * n(g), 0.5 * n(g)});
    rt::TriangleHit<M> best;
    uint32_t face = rt::kNoFace;
    if (!w.nearest(M::line(M::point(o[0], o[1], o[2]), M::point(x[0], x[1], x[2])), 1e-7, rt::kNoFace, best, face))
      continue;
    ++hits;
    ASSERT_EQ(rt::face_mesh(face), 0u) << i;
  }
  EXPECT_GT(hits, 1000);
}

TEST(World, NearestMatchesBruteForceOverAllMeshes) {
  using M = rt::LA3D<double>;
  rt::LoadedScene scene = rt::load_scene(rt::parse_scene_file(std::string(RT_TEST_DATA_DIR) + "/small.scene"));
  rt::World<M> w(scene);
  std::mt19937_64 g(21);
  std::uniform_real_distribution<double> u(-6, 6), y(-1, 5);
  int hits = 0;
  for (int i = 0; i < 20000; ++i) {
    // Random lines over the scene, given to the world in its local frame.
    auto point = [&](double a, double b, double c) {
      rt::Vec3d p = w.frame.point({a, b, c});
      return M::point(p[0], p[1], p[2]);
    };
    double x0 = u(g), y0 = y(g), z0 = u(g), x1 = u(g), y1 = y(g), z1 = u(g);
    auto line = M::line(point(x0, y0, z0), point(x1, y1, z1));
    rt::TriangleHit<M> best, h, brute;
    uint32_t face = rt::kNoFace, brute_face = rt::kNoFace;
    bool found = w.nearest(line, 1e-7, rt::kNoFace, best, face);
    brute.t = std::numeric_limits<double>::infinity();
    for (uint32_t k = 0; k < w.meshes.size(); ++k)
      for (uint32_t f = 0; f < w.meshes[k].tris.size(); ++f)
        if (M::intersect(line, w.meshes[k].tris[f], 1e-7, brute.t, h)) brute = h, brute_face = rt::pack_face(k, f);
    ASSERT_EQ(found, brute_face != rt::kNoFace) << i;
    if (found) {
      ++hits;
      ASSERT_NEAR(best.t, brute.t, 1e-9 * (1 + brute.t)) << i;
    }
  }
  EXPECT_GT(hits, 2000);
}

}  // namespace
