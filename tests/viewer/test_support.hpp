// Shared by the viewer tests: temporary folders, the threads of this process,
// the command-line render to compare with.
#pragma once
#include <dirent.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../gaigen/run_command.hpp"
#include "app/config.hpp"

namespace viewer_test {

// The models the tests use, by role, from the registry: the last model on a
// generated algebra, and the first model without one that is not the baseline
// (or else the baseline).
inline std::string ga_model() {
  std::string out;
  for (const rt::ModelInfo& m : rt::models())
    if (m.has_impls()) out = m.name;
  return out;
}
inline std::string plain_model() {
  for (const rt::ModelInfo& m : rt::models())
    if (!m.has_impls() && !m.baseline) return std::string(m.name);
  return std::string(rt::baseline_model().name);
}

// A fresh folder under the build tree, removed first if it exists.
inline std::filesystem::path fresh_dir(const std::string& name) {
  std::filesystem::path p = std::filesystem::path(VIEWER_TEST_OUT) / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

// The threads of this process now (/proc/self/task).
inline int thread_count() {
  int n = 0;
  if (DIR* d = opendir("/proc/self/task")) {
    while (dirent* e = readdir(d))
      if (e->d_name[0] != '.') ++n;
    closedir(d);
  }
  return n;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline const std::string kSmallScene = std::string(RT_TEST_DATA_DIR) + "/small.scene";

// Renders `scene` with the raytrace command and returns the PNG's path.
inline std::string command_line_render(const std::string& scene, const std::string& args, const std::string& name) {
  std::string out = (fresh_dir(name) / "cli.png").string();
  Outcome r = run_command(std::string(RAYTRACE_EXE) + " --scene " + scene + " --out " + out + " --quiet " + args);
  if (r.status != 0) return "raytrace failed: " + r.output;
  return out;
}

}  // namespace viewer_test
