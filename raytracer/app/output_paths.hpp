#pragma once
// The checks on the output paths (--out, --stats-json), made before any
// work, and their temporary files: each output is written through an
// AtomicFile, created before the render (which proves the directory
// writable) and renamed only after everything has succeeded.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/options.hpp"
#include "assets/atomic_file.hpp"
#include "core/scene.hpp"

namespace rt::app {

inline bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

// The directory exists; the path is not a directory, and if it exists it is
// a regular file (renaming over a device or a link's target is not an output).
inline void check_output_path(const std::string& flag, const std::string& out) {
  namespace fs = std::filesystem;
  fs::path p(out);
  fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw UsageError(flag + ": directory '" + dir.string() + "' does not exist");
  const fs::file_status st = fs::symlink_status(p, ec);
  if (fs::is_directory(st)) throw UsageError(flag + ": '" + out + "' is a directory");
  if (fs::exists(st) && !fs::is_regular_file(st))
    throw UsageError(flag + ": '" + out + "' exists and is not a regular file");
}

// An output must not replace a file the scene reads.
inline void check_not_an_input(const std::string& flag, const std::string& out, const SceneDesc& scene) {
  std::vector<std::string> inputs{scene.file};
  for (const ObjectDesc& o : scene.objects)
    if (!o.mesh.file.empty()) inputs.push_back(o.mesh.file);
  for (const MaterialDesc& m : scene.materials) inputs.push_back(m.texture), inputs.push_back(m.bump);
  for (const std::string& in : inputs)
    if (!in.empty() && same_file(out, in))
      throw UsageError(flag + ": '" + out + "' is an input of the scene ('" + in + "')");
}

inline std::unique_ptr<AtomicFile> create_output(const std::string& flag, const std::string& out) {
  try {
    return std::make_unique<AtomicFile>(out);
  } catch (const std::runtime_error& e) {
    throw UsageError(flag + ": " + e.what());
  }
}

}  // namespace rt::app
