#pragma once
// One model's whole run: scene -> model world (BSP build) -> optional prepass
// -> render -> PNG, with statistics on stdout and, on request, in JSON.
// Instantiated once per configuration by the small generated file of
// rt_add_model() (raytracer/CMakeLists.txt).
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <limits>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>

#include "app/options.hpp"
#include "app/output_paths.hpp"
#include "assets/error.hpp"
#include "assets/image.hpp"
#include "core/features.hpp"
#include "core/render.hpp"
#include "core/scene.hpp"

namespace rt::app {

inline long long peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return (long long)u.ru_maxrss * 1024;  // Linux: kilobytes
}

// Progress to stderr, only when it is a terminal.
class Progress {
 public:
  Progress(const char* phase, int total, bool enabled) : phase_(phase), total_(total), on_(enabled && isatty(2)) {}
  void operator()(int done) {
    if (!on_) return;
    std::lock_guard<std::mutex> lock(m_);
    int pct = int(100.0 * done / total_);
    if (pct == last_) return;
    last_ = pct;
    int w = 40, filled = w * done / total_;
    std::fprintf(stderr, "\r%-8s [%s%s] %3d%%", phase_, std::string(filled, '#').c_str(),
                 std::string(w - filled, ' ').c_str(), pct);
    if (done == total_) std::fprintf(stderr, "\r%*s\r", w + 16, "");
    std::fflush(stderr);
  }

 private:
  const char* phase_;
  int total_;
  bool on_;
  int last_ = -1;
  std::mutex m_;
};

