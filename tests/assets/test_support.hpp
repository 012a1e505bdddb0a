#pragma once
// Shared helpers for the asset tests: scratch directories and mesh checks.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <unistd.h>

#include "assets/detail/vec_ops.hpp"
#include "assets/mesh.hpp"

namespace rt::test {

// A fresh directory under the system temp dir, removed with everything in it.
class ScratchDir {
 public:
  ScratchDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("rt_assets_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
    return file(name);
  }

 private:
  std::filesystem::path path_;
};

inline std::string scene_data(const std::string& name) { return std::string(RT_TEST_SCENE_DATA_DIR) + "/" + name; }

// Counts, per undirected edge, the triangles using it, with vertices welded by
// position (seams and creases duplicate vertices at one place). A closed
// surface has every count equal to two.
inline std::map<std::pair<std::array<long long, 3>, std::array<long long, 3>>, int> edge_use_by_position(
    const Mesh& mesh) {
  auto key = [&](uint32_t v) {
    const Vec3d& p = mesh.positions[v];
    constexpr double grid = 1e7;
    return std::array<long long, 3>{std::llround(p[0] * grid), std::llround(p[1] * grid), std::llround(p[2] * grid)};
  };
  std::map<std::pair<std::array<long long, 3>, std::array<long long, 3>>, int> use;
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) {
      auto a = key(t[e]), b = key(t[(e + 1) % 3]);
      if (b < a) std::swap(a, b);
      ++use[{a, b}];
    }
  return use;
}

inline void expect_closed(const Mesh& mesh) {
  int open_edges = 0;
  for (const auto& [edge, count] : edge_use_by_position(mesh))
    if (count != 2) ++open_edges;
  EXPECT_EQ(open_edges, 0) << "edges not shared by exactly two triangles";
}

inline Vec3d face_normal(const Mesh& mesh, const std::array<uint32_t, 3>& t) {
  const Vec3d &a = mesh.positions[t[0]], &b = mesh.positions[t[1]], &c = mesh.positions[t[2]];
  return detail::cross(detail::sub(b, a), detail::sub(c, a));
}

// Arrays consistent, normals unit, and each triangle's winding agreeing with
// its vertex normals (counter-clockwise seen from the side they face).
inline void expect_well_formed(const Mesh& mesh) {
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  ASSERT_EQ(mesh.uvs.size(), mesh.positions.size());
  for (const Vec3d& n : mesh.normals) ASSERT_NEAR(detail::length(n), 1.0, 1e-9);
  int disagreeing = 0;
  for (const auto& t : mesh.triangles) {
    for (uint32_t v : t) ASSERT_LT(v, mesh.positions.size());
    const Vec3d n = face_normal(mesh, t);
    for (uint32_t v : t)
      if (detail::dot(n, mesh.normals[v]) <= 0) ++disagreeing;
  }
  EXPECT_EQ(disagreeing, 0) << "triangle windings against their vertex normals";
}

}  // namespace rt::test
