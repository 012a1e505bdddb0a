// embree_compare: recorded rays (record_rays) replayed single-threaded
// through every model configuration's traversal alone (World<M>::nearest:
// bounding spheres and BSP trees) and through Embree 3's rtcIntersect1 on the
// same triangles; rays per second (median of the passes) and agreement of the
// first hit. The configurations are every one rt_add_model registered
// (generated list, bench/embree/CMakeLists.txt).
//
//   embree_compare --rays RAYS --scene FILE [--passes N] [--models A,B,...]
//                  [--markdown FILE] [--robust] [--wall] [--by-kind] [--no-stats]
//                  [--examples N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "compare.hpp"
#include "core/scene.hpp"
#include "embree_scene.hpp"
#include "ray_file.hpp"
#include "replay.hpp"
#include "traversal_stats.hpp"

namespace {

using namespace rt::embree_bench;
using clock_type = std::chrono::steady_clock;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Seconds of fn(): the calling thread's CPU time (CLOCK_THREAD_CPUTIME_ID),
// so that other processes on a shared machine do not count; or wall-clock
// time with --wall. Both engines run their queries on the calling thread.
bool g_wall = false;
double now_seconds() {
  if (g_wall) return std::chrono::duration<double>(clock_type::now().time_since_epoch()).count();
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
template <class Fn>
double timed(Fn&& fn) {
  double a = now_seconds();
  fn();
  return now_seconds() - a;
}

bool same_answers(const std::vector<Answer>& a, const std::vector<Answer>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].face != b[i].face || !(a[i].t == b[i].t || (std::isinf(a[i].t) && std::isinf(b[i].t)))) return false;
  return true;
}

struct Row {
  std::string name;
  std::string error;
  double model_s = 0, embree_s = 0;  // medians
  double world_build_s = 0, embree_build_s = 0;
  Tolerances tol{};
  Agreement g;
  uint64_t same_as_recording = 0;
  Agreement vs_recording;
  double kind_model_s[4] = {0, 0, 0, 0}, kind_embree_s[4] = {0, 0, 0, 0};
  uint64_t kind_rays[4] = {0, 0, 0, 0};
  bool deterministic = true;
};

