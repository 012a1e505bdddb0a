// scaling: how the cost of finding the first hit grows with the work, for 3dla double, every GA model specialized
// double, and Embree 3:
//  * triangles: Newell's teapot tessellated at 4 .. 125 subdivisions per
//    patch side (32 patches, 2 s^2 triangles each: 10^3 .. 10^6), the world
//    and its trees built (seconds, the trees' bytes: per triangle, and
//    Embree's as its memory monitor counts them), primary rays of a 320x240
//    view framing the teapot replayed (Mrays/s), the line-triangle tests per
//    ray (3dla's counted traversal; the trees are the same in every model up
//    to rounding), and the tree build alone on 1 and 2 threads beside
//    Embree's on 1 and 2;
//    and the same for a real mesh, scenes/engine.scene's (skipped, saying so,
//    without Debian's assimp-testmodels);
//  * pixels: the paper-sized teapot (8 subdivisions) at 160x120 .. 1280x960;
//  * threads: 1 and 2, the rays split by alternate rows, at 640x480.
// Rays per second by the thread's CPU time (one thread) or the wall clock
// (two), the median of 5 passes alternated over the engines (triangles) or of
// 3 (pixels, threads); beside them each engine's time per ray over 3dla's.
// Writes a markdown report and a log-log plot.
//
//   scaling [--markdown FILE] [--plot FILE] [--min-subdivisions N] [--max-subdivisions N]
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "assets/detail/vec_ops.hpp"
#include "command.hpp"
#include "core/bsp_build.hpp"
#include "core/scene.hpp"
#include "embree_scene.hpp"
#include "ray_file.hpp"
#include "replay.hpp"
#include "traversal_stats.hpp"

namespace {

using namespace rt;
using namespace rt::embree_bench;
namespace fs = std::filesystem;

double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
double wall_now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// The teapot scene at `subdivisions` per patch side (one object, one light).
LoadedScene teapot_scene(int subdivisions) {
  std::ostringstream s;
  s << "image 320 240\ncamera\n  position 0 3 8\n  look_at 0 1 0\nend\nlight\n  position 5 8 5\nend\n"
    << "material m\nend\nobject teapot\n  teapot data/teapot.bpt " << subdivisions << "\n  material m\nend\n";
  return load_scene(parse_scene(s.str(), std::string(RT_SOURCE_ROOT) + "/scenes/scaling.scene"));
}

// Primary rays of a w x h view of the mesh's box (in the world's frame),
// from outside it, looking at its centre, the box filling the view.
std::vector<RayRecord> view_rays(const std::vector<MeshVertices>& meshes, int w, int h) {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& m : meshes)
    for (const auto& p : m.positions)
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  double c[3], r = 0;
  for (int k = 0; k < 3; ++k) c[k] = (lo[k] + hi[k]) / 2, r += (hi[k] - lo[k]) * (hi[k] - lo[k]) / 4;
  r = std::sqrt(r);
  // Eye on (0.4, 0.5, 1) from the centre at 2.5 radii; right = up x back, up = back x right.
  Vec3d back{0.4, 0.5, 1};
  const double bl = std::hypot(back[0], back[1], back[2]);
  for (double& x : back) x /= bl;
  Vec3d right{back[2], 0, -back[0]};
  const double rl = std::hypot(right[0], right[2]);
  for (double& x : right) x /= rl;
  const Vec3d up = detail::cross(back, right);
  double eye[3], half = 0.45;  // tan of half the field of view: the box's sphere fills it
  for (int k = 0; k < 3; ++k) eye[k] = c[k] + 2.5 * r * back[k];
  std::vector<RayRecord> rays;
  rays.reserve(std::size_t(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double sx = (2 * (x + 0.5) / w - 1) * half * w / h, sy = (1 - 2 * (y + 0.5) / h) * half;
      RayRecord rec{};
      for (int k = 0; k < 3; ++k) {
        rec.origin[k] = eye[k];
        rec.direction[k] = sx * right[k] + sy * up[k] - back[k];
      }
      rec.tmin = 0;
      rec.tmax = std::numeric_limits<double>::infinity();
      rec.skip_mesh = rec.skip_tri = -1;
      rec.kind = kPrimary;
      rays.push_back(rec);
    }
  return rays;
}

// Mrays/s of trace(rays) on `threads` threads (alternate rows), the median of 3 passes.
// wall: time by the wall clock even on one thread (to compare with two).
template <class Trace>
double mrays(const std::vector<RayRecord>& rays, int width, int threads, Trace&& trace, bool wall = false) {
  std::vector<std::vector<RayRecord>> part(threads);
  for (std::size_t i = 0; i < rays.size(); ++i) part[(i / width) % threads].push_back(rays[i]);
  std::vector<double> times;
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<std::vector<Answer>> out(threads);
    double t;
    if (threads == 1 && !wall) {
      double a = cpu_now();
      trace(part[0], out[0]);
      t = cpu_now() - a;
    } else {
      double a = wall_now();
      std::vector<std::thread> pool;
      for (int k = 0; k < threads; ++k) pool.emplace_back([&, k] { trace(part[k], out[k]); });
      for (auto& th : pool) th.join();
      t = wall_now() - a;
    }
    times.push_back(t);
  }
  return double(rays.size()) / median(times) / 1e6;
}

