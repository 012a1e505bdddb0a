// make_textures: writes the scene's procedural textures as PNG files.
//   make_textures --out DIR [--size N]
// Exit status: 0 on success, 2 for bad arguments, 1 when a file cannot be written.
#include <charconv>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "assets/image.hpp"
#include "assets/procedural.hpp"

namespace {

constexpr int default_size = 512;
constexpr int max_size = 8192;

int usage(const std::string& problem) {
  std::fprintf(stderr,
               "make_textures: %s\n"
               "usage: make_textures --out DIR [--size N]\n"
               "  writes DIR/wood.png, DIR/wood_bump.png, DIR/teapot.png, DIR/teapot_bump.png\n"
               "  (N x N pixels, default %d, 1..%d); DIR is created if missing\n",
               problem.c_str(), default_size, max_size);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir;
  int size = default_size;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      usage("procedural textures for the benchmark scene");
      return 0;
    }
    if (arg != "--out" && arg != "--size") return usage("unknown argument '" + std::string(arg) + "'");
    if (i + 1 >= argc) return usage(std::string(arg) + " needs a value");
    const std::string_view value = argv[++i];
    if (arg == "--out") {
      out_dir = value;
    } else {
      const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), size);
      if (ec != std::errc() || end != value.data() + value.size() || size < 1 || size > max_size)
        return usage("--size must be an integer from 1 to " + std::to_string(max_size) + ", got '" +
                     std::string(value) + "'");
    }
  }
  if (out_dir.empty()) return usage("--out DIR is required");

  try {
    std::filesystem::create_directories(out_dir);
    for (const rt::ProceduralTexture& texture : rt::procedural_textures()) {
      const std::string path = (std::filesystem::path(out_dir) / texture.file_name).string();
      rt::write_png(path, texture.make(size));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_textures: %s\n", e.what());
    return 1;
  }
  return 0;
}
