// make_textures: writes the scene's procedural textures as PNG files.
//   make_textures --out DIR [--size N] [--help] [--version]
// Exit status: 0 on success, 2 for bad arguments, 1 when a file cannot be written.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "assets/image.hpp"
#include "assets/procedural.hpp"
#include "command.hpp"

int main(int argc, char** argv) {
  std::string out_dir;
  int size = 512;
  five_models::cli::Command cmd("make_textures",
                                "Writes the benchmark scene's procedural textures: DIR/wood.png, DIR/wood_bump.png,\n"
                                "DIR/teapot.png, DIR/teapot_bump.png (DIR is created if missing). Exit status 0 ok,\n"
                                "1 when a file cannot be written, 2 bad command line.");
  cmd.option("--out", out_dir, "the directory to write").type_name("DIR").required();
  cmd.option("--size", size, "N x N pixels (1..8192)").type_name("N").between(1, 8192).capture_default();
  if (int status = cmd.parse(argc, argv); status >= 0) return status;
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