std::string pct(uint64_t n, uint64_t of) {
  char b[64];
  std::snprintf(b, sizeof b, "%.3f%%", of ? 100.0 * double(n) / double(of) : 0.0);
  return b;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

struct Options {
  std::string rays_file, scene_file, markdown;
  int passes = 3, max_examples = 5;
  bool robust = false, by_kind_timing = false, stats = true;
  std::vector<std::string> filters;
};

// The command line into o; a status to exit with (>= 0) or -1 to go on.
int parse_options(int argc, char** argv, Options& o) {
  five_models::cli::Command cmd(
      "embree_compare",
      "Replays a ray file through every configuration's BSP and through Embree 3, and compares\n"
      "their answers and times.");
  cmd.option("--rays", o.rays_file, "the ray file (record_rays)").type_name("RAYS").required();
  cmd.option("--scene", o.scene_file, "the scene the rays were recorded in").type_name("FILE").required();
  cmd.option("--passes", o.passes, "timed passes per engine (N >= 1)").capture_default().type_name("N").at_least(1);
  cmd.option("--models", o.filters, "comma-separated substrings of configuration names (e.g. 3dla,specialized-double)")
      .type_name("A,B,...")
      .delimiter(',')
      .default_str("all");
  cmd.option("--markdown", o.markdown, "also write the table as markdown").type_name("FILE");
  cmd.flag("--robust", o.robust, "build the Embree scene with RTC_SCENE_FLAG_ROBUST");
  cmd.flag("--wall", g_wall, "time passes by the wall clock (default: the thread's CPU time)");
  cmd.flag("--by-kind", o.by_kind_timing, "also time each ray kind (primary, shadow, reflected, refracted) on its own");
  bool no_stats = false;
  cmd.flag("--no-stats", no_stats, "skip the count of traversal steps per ray (3dla double)");
  cmd.option("--examples", o.max_examples, "disagreements shown per configuration (N >= 0)")
      .capture_default()
      .type_name("N")
      .at_least(0);
  if (int status = cmd.parse(argc, argv); status >= 0) return status;
  std::erase(o.filters, std::string());
  o.stats = !no_stats;
  return -1;
}

// The recorded rays and the scene they were recorded in, checked against
// each other.
struct Recording {
  RayFile rf;
  rt::LoadedScene scene;
  uint64_t by_kind[4] = {0, 0, 0, 0};
};

Recording load_recording(const Options& o) {
  Recording in{read_rays(o.rays_file), rt::load_scene(rt::parse_scene_file(o.scene_file))};
  for (const RayRecord& r : in.rf.rays) ++in.by_kind[r.kind & 3];
  for (const RayRecord& r : in.rf.rays)
    if (r.mesh >= int(in.scene.meshes.size()) || r.skip_mesh >= int(in.scene.meshes.size()) ||
        (r.mesh >= 0 && r.tri >= int(in.scene.meshes[r.mesh].triangles.size())))
      throw std::runtime_error(o.rays_file + ": rays name faces the scene '" + o.scene_file + "' does not have");
  if (in.rf.scene != o.scene_file)
    std::fprintf(stderr, "embree_compare: note: the rays were recorded from '%s'\n", in.rf.scene.c_str());
  return in;
}

bool selected(const std::string& name, const std::vector<std::string>& filters) {
  return filters.empty() || std::any_of(filters.begin(), filters.end(),
                                        [&](const std::string& f) { return name.find(f) != std::string::npos; });
}

// Each ray kind replayed on its own through both engines: the rays and the
// median times per kind.
void time_by_kind(const std::vector<RayRecord>& rays, ModelReplay& model, EmbreeScene& es, int passes, Row& row) {
  for (int k = 0; k < 4; ++k) {
    std::vector<RayRecord> sub;
    for (const RayRecord& r : rays)
      if (r.kind == k) sub.push_back(r);
    std::vector<double> tm, te;
    std::vector<Answer> out;
    for (int p = 0; p < passes; ++p) {
      te.push_back(timed([&] { es.trace(sub, out); }));
      tm.push_back(timed([&] { model.trace(sub, out); }));
    }
    row.kind_rays[k] = sub.size();
    row.kind_model_s[k] = median(tm);
    row.kind_embree_s[k] = median(te);
  }
}

// One configuration against Embree on the recorded rays: build times, the
// median pass of each engine, and the agreement of their first hits with
// each other and with the recording. A failure is the row's error.
Row measure(const ModelConfig& cfg, const Recording& in, const std::vector<Answer>& recorded, EmbreeDevice& device,
            const Options& o) {
  Row row;
  row.name = cfg.config.name();
  const std::vector<RayRecord>& rays = in.rf.rays;
  std::fprintf(stderr, "embree_compare: %-28s", row.name.c_str());
  try {
    std::unique_ptr<ModelReplay> model;
    row.world_build_s = timed([&] { model = cfg.make(in.scene); });
    EmbreeScene es(device, model->vertices(), o.robust);
    row.embree_build_s = es.build_seconds();
    std::vector<double> ts_model, ts_embree;
    std::vector<Answer> am, ae, am0, ae0;
    // Alternating passes, so that drift of the machine hits both alike.
    for (int p = 0; p < o.passes; ++p) {
      ts_embree.push_back(timed([&] { es.trace(rays, ae); }));
      ts_model.push_back(timed([&] { model->trace(rays, am); }));
      if (p == 0) {
        am0 = am, ae0 = ae;
      } else if (!same_answers(am, am0) || !same_answers(ae, ae0)) {
        row.deterministic = false;
      }
      std::fprintf(stderr, ".");
    }
    row.model_s = median(ts_model);
    row.embree_s = median(ts_embree);
    if (o.by_kind_timing) time_by_kind(rays, *model, es, o.passes, row);
    row.tol = default_tolerances(model->scene_radius(), model->single_precision());
    row.g = compare(rays, am, ae, model->vertices(), row.tol, std::size_t(o.max_examples));
    for (std::size_t i = 0; i < am.size(); ++i) row.same_as_recording += am[i].face == recorded[i].face;
    row.vs_recording = compare(rays, am, recorded, model->vertices(), row.tol, 0);
    std::fprintf(stderr, " model %.3f Mrays/s, Embree %.3f Mrays/s\n", rays.size() / row.model_s / 1e6,
                 rays.size() / row.embree_s / 1e6);
  } catch (const std::exception& e) {
    row.error = e.what();
    std::fprintf(stderr, " failed: %s\n", e.what());
  }
  return row;
}

// What was replayed, how, and how it was timed.
void write_setup(std::ostream& md, const Options& o, const Recording& in, const EmbreeDevice& device) {
  const RayFile& rf = in.rf;
  md << "Rays: `" << o.rays_file << "`, " << rf.rays.size() << " rays recorded by 3dla double from `" << rf.scene
     << "` at " << rf.width << "x" << rf.height << " (primary " << in.by_kind[0] << ", shadow " << in.by_kind[1]
     << ", reflected " << in.by_kind[2] << ", refracted " << in.by_kind[3] << "); scene `" << o.scene_file << "`, "
     << in.scene.triangles() << " triangles in " << in.scene.meshes.size() << " meshes.\n\n";
  md << "Each ray replayed on 1 thread as one nearest-hit query over (tmin, tmax), skipping the face it leaves from. "
        "Model: `World<M>::nearest` (bounding sphere, then the mesh's SAH kd-tree: the line's traversal form "
        "`M::axis_line` once, `M::cross(form, axis, offset)` per node, "
        "`M::intersect` per triangle), the ray made as `M::line(M::point(o), M::point(o + d))`. Embree: "
     << device.describe() << ", `rtcIntersect1`, RTC_BUILD_QUALITY_HIGH" << (o.robust ? ", RTC_SCENE_FLAG_ROBUST" : "")
     << ", the same triangles in float, the skipped face rejected by a context filter. Rays per second: the median "
        "of "
     << o.passes << " alternating passes, timed by "
     << (g_wall ? "the wall clock" : "the thread's CPU time (CLOCK_THREAD_CPUTIME_ID)") << ".\n\n";
}

// One line per configuration: speeds and agreement.
void write_table(std::ostream& md, const std::vector<Row>& rows, double n) {
  md << "| configuration | model Mrays/s | Embree Mrays/s | Embree ÷ model | same first triangle | edge ties | bound "
        "ties "
        "| coplanar ties | mismatches | same triangle, t off | max \\|Δt\\| (same triangle) | model vs recording: "
        "same, mismatches |\n";
  md << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows) {
    if (!r.error.empty()) {
      md << "| " << r.name << " | failed: " << r.error << " |" << std::string(10, '|') << "\n";
      continue;
    }
    md << "| " << r.name << " | " << fmt("%.3f", n / r.model_s / 1e6) << " | " << fmt("%.3f", n / r.embree_s / 1e6)
       << " | " << fmt("%.2f", r.model_s / r.embree_s) << " | " << r.g.same << " (" << pct(r.g.same, r.g.rays) << ")"
       << " | " << r.g.edge_ties << " | " << r.g.bound_ties << " | " << r.g.coplanar_ties << " | " << r.g.mismatches
       << " | " << r.g.same_t_off << " | " << fmt("%.2g", r.g.max_dt) << " | " << pct(r.same_as_recording, r.g.rays)
       << ", " << r.vs_recording.mismatches << " |\n";
  }
}

