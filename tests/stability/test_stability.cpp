// The stability suite's invariants, asserted for every
// configuration: each stiff case of bench/stability/cases.hpp holds its
// invariants (where a float model cannot, the case checks its stated
// limit instead); no render has a NaN or Inf however far or however large
// or small the scene; and each double model renders one scene to the same
// image at scales 1e-6, 1 and 1e6 (the local frame, core/scene.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "accuracy.hpp"
#include "cases.hpp"
#include "reference.hpp"
#include "scene_transform.hpp"
#include "tools/image_compare.hpp"

namespace {

using namespace rt;
using namespace rt::stability;

Configs& configs() {
  static Configs all = [] {
    Configs c;
    c.push_back(accuracy::make_reference());
    for (auto& k : accuracy::sorted_configs()) c.push_back(std::move(k));
    return c;
  }();
  return all;
}

void expect_invariants(const CaseResult& r) {
  ASSERT_EQ(r.rows.size(), configs().size());
  for (const CaseRow& row : r.rows)
    for (const std::string& v : row.violations) ADD_FAILURE() << r.name << ", " << row.info.label() << ": " << v;
}

TEST(Stability, GrazingAndParallelRays) { expect_invariants(grazing_rays(configs())); }
TEST(Stability, NoLeaksThroughSharedEdgesInDouble) { expect_invariants(shared_edges(configs())); }
TEST(Stability, DegenerateTrianglesNeverHit) { expect_invariants(degenerate_triangles(configs())); }
TEST(Stability, Spheres) { expect_invariants(spheres(configs())); }
TEST(Stability, TotalInternalReflectionAndTheSlab) { expect_invariants(refraction(configs())); }
// 20000 compositions here (the tool runs 10^6): the renormalized chains' bound holds at any length.
TEST(Stability, LongChainsOfMotions) { expect_invariants(motion_chains(configs(), 20000)); }
TEST(Stability, DeepRecursion) { expect_invariants(deep_recursion(configs())); }

// The cases' checks are not vacuous: a case finds what it looks for.
TEST(Stability, CasesCountWhatTheyCheck) {
  Configs one;
  one.push_back(accuracy::make_reference());
  CaseResult edges = shared_edges(one);
  ASSERT_EQ(edges.rows.size(), 1u);
  EXPECT_GT(edges.rows[0].values[0], 500);  // rays
  CaseResult tir = refraction(one);
  EXPECT_EQ(tir.rows[0].values[2], 0);  // wrong TIR
  EXPECT_LT(tir.rows[0].values[4], 1e-12);
}

LoadedScene small_scene() {
  SceneDesc d = parse_scene_file(std::string(RT_TEST_DATA_DIR) + "/small.scene");
  d.width = 32, d.height = 24;
  return load_scene(std::move(d));
}

Image render(accuracy::Config& c, const LoadedScene& s) {
  RenderSettings rs;
  rs.width = s.desc.width, rs.height = s.desc.height, rs.max_depth = s.desc.max_depth;
  c.build(s, rs);
  Image im;
  c.render(im);
  c.release();
  return im;
}

TEST(Stability, NoNanOrInfFarAwayOrAtExtremeScales) {
  LoadedScene base = small_scene();
  for (auto [scale, offset] : {std::pair{1.0, 1e12}, {1e-12, 0.0}, {1e12, 0.0}, {1e-9, 1e-3}}) {
    LoadedScene s = moved(base, scale, {offset, -offset, offset});
    for (auto& c : configs()) {
      Image im = render(*c, s);
      std::size_t bad = 0;
      for (float v : im.rgb) bad += !std::isfinite(v);
      EXPECT_EQ(bad, 0u) << c->info().label() << " at scale " << scale << ", offset " << offset;
    }
  }
}

TEST(Stability, OneImageAtScalesOneMillionthOneAndOneMillion) {
  LoadedScene base = small_scene();
  for (auto& c : configs()) {
    if (c->info().precision == rt::Precision::f32) continue;
    Image one = render(*c, base);
    for (double scale : {1e-6, 1e6}) {
      Image other = render(*c, moved(base, scale, {0, 0, 0}));
      ImageDiff d = compare_images(one, other);
      EXPECT_EQ(d.max_abs_diff, 0) << c->info().label() << " at scale " << scale << ": " << d.mean_abs_diff
                                   << "/255 on average";
    }
  }
}

}  // namespace
