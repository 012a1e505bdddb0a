#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "assets/bezier_patches.hpp"
#include "assets/error.hpp"
#include "assets/primitives.hpp"
#include "test_support.hpp"

namespace rt {
namespace {

const std::string teapot_file = test::scene_data("teapot.bpt");

TEST(Teapot, DataFileHas32Patches) {
  const auto patches = read_bezier_patches(teapot_file);
  EXPECT_EQ(patches.size(), 32u);
  // Newell's z-up data stands on z = 0 and its lid knob reaches 3.15.
  double zmin = 1e9, zmax = -1e9;
  for (const auto& patch : patches)
    for (const Vec3d& p : patch) zmin = std::min(zmin, p[2]), zmax = std::max(zmax, p[2]);
  EXPECT_EQ(zmin, 0.0);
  EXPECT_EQ(zmax, 3.15);
}

TEST(Teapot, TriangleCountsFollowTheSubdivision) {
  // n = 1 is the exception: the spout tip's four corners then lie on one line.
  for (int n : {2, 4, 10}) {
    Mesh teapot = make_teapot(teapot_file, n);
    EXPECT_EQ(teapot.triangles.size(), std::size_t(64 * n * n)) << "subdivisions " << n;
    EXPECT_EQ(teapot.positions.size(), std::size_t(32 * (n + 1) * (n + 1)));
    // The 8 patches with a collapsed row (4 lid, 4 bottom) lose one triangle per quad there.
    EXPECT_EQ(drop_degenerate_triangles(teapot), std::size_t(8 * n)) << "subdivisions " << n;
  }
}

TEST(Teapot, NoZeroAreaTrianglesAfterDropping) {
  Mesh teapot = make_teapot(teapot_file, 10);
  drop_degenerate_triangles(teapot);
  EXPECT_EQ(teapot.triangles.size(), 6320u);
  double longest = 0;
  for (const Vec3d& p : teapot.positions) longest = std::max({longest, std::abs(p[0]), std::abs(p[1])});
  for (const auto& t : teapot.triangles) ASSERT_GT(triangle_double_area(teapot, t), 1e-10 * longest * longest);
  test::expect_well_formed(teapot);
}

TEST(Teapot, BoundingBoxIsNewellsInYUp) {
  const Mesh teapot = make_teapot(teapot_file, 10);
  Vec3d lo{1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9};
  for (const Vec3d& p : teapot.positions)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  EXPECT_NEAR(lo[0], -3.0, 0.05);        // handle
  EXPECT_NEAR(hi[0], 3.43, 0.05);        // spout tip
  EXPECT_NEAR(hi[0] - lo[0], 6.4, 0.1);  // about 6.4 wide
  EXPECT_NEAR(lo[1], 0.0, 1e-9);         // stands on y = 0
  EXPECT_NEAR(hi[1], 3.15, 1e-9);        // lid knob
  EXPECT_NEAR(lo[2], -2.0, 2e-3);        // body radius 2
  EXPECT_NEAR(hi[2], 2.0, 2e-3);
}

TEST(Teapot, PoleNormalsPointAlongTheAxis) {
  const Mesh teapot = make_teapot(teapot_file, 6);
  for (std::size_t v = 0; v < teapot.positions.size(); ++v) {
    const Vec3d& p = teapot.positions[v];
    if (std::abs(p[0]) > 1e-9 || std::abs(p[2]) > 1e-9) continue;
    if (std::abs(p[1] - 3.15) < 1e-9) {
      EXPECT_GT(teapot.normals[v][1], 0.99);  // lid knob top
    } else if (std::abs(p[1]) < 1e-9) {
      EXPECT_LT(teapot.normals[v][1], -0.99);  // bottom centre
    }
  }
}

// Rewrites teapot.bpt with one line replaced; returns the new file and that line's number.
std::string corrupt_line(const test::ScratchDir& dir, const std::string& starting_with, const std::string& replacement,
                         int& line_number) {
  std::ifstream in(teapot_file);
  std::ostringstream out;
  std::string line;
  line_number = 0;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line_number == 0 && line.rfind(starting_with, 0) == 0) {
      line = replacement;
      line_number = n;
    }
    out << line << '\n';
  }
  return dir.write("bad.bpt", out.str());
}

void expect_error_at(const std::string& path, int line, const std::string& fragment) {
  try {
    read_bezier_patches(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ":" + std::to_string(line) + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(Teapot, MalformedFilesNameFileAndLine) {
  test::ScratchDir dir;
  int line = 0;
  std::string path = corrupt_line(dir, "4 17 18", "4 17 18 19", line);
  expect_error_at(path, line, "expected 16");
  path = corrupt_line(dir, "0.0 -1.4 2.4", "0.0 -1.4 oops", line);
  expect_error_at(path, line, "three numbers");
  path = corrupt_line(dir, "19 29 30", "19 29 30 31 22 32 33 34 25 35 36 37 28 38 39 400", line);
  expect_error_at(path, line, "outside 1..306");
  path = corrupt_line(dir, "32", "thirty-two", line);
  expect_error_at(path, line, "patch count");
}

TEST(Teapot, TruncatedAndMissingFiles) {
  test::ScratchDir dir;
  const std::string path = dir.write("short.bpt", "# a comment\n1\n1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1\n2\n0 0 0\n");
  expect_error_at(path, 5, "unexpected end of file");
  EXPECT_THROW(make_teapot(dir.file("absent.bpt"), 4), InputError);
}

}  // namespace
}  // namespace rt
