// record_rays: every ray the render of a scene traces (primary, shadow,
// reflected, refracted), with its first hit, from the 3dla model in double,
// written to a ray file (ray_file.hpp).
//
//   record_rays --scene FILE --out RAYS [--size WxH] [--depth N] [--help] [--version]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "assets/error.hpp"
#include "command.hpp"
#include "models/la3d.hpp"
#include "record.hpp"

int main(int argc, char** argv) {
  using namespace rt::embree_bench;
  std::string scene_file, out, size;
  int width = 0, height = 0, depth = -1;
  five_models::cli::Command cmd(
      "record_rays",
      "Every ray the render of a scene traces, with its first hit, from the 3dla model in double,\n"
      "written to a ray file.");
  cmd.option("--scene", scene_file, "the scene").type_name("FILE").required();
  cmd.option("--out", out, "the ray file to write").type_name("RAYS").required();
  cmd.option("--size", size, "the image size").type_name("WxH").default_str("the scene's");
  cmd.option("--depth", depth, "the recursion depth (N >= 0)").type_name("N").default_str("the scene's").at_least(0);
  if (int status = cmd.parse(argc, argv); status >= 0) return status;
  char rest = 0;
  if (!size.empty() && (std::sscanf(size.c_str(), "%dx%d%c", &width, &height, &rest) != 2 || width <= 0 || height <= 0))
    return cmd.usage_error("--size: expected WxH, got '" + size + "'");
  try {
    rt::SceneDesc desc = rt::parse_scene_file(scene_file);
    if (width > 0) desc.width = width, desc.height = height;
    if (depth >= 0) desc.max_depth = depth;
    rt::LoadedScene scene = rt::load_scene(std::move(desc));
    RecordStats st;
    RayFile f = record_rays<rt::LA3D<double>>(scene, scene_file, &st);
    write_rays(out, f);
    std::printf("scene       %s  %ux%u  depth %d  triangles %zu\n", scene_file.c_str(), f.width, f.height,
                scene.desc.max_depth, scene.triangles());
    std::printf("rays        %zu  primary %llu  shadow %llu  reflected %llu  refracted %llu  (with a hit: %llu)\n",
                f.rays.size(), (unsigned long long)st.by_kind[0], (unsigned long long)st.by_kind[1],
                (unsigned long long)st.by_kind[2], (unsigned long long)st.by_kind[3], (unsigned long long)st.hits);
    std::printf("file        %s  (%zu bytes)\n", out.c_str(), 32 + f.scene.size() + f.rays.size() * sizeof(RayRecord));
    if (st.shadow_verdicts_inconsistent) {
      std::fprintf(stderr, "record_rays: %llu shadow rays: any-hit and nearest-hit queries disagree\n",
                   (unsigned long long)st.shadow_verdicts_inconsistent);
      return 1;
    }
    return 0;
  } catch (const rt::InputError& e) {
    std::fprintf(stderr, "record_rays: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "record_rays: error: %s\n", e.what());
    return 1;
  }
}
