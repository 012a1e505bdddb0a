// The Embree comparison on tests/raytracer/data/small.scene: the recording
// (every ray of the render, through the renderer's observer) is complete and
// leaves the image alone, round-trips through the ray file, and replayed
// through 3dla's traversal agrees with its own recording and with Embree 3 on
// the first triangle, except at ties.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "compare.hpp"
#include "core/render.hpp"
#include "embree_scene.hpp"
#include "instances/3dla.hpp"
#include "ray_file.hpp"
#include "record.hpp"
#include "replay.hpp"

namespace {

using namespace rt::embree_bench;
using M = rt::LA3D<double>;

const std::string kScene = std::string(RT_TEST_DATA_DIR) + "/small.scene";

const rt::LoadedScene& scene() {
  static rt::LoadedScene s = rt::load_scene(rt::parse_scene_file(kScene));
  return s;
}

const RayFile& recording() {
  static RayFile f = record_rays<M>(scene(), kScene);
  return f;
}

std::string temp_path(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("embree_test_") + std::to_string(::getpid()) + name))
      .string();
}

bool same_bytes(const RayRecord& a, const RayRecord& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Record, EveryRayOfTheRenderInSpawnOrder) {
  rt::RenderSettings rs;
  rs.width = scene().desc.width;
  rs.height = scene().desc.height;
  rs.max_depth = scene().desc.max_depth;
  rt::Renderer<M> r(scene(), rs);
  rt::Image rendered;
  rt::RayCounts c = r.render(rendered, 1);
  const RayFile& f = recording();
  ASSERT_EQ(f.rays.size(), c.total());
  uint64_t by_kind[4] = {0, 0, 0, 0};
  for (const RayRecord& x : f.rays) {
    ASSERT_LT(x.kind, 4);
    ++by_kind[x.kind];
    double n =
        std::sqrt(x.direction[0] * x.direction[0] + x.direction[1] * x.direction[1] + x.direction[2] * x.direction[2]);
    EXPECT_NEAR(n, 1, 1e-12);
    EXPECT_GT(x.tmin, 0);
    EXPECT_EQ(x.kind == kShadow, std::isfinite(x.tmax));
    EXPECT_EQ(x.kind == kPrimary, x.skip_mesh < 0);  // secondary rays skip the face they leave
    EXPECT_EQ(x.mesh < 0, std::isinf(x.t));
    if (x.mesh >= 0) {
      EXPECT_TRUE(x.t > x.tmin && x.t < x.tmax);
    }
  }
  EXPECT_EQ(by_kind[kPrimary], c.primary);
  EXPECT_EQ(by_kind[kShadow], c.shadow);
  EXPECT_EQ(by_kind[kReflected], c.reflected);
  EXPECT_EQ(by_kind[kRefracted], c.refracted);
  EXPECT_GT(c.refracted, 0u);
  EXPECT_EQ(f.rays.front().kind, kPrimary);
  // Observing renders the same image.
  RecordStats st;
  std::vector<RayRecord> again;
  Recorder<M> rec(r.world(), again, st);
  rt::Image observed;
  r.observe(rec, &observed);
  EXPECT_EQ(observed.rgb, rendered.rgb);
  EXPECT_EQ(st.shadow_verdicts_inconsistent, 0u);
  ASSERT_EQ(again.size(), f.rays.size());
  for (std::size_t i = 0; i < again.size(); ++i) ASSERT_TRUE(same_bytes(again[i], f.rays[i])) << i;
}

TEST(RayFile, RoundTrips) {
  const RayFile& f = recording();
  std::string path = temp_path("rays.bin");
  write_rays(path, f);
  EXPECT_EQ(std::filesystem::file_size(path), 32 + f.scene.size() + 96 * f.rays.size());
  RayFile g = read_rays(path);
  EXPECT_EQ(g.scene, f.scene);
  EXPECT_EQ(g.width, f.width);
  EXPECT_EQ(g.height, f.height);
  EXPECT_EQ(g.width, 64u);
  ASSERT_EQ(g.rays.size(), f.rays.size());
  for (std::size_t i = 0; i < g.rays.size(); ++i) ASSERT_TRUE(same_bytes(g.rays[i], f.rays[i])) << i;

  // A truncated file and a file that is not a ray file are errors.
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 8);
  EXPECT_THROW(read_rays(path), std::runtime_error);
  {
    std::ofstream o(path, std::ios::binary | std::ios::trunc);
    o << "not a ray file, not at all, no.............";
  }
  EXPECT_THROW(read_rays(path), std::runtime_error);
  std::filesystem::remove(path);
  EXPECT_THROW(read_rays(path), std::runtime_error);
}