struct Engine {
  std::string name;
  const ModelConfig* config = nullptr;  // null: Embree
};

struct SizeRow {
  std::string label;  // the teapot's subdivisions, or the real mesh's scene
  int subdivisions = 0;
  std::size_t triangles = 0;
  double tests_per_ray = 0, crossings_per_ray = 0;
  std::vector<double> build_s, mrays;  // per engine
  // Per engine: time per ray over the baseline's, the median (min, max) of the passes' ratios.
  std::vector<double> ratio, ratio_lo, ratio_hi;
  std::vector<std::size_t> bytes;           // per engine: the trees' (models), the scene's (Embree)
  double tree_s[2] = {}, embree_s[2] = {};  // the tree build alone (double) and Embree's, on 1 and 2 threads
};

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// How far y / g(n) strays over the sizes: max / min of the ratio.
double spread(const std::vector<SizeRow>& rows, const std::function<double(const SizeRow&)>& ratio) {
  double lo = 1e300, hi = 0;
  for (const auto& r : rows) lo = std::min(lo, ratio(r)), hi = std::max(hi, ratio(r));
  return hi / lo;
}

// The baseline's double configuration: "3dla-double".
std::string baseline_double() { return Config{baseline_model().name, std::nullopt, Precision::f64}.name(); }

// The engines measured: the baseline in double, every specialized model in double, Embree.
std::vector<Engine> engines_measured() {
  std::vector<Engine> engines;
  for (const ModelConfig& c : model_configs())
    if (c.config.precision == Precision::f64 &&
        (c.config.impl == Impl::specialized || c.config.name() == baseline_double()))
      engines.push_back({c.config.name(), &c});
  engines.push_back({"embree", nullptr});
  return engines;
}

// The triangles' corners, in the world's frame, as the tree build takes them.
std::vector<TriangleCorners> corners_of(const std::vector<MeshVertices>& meshes) {
  std::vector<TriangleCorners> c;
  for (const auto& m : meshes)
    for (const auto& t : m.triangles) c.push_back({m.positions[t[0]], m.positions[t[1]], m.positions[t[2]]});
  return c;
}

// Wall-clock seconds of the tree build alone on `threads` threads, and of
// Embree's scene build on a device of `threads` threads, the median of 3.
void build_alone(const std::vector<MeshVertices>& verts, int threads, double& tree_s, double& embree_s) {
  std::vector<TriangleCorners> corners = corners_of(verts);
  EmbreeDevice device("threads=" + std::to_string(threads));
  std::vector<double> tree, embree;
  for (int pass = 0; pass < 3; ++pass) {
    double a = wall_now();
    BspTree<double> t = build_bsp<double>(corners, {}, threads);
    tree.push_back(wall_now() - a);
    embree.push_back(EmbreeScene(device, verts).build_seconds());
  }
  tree_s = median(tree), embree_s = median(embree);
}

