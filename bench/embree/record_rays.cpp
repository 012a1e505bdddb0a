// record_rays: every ray the render of a scene traces (primary, shadow,
// reflected, refracted), with its first hit, from the 3dla model in double,
// written to a ray file (ray_file.hpp).
//
//   record_rays --scene FILE --out RAYS [--size WxH] [--depth N]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "assets/error.hpp"
#include "models/la3d.hpp"
#include "record.hpp"

namespace {

int usage(const char* msg) {
  std::fprintf(stderr, "record_rays: error: %s\nusage: record_rays --scene FILE --out RAYS [--size WxH] [--depth N]\n", msg);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace rt::embree_bench;
  std::string scene_file, out;
  int width = 0, height = 0, depth = -1;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if (a == "--scene") {
      const char* v = value();
      if (!v) return usage("--scene needs a file");
      scene_file = v;
    } else if (a == "--out") {
      const char* v = value();
      if (!v) return usage("--out needs a file");
      out = v;
    } else if (a == "--size") {
      const char* v = value();
      if (!v || std::sscanf(v, "%dx%d", &width, &height) != 2 || width <= 0 || height <= 0)
        return usage("--size: expected WxH");
    } else if (a == "--depth") {
      const char* v = value();
      if (!v || std::sscanf(v, "%d", &depth) != 1 || depth < 0) return usage("--depth: expected N >= 0");
    } else if (a == "--help" || a == "-h") {
      std::printf("usage: record_rays --scene FILE --out RAYS [--size WxH] [--depth N]\n");
      return 0;
    } else {
      return usage(("unknown option '" + a + "'").c_str());
    }
  }
  if (scene_file.empty()) return usage("--scene FILE is required");
  if (out.empty()) return usage("--out RAYS is required");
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