TEST(Replay, ThreeDlaAgreesWithItsRecordingAndWithEmbree) {
  const RayFile& f = recording();
  ModelReplayT<M> model(scene());
  std::vector<Answer> am;
  model.trace(f.rays, am);
  Tolerances tol = default_tolerances(model.scene_radius(), false);

  // Against its own recording (made from the same lines, rebuilt from plain numbers).
  Agreement self = compare(f.rays, am, recorded_answers(f.rays), model.vertices(), tol);
  EXPECT_EQ(self.mismatches, 0u) << (self.examples.empty() ? "" : self.examples[0]);
  EXPECT_EQ(self.same_t_off, 0u);
  EXPECT_GE(self.same, f.rays.size() * 999 / 1000);

  // Against Embree on the same triangles.
  EmbreeDevice device("threads=1");
  EmbreeScene es(device, model.vertices());
  std::vector<Answer> ae;
  es.trace(f.rays, ae);
  Agreement g = compare(f.rays, am, ae, model.vertices(), tol);
  EXPECT_EQ(g.mismatches, 0u) << (g.examples.empty() ? "" : g.examples[0]);
  EXPECT_EQ(g.same_t_off, 0u) << "max |dt| " << g.max_dt;
  EXPECT_EQ(g.same + g.coplanar_ties + g.edge_ties + g.bound_ties, g.rays);
  EXPECT_GE(g.same, f.rays.size() * 99 / 100);
  EXPECT_GT(g.hits_b, f.rays.size() / 2);
  EXPECT_LE(g.max_dt, tol.t);

  // The robust Embree scene agrees too.
  EmbreeScene robust(device, model.vertices(), true);
  robust.trace(f.rays, ae);
  Agreement gr = compare(f.rays, am, ae, model.vertices(), tol);
  EXPECT_EQ(gr.mismatches, 0u) << (gr.examples.empty() ? "" : gr.examples[0]);
}

TEST(Replay, SkippedFaceIsSkippedByEmbree) {
  // A secondary ray that leaves a face is never reported as hitting it.
  const RayFile& f = recording();
  ModelReplayT<M> model(scene());
  EmbreeDevice device("threads=1");
  EmbreeScene es(device, model.vertices());
  std::vector<Answer> ae;
  es.trace(f.rays, ae);
  for (std::size_t i = 0; i < f.rays.size(); ++i) {
    const RayRecord& r = f.rays[i];
    if (r.skip_mesh < 0) continue;
    ASSERT_NE(ae[i].face, (uint32_t(r.skip_mesh) << 24) | uint32_t(r.skip_tri)) << i;
  }
}

// The classifier on a unit square in z = 0 made of two triangles sharing the
// diagonal (mesh 0), and a copy of the first triangle (mesh 1).
TEST(Compare, TellsTiesFromMismatches) {
  MeshVertices square{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}}};
  MeshVertices copy{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, {{0, 1, 2}}};
  std::vector<MeshVertices> geometry{square, copy};
  auto ray = [](double x, double y, double tmin = 1e-6, double tmax = std::numeric_limits<double>::infinity()) {
    RayRecord r{};
    r.origin[0] = x, r.origin[1] = y, r.origin[2] = 1;
    r.direction[2] = -1;
    r.tmin = tmin, r.tmax = tmax;
    return r;
  };
  const uint32_t tri0 = 0, tri1 = 1, copy0 = 1u << 24, none = rt::kNoFace;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<RayRecord> rays;
  std::vector<Answer> a, b;
  auto add = [&](RayRecord r, Answer x, Answer y) { rays.push_back(r), a.push_back(x), b.push_back(y); };
  add(ray(0.8, 0.2), {tri0, 1}, {tri0, 1 + 1e-9});       // same
  add(ray(0.8, 0.2), {tri0, 1}, {tri0, 1.01});           // same, t off
  add(ray(0.5, 0.5), {tri0, 1}, {tri1, 1});              // on the shared diagonal: edge tie
  add(ray(1 - 1e-8, 0.5), {tri0, 1}, {none, inf});       // grazing the square's edge: edge tie
  add(ray(0.8, 0.2, 1 - 1e-9), {tri0, 1}, {none, inf});  // t at tmin: bound tie
  add(ray(0.8, 0.2), {tri0, 1}, {copy0, 1});             // two surfaces in one place: coplanar tie
  add(ray(0.8, 0.2), {tri0, 1}, {tri1, 1});              // tri1 is not hit there: mismatch
  add(ray(0.8, 0.2), {tri0, 1}, {none, inf});            // a clear hit missed: mismatch
  add(ray(0.8, 0.2), {tri0, 1}, {tri0, 1}), add(ray(2, 2), {none, inf}, {none, inf});  // same, same
  add(ray(2, 2), {none, inf}, {tri0, 1});  // a hit outside its triangle: mismatch
  Agreement g = compare(rays, a, b, geometry, {1e-6, 1e-6}, 10);
  EXPECT_EQ(g.rays, 11u);
  EXPECT_EQ(g.same, 4u);
  EXPECT_EQ(g.same_t_off, 1u);
  EXPECT_EQ(g.edge_ties, 2u);
  EXPECT_EQ(g.bound_ties, 1u);
  EXPECT_EQ(g.coplanar_ties, 1u);
  EXPECT_EQ(g.mismatches, 3u);
  EXPECT_EQ(g.examples.size(), 3u);
  EXPECT_NEAR(g.max_dt, 0.01, 1e-12);
}

}  // namespace