// Passes per engine in a row of the triangles table.
constexpr int kRowPasses = 5;

// One row of the triangles table: `scene`'s meshes, every engine. All the
// engines' worlds are built first; then the passes alternate over them (the
// order rotated each pass), so that a drift in the shared machine's load
// falls on every engine alike; each timed pass follows an untimed one of the
// same engine. An engine's Mrays/s is the median of its passes, and its time
// against the baseline's the median of the per-pass ratios.
SizeRow scene_row(const LoadedScene& scene, const std::string& label, const std::vector<Engine>& engines,
                  const EmbreeDevice& device) {
  SizeRow row;
  row.label = label;
  row.triangles = scene.triangles();
  std::vector<RayRecord> rays;
  std::vector<MeshVertices> verts;  // the first model's triangles, for Embree
  std::vector<std::unique_ptr<ModelReplay>> replays(engines.size());
  std::unique_ptr<EmbreeScene> embree;
  std::size_t base = 0;
  for (std::size_t k = 0; k < engines.size(); ++k) {
    const Engine& e = engines[k];
    double t0 = cpu_now();
    if (e.config) {
      replays[k] = e.config->make(scene);
      row.build_s.push_back(cpu_now() - t0);
      row.bytes.push_back(replays[k]->bsp_bytes());
      if (rays.empty()) rays = view_rays(replays[k]->vertices(), 320, 240);
      if (verts.empty()) verts = replays[k]->vertices();
      if (e.name == baseline_double()) {
        base = k;
        TraversalStats ts = traversal_stats(scene, rays);
        row.tests_per_ray = double(ts.all.triangles) / double(ts.all.rays);
        row.crossings_per_ray = double(ts.all.crossings) / double(ts.all.rays);
      }
    } else {
      embree = std::make_unique<EmbreeScene>(device, verts);  // a device of one thread: the build runs on this one
      row.build_s.push_back(cpu_now() - t0);
      row.bytes.push_back(std::size_t(embree->bytes()));
    }
  }
  std::vector<std::vector<double>> seconds(engines.size());
  std::vector<Answer> out;
  for (int pass = 0; pass < kRowPasses; ++pass)
    for (std::size_t i = 0; i < engines.size(); ++i) {
      const std::size_t k = (std::size_t(pass) + i) % engines.size();
      auto trace = [&] { replays[k] ? replays[k]->trace(rays, out) : embree->trace(rays, out); };
      trace();  // untimed: the caches warm with this engine's tree, as in a render
      double a = cpu_now();
      trace();
      seconds[k].push_back(cpu_now() - a);
    }
  for (std::size_t k = 0; k < engines.size(); ++k) {
    row.mrays.push_back(double(rays.size()) / median(seconds[k]) / 1e6);
    std::vector<double> ratio;
    for (int pass = 0; pass < kRowPasses; ++pass) ratio.push_back(seconds[k][pass] / seconds[base][pass]);
    row.ratio.push_back(median(ratio));
    row.ratio_lo.push_back(*std::min_element(ratio.begin(), ratio.end()));
    row.ratio_hi.push_back(*std::max_element(ratio.begin(), ratio.end()));
    std::fprintf(stderr,
                 "scaling: %7zu triangles  %-26s build %.3f s  %.1f bytes/triangle  %.3f Mrays/s  time / %s %.3f "
                 "(%.3f-%.3f)\n",
                 row.triangles, engines[k].name.c_str(), row.build_s[k], double(row.bytes[k]) / double(row.triangles),
                 row.mrays[k], baseline_double().c_str(), row.ratio[k], row.ratio_lo[k], row.ratio_hi[k]);
  }
  replays.clear();
  embree.reset();
  for (int threads : {1, 2}) build_alone(verts, threads, row.tree_s[threads - 1], row.embree_s[threads - 1]);
  std::fprintf(stderr,
               "scaling: %7zu triangles  tree build alone %.3f / %.3f s, embree %.3f / %.3f s (1 / 2 threads)\n",
               row.triangles, row.tree_s[0], row.tree_s[1], row.embree_s[0], row.embree_s[1]);
  return row;
}