// The tolerances and the rules that tell a tie from a mismatch.
void write_rules(std::ostream& md, const std::vector<Row>& rows) {
  md << "\nTolerances (R = scene radius, half the diagonal of the scene's box): t within 1e-5 R, edge ties within "
        "1e-6 R of the triangle's boundary, for double models; 100x looser for float models.";
  if (!rows.empty() && rows[0].error.empty())
    md << " For " << rows[0].name << ": R = " << fmt("%.4g", rows[0].tol.t / (rows[0].tol.t > 0 ? 1e-5 : 1))
       << ", t tol " << fmt("%.2g", rows[0].tol.t) << ", edge tol " << fmt("%.2g", rows[0].tol.edge) << ".";
  md << " A different first triangle is a tie only if both answers are real hits (recomputed in double against the "
        "triangle's own vertices, the ray meets it within the edge tolerance, at the reported t within the t "
        "tolerance): an *edge tie* when the nearer hit lies within the edge tolerance of its triangle's boundary "
        "(an edge or vertex), a *bound tie* when its t is within the t tolerance of tmin or tmax, a *coplanar tie* "
        "when the other answer is a hit just as near (two surfaces in the same place); anything else is a "
        "*mismatch*. *model vs recording*: how often the replay's first triangle "
        "equals the recorded one (3dla double's own render, from the renderer's own line rather than one rebuilt "
        "from plain numbers), and the mismatches among the rest, by the same rules.\n";
}

// Configurations whose passes disagreed, and the mismatches shown.
void write_examples(std::ostream& md, const std::vector<Row>& rows) {
  for (const Row& r : rows) {
    if (!r.deterministic) md << "\n**" << r.name << ": the passes gave different answers.**\n";
    if (!r.g.examples.empty()) {
      md << "\nMismatches of " << r.name << " (first " << r.g.examples.size() << "):\n";
      for (const auto& e : r.g.examples) md << "- " << e << "\n";
    }
  }
}

void write_by_kind(std::ostream& md, const std::vector<Row>& rows) {
  md << "\nBy ray kind (each kind replayed on its own), model / Embree Mrays/s:\n\n"
        "| configuration | primary | shadow | reflected | refracted |\n|---|---:|---:|---:|---:|\n";
  for (const Row& r : rows) {
    if (!r.error.empty()) continue;
    md << "| " << r.name;
    for (int k = 0; k < 4; ++k)
      md << " | " << fmt("%.3f", r.kind_rays[k] / r.kind_model_s[k] / 1e6) << " / "
         << fmt("%.3f", r.kind_rays[k] / r.kind_embree_s[k] / 1e6);
    md << " |\n";
  }
}