template <Model M>
int run_model(const Options& o, const Config& config) {
  using clock = std::chrono::steady_clock;
  auto seconds = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  check_output_path("--out", o.out);
  if (!o.stats_json.empty()) {
    check_output_path("--stats-json", o.stats_json);
    if (same_file(o.out, o.stats_json)) throw UsageError("--stats-json: '" + o.stats_json + "' is also --out");
  }
  auto t_start = clock::now();
  SceneDesc desc = parse_scene_file(o.scene);
  check_features(desc);  // a per-scene build refuses a scene that needs more, before any output exists
  check_not_an_input("--out", o.out, desc);
  if (!o.stats_json.empty()) check_not_an_input("--stats-json", o.stats_json, desc);
  // Nothing is replaced until everything has succeeded.
  std::unique_ptr<AtomicFile> png_file = create_output("--out", o.out), json_file;
  if (!o.stats_json.empty()) json_file = create_output("--stats-json", o.stats_json);
  if (o.width > 0) desc.width = o.width, desc.height = o.height;
  if (o.depth >= 0) desc.max_depth = o.depth;
  LoadedScene scene = load_scene(std::move(desc));
  auto t_loaded = clock::now();

  RenderSettings rs;
  rs.width = scene.desc.width;
  rs.height = scene.desc.height;
  rs.max_depth = scene.desc.max_depth;
  rs.build_threads = worker_count(o.threads, std::numeric_limits<int>::max());
  Renderer<M> renderer(scene, rs);
  auto t_built = clock::now();

  int ntiles = int(renderer.tiles().size());
  int threads = worker_count(o.threads, ntiles);
  RayCounts pre_counts;
  double s_prepass = 0;
  if (o.prepass) {
    Progress bar("prepass", ntiles, !o.quiet);
    auto a = clock::now();
    pre_counts = renderer.prepass(threads, std::ref(bar));
    s_prepass = seconds(a, clock::now());
  }
  // The render phase, repeated over the same prepass record until the
  // rendering threads have spent --min-seconds of CPU time: one render
  // without BSP lasts tens of milliseconds, at the machine's noise floor.
  Image image;
  Progress bar("render", ntiles, !o.quiet);
  RayCounts counts;
  int renders = 0;
  double cpu_render = 0;
  auto t_r0 = clock::now();
  do {
    double cpu = 0;
    counts = renderer.render(image, threads, std::ref(bar), &cpu);
    cpu_render += cpu;
    ++renders;
  } while (cpu_render < o.min_seconds);
  auto t_r1 = clock::now();
  write_png(png_file->stream(), o.out, image);
  auto t_end = clock::now();

  double s_load = seconds(t_start, t_loaded), s_build = seconds(t_loaded, t_built);
  double s_render = seconds(t_r0, t_r1) / renders, s_render_cpu = cpu_render / renders;  // per render
  double s_total = seconds(t_start, t_end);
  long long rss = peak_rss_bytes();
  const std::string model(config.model), impl(impl_name(config.impl)), precision(precision_name(config.precision));
  std::printf("model       %s  impl %s  precision %s  threads %d\n", model.c_str(), impl.c_str(), precision.c_str(),
              threads);
  std::printf("image       %dx%d  depth %d  -> %s\n", rs.width, rs.height, rs.max_depth, o.out.c_str());
  std::printf("triangles   %zu  (degenerate dropped: %zu)  meshes %zu\n", scene.triangles(), scene.dropped_total(),
              scene.meshes.size());
  std::printf("rays        %llu  primary %llu  shadow %llu  reflected %llu  refracted %llu\n",
              (unsigned long long)counts.total(), (unsigned long long)counts.primary, (unsigned long long)counts.shadow,
              (unsigned long long)counts.reflected, (unsigned long long)counts.refracted);
  std::printf(
      "seconds     load %.4f  bsp_build %.4f  prepass %.4f  render %.4f (cpu %.4f, per render of %d)  total %.4f\n",
      s_load, s_build, s_prepass, s_render, s_render_cpu, renders, s_total);
  double busy = o.prepass ? s_prepass : s_render;
  std::printf("rays/s      %.0f (%s, %d threads)\n", counts.total() / busy, o.prepass ? "prepass" : "render", threads);
  const auto bytes = renderer.world().scene_bytes();
  std::printf(
      "memory      peak rss %.1f MiB  scene %.1f KiB (triangles %.1f, normals %.1f, spheres %.1f, lights %.1f, "
      "bsp %.1f)%s\n",
      rss / 1048576.0, bytes.total() / 1024.0, bytes.triangles / 1024.0, bytes.normals / 1024.0, bytes.spheres / 1024.0,
      bytes.lights / 1024.0, bytes.tree / 1024.0,
      o.prepass ? ("  prepass record " + std::to_string(renderer.prepass_bytes() / 1024) + " KiB").c_str() : "");
  if (!o.stats_json.empty()) {
    nlohmann::json j;
    j["model"] = model;
    j["impl"] = impl;
    j["precision"] = precision;
    j["width"] = rs.width;
    j["height"] = rs.height;
    j["triangles"] = scene.triangles();
    j["rays"] = counts.total();
    j["rays_by_kind"] = {{"primary", counts.primary},
                         {"shadow", counts.shadow},
                         {"reflected", counts.reflected},
                         {"refracted", counts.refracted}};
    j["threads"] = threads;
    j["prepass"] = o.prepass;
    j["seconds_load"] = s_load;
    j["seconds_bsp_build"] = s_build;
    j["seconds_prepass"] = s_prepass;
    j["seconds_render"] = s_render;
    j["seconds_render_cpu"] = s_render_cpu;
    j["renders"] = renders;
    j["seconds_total"] = s_total;
    j["peak_rss_bytes"] = rss;
    j["scene_bytes"] = bytes.total();
    j["scene_bytes_by_part"] = {{"triangles", bytes.triangles},
                                {"normals", bytes.normals},
                                {"spheres", bytes.spheres},
                                {"lights", bytes.lights},
                                {"tree", bytes.tree}};
    const std::string text = j.dump(2) + "\n";
    if (std::fwrite(text.data(), 1, text.size(), json_file->stream()) != text.size())
      throw std::runtime_error(o.stats_json + ": write error");
    json_file->commit();
  }
  png_file->commit();
  return 0;
}

}  // namespace rt::app