// The teapot at `s` subdivisions.
SizeRow size_row(int s, const std::vector<Engine>& engines, const EmbreeDevice& device) {
  SizeRow row = scene_row(teapot_scene(s), std::to_string(s), engines, device);
  row.subdivisions = s;
  return row;
}

// The real mesh: scenes/engine.scene's (the Khronos glTF sample "2 Cylinder
// Engine", from Debian's assimp-testmodels). Without that package's file,
// no row and `skipped` says why.
std::optional<SizeRow> real_mesh_row(const std::vector<Engine>& engines, const EmbreeDevice& device,
                                     std::string& skipped) {
  const std::string file = std::string(RT_SOURCE_ROOT) + "/scenes/engine.scene";
  SceneDesc desc = parse_scene_file(file);
  for (const ObjectDesc& o : desc.objects)
    if (!fs::exists(o.mesh.file)) {
      skipped = "The real-mesh row is skipped: " + o.mesh.file +
                " (scenes/engine.scene) is not installed (./deps.sh "
                "installs Debian's assimp-testmodels).";
      std::fprintf(stderr, "scaling: %s\n", skipped.c_str());
      return std::nullopt;
    }
  return scene_row(load_scene(std::move(desc)), "engine.scene", engines, device);
}

// Mrays/s per engine against the image size and the threads, on the paper-sized teapot.
struct PixelsAndThreads {
  std::size_t triangles = 0;
  std::vector<std::vector<double>> by_res, by_threads;  // per engine
};
constexpr int kResolutions[][2] = {{160, 120}, {320, 240}, {640, 480}, {1280, 960}};

PixelsAndThreads pixels_and_threads(const std::vector<Engine>& engines, const EmbreeDevice& device) {
  LoadedScene scene = teapot_scene(8);
  PixelsAndThreads p;
  p.triangles = scene.triangles();
  p.by_res.resize(engines.size());
  p.by_threads.resize(engines.size());
  for (std::size_t k = 0; k < engines.size(); ++k) {
    std::unique_ptr<ModelReplay> replay = engines[engines[k].config ? k : 0].config->make(scene);
    std::unique_ptr<EmbreeScene> es;
    if (!engines[k].config) es = std::make_unique<EmbreeScene>(device, replay->vertices());
    auto trace = [&](const std::vector<RayRecord>& r, std::vector<Answer>& o) {
      if (es)
        es->trace(r, o);
      else
        replay->trace(r, o);
    };
    for (const auto& wh : kResolutions)
      p.by_res[k].push_back(mrays(view_rays(replay->vertices(), wh[0], wh[1]), wh[0], 1, trace));
    auto rays = view_rays(replay->vertices(), 640, 480);
    for (int threads : {1, 2}) p.by_threads[k].push_back(mrays(rays, 640, threads, trace, true));
    std::fprintf(stderr, "scaling: pixels and threads  %s\n", engines[k].name.c_str());
  }
  return p;
}

// The title and how the figures were made.
void write_method(std::ostream& md) {
  md << "# The cost curve: triangles, pixels, threads\n\n"
     << "Made by `build/bin/scaling --markdown docs/results/scaling.md --plot docs/results/scaling.png` "
        "(bench/scaling/scaling.cpp). Newell's teapot (`scenes/data/teapot.bpt`, 32 patches) tessellated at s "
        "subdivisions per patch side (2 s² triangles a patch, degenerate ones dropped), one object; the models' "
        "worlds (`World<M>`: triangles moved by the model, bounding sphere, SAH kd-tree) and Embree 3 "
        "(RTC_BUILD_QUALITY_HIGH, device threads=1) on the same triangles; primary rays of a view framing the "
        "teapot (its bounding sphere fills the view), nearest hit. Mrays/s: thread CPU time, the median of "
     << kRowPasses
     << " passes alternated over the engines in the triangles table (each after an untimed one) and of 3 in the pixels "
        "table (1 thread; the "
        "threads table: wall clock for 1 and 2 threads, median of 3; on a machine shared with other work). Build: "
        "thread CPU time of the world (models: triangles and trees, on one thread) or of "
        "the scene (Embree, a device of one thread). B/tri: bytes per triangle of the models' trees (nodes, the "
        "leaves' triangle forms and faces; not the model's own triangles) and of Embree's scene as its memory monitor "
        "counts it (its BVH and its copies of the vertices and indices). Tree build 1 / 2 thr: the tree alone "
        "(`build_bsp<double>`, the same tree on both) and Embree's scene on a device of 1 and 2 threads, wall "
        "clock, median of 3. Tests and crossings per ray: 3dla double's counted traversal.\n\n";
}