// The traversal's steps per ray, counted on 3dla double.
void write_traversal(std::ostream& md, const Recording& in) {
  TraversalStats ts = traversal_stats(in.scene, in.rf.rays);
  auto per = [](uint64_t a, uint64_t count) { return fmt("%.2f", count ? double(a) / double(count) : 0.0); };
  md << "\nThe models' traversal per ray (counted on 3dla double; the trees and decisions are the same in every "
        "model up to rounding): bounding-sphere tests, node crossings (`M::cross(form, axis, offset)`), "
        "line-triangle tests "
        "(`M::intersect`).\n\n| rays | count | sphere tests | node crossings | triangle tests |\n"
        "|---|---:|---:|---:|---:|\n";
  md << "| all | " << ts.all.rays << " | " << per(ts.all.spheres, ts.all.rays) << " | "
     << per(ts.all.crossings, ts.all.rays) << " | " << per(ts.all.triangles, ts.all.rays) << " |\n";
  for (int k = 0; k < 4; ++k) {
    const auto& c = ts.by_kind[k];
    md << "| " << kind_name(k) << " | " << c.rays << " | " << per(c.spheres, c.rays) << " | "
       << per(c.crossings, c.rays) << " | " << per(c.triangles, c.rays) << " |\n";
  }
  md << "\nTriangle tests per ray by mesh:";
  for (std::size_t k = 0; k < ts.triangles_by_mesh.size(); ++k)
    md << (k ? "; " : " ") << ts.mesh_names[k] << " (" << ts.mesh_triangles[k] << " triangles, " << ts.mesh_nodes[k]
       << " nodes) " << per(ts.triangles_by_mesh[k], ts.all.rays);
  md << ".\n";
}

// Targets: Embree / baseline double <= 2, and every model's specialized
// traversal within 1.10x of the baseline's time in the same precision.
void write_targets(std::ostream& md, const std::vector<Row>& rows) {
  auto find = [&](const std::string& name) -> const Row* {
    for (const Row& r : rows)
      if (r.name == name && r.error.empty()) return &r;
    return nullptr;
  };
  const std::string_view baseline = rt::baseline_model().name;
  const Row* la = find(rt::Config{baseline, std::nullopt, rt::Precision::f64}.name());
  if (!la) return;
  double ratio = la->model_s / la->embree_s;
  md << "\nTarget: Embree ÷ " << la->name << " ≤ 2.0: " << fmt("%.2f", ratio) << ", " << (ratio <= 2 ? "met" : "missed")
     << ".";
  std::string slow;
  int checked = 0;
  for (rt::Precision precision : {rt::Precision::f64, rt::Precision::f32})
    for (const rt::ModelInfo& model : rt::models()) {
      if (!model.has_impls()) continue;
      const Row* ga = find(rt::Config{model.name, rt::Impl::specialized, precision}.name());
      const Row* base = find(rt::Config{baseline, std::nullopt, precision}.name());
      if (!ga || !base) continue;
      ++checked;
      double x = ga->model_s / base->model_s;
      if (x > 1.10) slow += (slow.empty() ? "" : ", ") + ga->name + " " + fmt("%.2f", x);
    }
  if (checked)
    md << " GA specialized within 1.10× of " << baseline
       << "'s time (same precision): " << (slow.empty() ? "met" : "missed (" + slow + ")") << ".";
  md << "\n";
}

std::string report(const Options& o, const Recording& in, const EmbreeDevice& device, const std::vector<Row>& rows) {
  std::ostringstream md;
  write_setup(md, o, in, device);
  write_table(md, rows, double(in.rf.rays.size()));
  write_rules(md, rows);
  write_examples(md, rows);
  if (o.by_kind_timing) write_by_kind(md, rows);
  if (o.stats) write_traversal(md, in);
  write_targets(md, rows);
  return md.str();
}

int run(const Options& o) {
  const Recording in = load_recording(o);
  EmbreeDevice device("threads=1");
  const std::vector<Answer> recorded = recorded_answers(in.rf.rays);
  std::vector<Row> rows;
  for (const ModelConfig& cfg : model_configs())
    if (selected(cfg.config.name(), o.filters)) rows.push_back(measure(cfg, in, recorded, device, o));
  if (rows.empty()) throw std::runtime_error("no configuration matches --models");
  std::string text = report(o, in, device, rows);
  std::printf("%s", text.c_str());
  if (!o.markdown.empty()) {
    std::ofstream f(o.markdown);
    f << text;
    if (!f) throw std::runtime_error("cannot write '" + o.markdown + "'");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (int status = parse_options(argc, argv, o); status >= 0) return status;
  try {
    return run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "embree_compare: error: %s\n", e.what());
    return 1;
  }
}