// The teapot's rows, and the real mesh's after them when it was measured.
std::vector<SizeRow> with_real(const std::vector<SizeRow>& sizes, const std::optional<SizeRow>& real) {
  std::vector<SizeRow> rows = sizes;
  if (real) rows.push_back(*real);
  return rows;
}

// Per teapot size: the traversal counts, and per engine build, memory and rays/s.
void write_triangles(std::ostream& md, const std::vector<Engine>& engines, const std::vector<SizeRow>& sizes,
                     const std::optional<SizeRow>& real, const std::string& skipped) {
  md << "## Triangles (320x240 rays)\n\nThe teapot at s subdivisions, and a real mesh: `scenes/engine.scene`'s "
        "(the Khronos glTF sample \"2 Cylinder Engine\", CAD, in Debian's assimp-testmodels), read through "
        "Assimp.\n\n| s | triangles | tests/ray | crossings/ray |";
  for (const auto& e : engines) md << " " << e.name << " build s | MB | B/tri | Mrays/s |";
  md << " tree build 1 thr s | 2 thr s | embree build 1 thr s | 2 thr s |\n|---:|---:|---:|---:|";
  for (std::size_t k = 0; k < engines.size(); ++k) md << "---:|---:|---:|---:|";
  md << "---:|---:|---:|---:|\n";
  for (const auto& r : with_real(sizes, real)) {
    md << "| " << r.label << " | " << r.triangles << " | " << fmt("%.1f", r.tests_per_ray) << " | "
       << fmt("%.1f", r.crossings_per_ray) << " |";
    for (std::size_t k = 0; k < engines.size(); ++k)
      md << " " << fmt("%.3f", r.build_s[k]) << " | " << fmt("%.2f", double(r.bytes[k]) / 1e6) << " | "
         << fmt("%.0f", double(r.bytes[k]) / double(r.triangles)) << " | " << fmt("%.3f", r.mrays[k]) << " |";
    md << " " << fmt("%.3f", r.tree_s[0]) << " | " << fmt("%.3f", r.tree_s[1]) << " | " << fmt("%.3f", r.embree_s[0])
       << " | " << fmt("%.3f", r.embree_s[1]) << " |\n";
  }
  if (!skipped.empty()) md << "\n" << skipped << "\n";
}

// Per row, each engine's time per ray against the baseline's, from the alternated passes.
void write_ratios(std::ostream& md, const std::vector<Engine>& engines, const std::vector<SizeRow>& sizes,
                  const std::optional<SizeRow>& real) {
  md << "\nTime per ray ÷ " << baseline_double() << "'s, the median of the " << kRowPasses
     << " passes' ratios (the passes alternated over the engines, each after an untimed one; min-max in "
        "brackets):\n\n| s | triangles |";
  for (const auto& e : engines) md << " " << e.name << " |";
  md << "\n|---:|---:|";
  for (std::size_t k = 0; k < engines.size(); ++k) md << "---:|";
  md << "\n";
  for (const auto& r : with_real(sizes, real)) {
    md << "| " << r.label << " | " << r.triangles << " |";
    for (std::size_t k = 0; k < engines.size(); ++k)
      md << " " << fmt("%.2f", r.ratio[k]) << " (" << fmt("%.2f", r.ratio_lo[k]) << "-" << fmt("%.2f", r.ratio_hi[k])
         << ") |";
    md << "\n";
  }
}

// How well build / (n log2 n), build / n, rays/s x log2 n and rays/s stay constant over the sizes.
void write_growth(std::ostream& md, const std::vector<Engine>& engines, const std::vector<SizeRow>& sizes) {
  md << "\nGrowth over the sizes (max ÷ min over the rows; 1 = exactly that law):\n\n"
     << "| engine | build ÷ (n log n) | build ÷ n | Mrays/s × log n | Mrays/s |\n|---|---:|---:|---:|---:|\n";
  for (std::size_t k = 0; k < engines.size(); ++k) {
    auto lg = [](const SizeRow& r) { return std::log2(double(r.triangles)); };
    md << "| " << engines[k].name << " | "
       << fmt("%.2f", spread(sizes, [&](const SizeRow& r) { return r.build_s[k] / (r.triangles * lg(r)); })) << " | "
       << fmt("%.2f", spread(sizes, [&](const SizeRow& r) { return r.build_s[k] / r.triangles; })) << " | "
       << fmt("%.2f", spread(sizes, [&](const SizeRow& r) { return r.mrays[k] * lg(r); })) << " | "
       << fmt("%.2f", spread(sizes, [&](const SizeRow& r) { return r.mrays[k]; })) << " |\n";
  }
}

void write_pixels(std::ostream& md, const std::vector<Engine>& engines, const PixelsAndThreads& p) {
  md << "\n## Pixels (s = 8, " << p.triangles << " triangles, 1 thread), Mrays/s\n\n| engine |";
  for (const auto& wh : kResolutions) md << " " << wh[0] << "x" << wh[1] << " |";
  md << "\n|---|---:|---:|---:|---:|\n";
  for (std::size_t k = 0; k < engines.size(); ++k) {
    md << "| " << engines[k].name << " |";
    for (double v : p.by_res[k]) md << " " << fmt("%.3f", v) << " |";
    md << "\n";
  }
}

void write_threads(std::ostream& md, const std::vector<Engine>& engines, const PixelsAndThreads& p) {
  md << "\n## Threads (s = 8, 640x480), Mrays/s\n\n| engine | 1 thread | 2 threads | speed-up "
        "|\n|---|---:|---:|---:|\n";
  for (std::size_t k = 0; k < engines.size(); ++k)
    md << "| " << engines[k].name << " | " << fmt("%.3f", p.by_threads[k][0]) << " | "
       << fmt("%.3f", p.by_threads[k][1]) << " | " << fmt("%.2f", p.by_threads[k][1] / p.by_threads[k][0]) << " |\n";
}

std::string report(const std::vector<Engine>& engines, const std::vector<SizeRow>& sizes,
                   const std::optional<SizeRow>& real, const std::string& skipped, const PixelsAndThreads& p) {
  std::ostringstream md;
  write_method(md);
  write_triangles(md, engines, sizes, real, skipped);
  write_ratios(md, engines, sizes, real);
  write_growth(md, engines, sizes);
  write_pixels(md, engines, p);
  write_threads(md, engines, p);
  return md.str();
}

// The log-log plot of build time and rays/s against triangles, by gnuplot.
void plot_sizes(const std::string& plot, const std::string& gnuplot, const std::vector<Engine>& engines,
                const std::vector<SizeRow>& sizes) {
  fs::path dir = fs::temp_directory_path() / ("scaling_plot_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream d(dir / "data.txt");
  for (const auto& r : sizes) {
    d << r.triangles;
    for (std::size_t k = 0; k < engines.size(); ++k) d << " " << r.build_s[k] << " " << r.mrays[k];
    d << " " << r.tests_per_ray << "\n";
  }
  d.close();
  std::ofstream g(dir / "plot.gp");
  g << "set terminal pngcairo size 1200,480 font ',10'\nset output '" << plot << "'\nset logscale xy\n"
    << "set multiplot layout 1,2\nset xlabel 'triangles'\nset key top left\nset grid\n"
    << "set ylabel 'build seconds'\nset title 'Build time (n log n dashed, through 3dla at 10^4)'\n";
  double n0 = double(sizes[std::min<std::size_t>(1, sizes.size() - 1)].triangles);
  double b0 = sizes[std::min<std::size_t>(1, sizes.size() - 1)].build_s[0];
  g << "plot ";
  for (std::size_t k = 0; k < engines.size(); ++k)
    g << "'" << (dir / "data.txt").string() << "' using 1:" << 2 + 2 * k << " with linespoints title '"
      << engines[k].name << "', ";
  g << b0 << " * x * log(x) / (" << n0 << " * log(" << n0 << ")) with lines dt 2 lc 'black' title 'n log n'\n";
  g << "set ylabel 'Mrays/s'\nset title 'Rays per second (320x240; 1 / log n dashed) and tests per ray'\nset key "
       "bottom left\n"
    << "plot ";
  double m0 = sizes[std::min<std::size_t>(1, sizes.size() - 1)].mrays[0];
  for (std::size_t k = 0; k < engines.size(); ++k)
    g << "'" << (dir / "data.txt").string() << "' using 1:" << 3 + 2 * k << " with linespoints title '"
      << engines[k].name << "', ";
  g << "'" << (dir / "data.txt").string() << "' using 1:" << 2 + 2 * engines.size()
    << " with linespoints dt 3 lc 'gray' title 'tests/ray (3dla)', ";
  g << m0 << " * log(" << n0 << ") / log(x) with lines dt 2 lc 'black' title '1 / log n'\nunset multiplot\n";
  g.close();
  // gnuplot on the script; both paths are ours (the temporary directory, the configured gnuplot).
  std::string command = "'" + gnuplot + "' '" + (dir / "plot.gp").string() + "'";
  int status = std::system(command.c_str());
  fs::remove_all(dir);
  if (status != 0) throw std::runtime_error("plot: " + gnuplot + " failed (status " + std::to_string(status) + ")");
}

int run(int argc, char** argv) {
  std::string markdown, plot, gnuplot = RT_GNUPLOT;
  int min_sub = 4, max_sub = 125;
  five_models::cli::Command cmd(
      "scaling", "Cost of the first hit against triangles, pixels and threads (docs/results/scaling.md).");
  cmd.option("--markdown", markdown, "write the report as markdown").type_name("FILE");
  cmd.option("--plot", plot, "write the log-log plot (PNG, gnuplot)").type_name("FILE");
  cmd.option("--min-subdivisions", min_sub, "the smallest teapot, subdivisions per patch side (N >= 4)")
      .capture_default()
      .type_name("N")
      .at_least(4);
  cmd.option("--max-subdivisions", max_sub, "the largest teapot, subdivisions per patch side (N >= 4)")
      .capture_default()
      .type_name("N")
      .at_least(4);
  if (int status = cmd.parse(argc, argv); status >= 0) return status;
  std::vector<int> subdivisions;
  for (int s : {4, 8, 16, 32, 64, 125})
    if (s >= min_sub && s <= max_sub) subdivisions.push_back(s);
  if (subdivisions.empty())
    return cmd.usage_error("no teapot size (4, 8, 16, 32, 64 or 125 subdivisions) within --min-subdivisions " +
                           std::to_string(min_sub) + " and --max-subdivisions " + std::to_string(max_sub));

  const std::vector<Engine> engines = engines_measured();
  EmbreeDevice device;
  std::vector<SizeRow> sizes;
  for (int s : subdivisions) sizes.push_back(size_row(s, engines, device));
  std::string skipped;
  const std::optional<SizeRow> real = real_mesh_row(engines, device, skipped);
  const PixelsAndThreads p = pixels_and_threads(engines, device);
  const std::string md = report(engines, sizes, real, skipped, p);
  if (!markdown.empty()) {
    std::ofstream f(markdown);
    f << md;
    if (!f) throw std::runtime_error(markdown + ": cannot write");
  }
  std::fputs(md.c_str(), stdout);
  if (!plot.empty()) plot_sizes(plot, gnuplot, engines, sizes);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scaling: %s\n", e.what());
    return 1;
  }
}
