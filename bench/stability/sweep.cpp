#include "sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <thread>

#include "accuracy.hpp"
#include "assets/error.hpp"
#include "reference.hpp"
#include "scene_transform.hpp"

namespace rt::stability {

using accuracy::Config;
using accuracy::RayAnswer;

std::vector<double> grid_1_2_5(int max_exponent) {
  std::vector<double> g;
  for (int e = 0; e <= max_exponent; ++e)
    for (double m : {1.0, 2.0, 5.0})
      if (e < max_exponent || m == 1.0) g.push_back(m * std::pow(10.0, e));
  return g;
}

bool is_decade(double v) {
  double e = std::round(std::log10(v));
  return std::abs(v / std::pow(10.0, e) - 1) < 1e-9;
}

namespace {

std::size_t count_nan(const Image& im) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < im.rgb.size(); i += 3)
    if (!std::isfinite(im.rgb[i]) || !std::isfinite(im.rgb[i + 1]) || !std::isfinite(im.rgb[i + 2])) ++n;
  return n;
}

bool black(const float* p) { return p[0] * 255 < 0.5f && p[1] * 255 < 0.5f && p[2] * 255 < 0.5f; }

std::size_t count_new_black(const Image& truth, const Image& im) {
  std::size_t n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      if (black(im.at(x, y)) && !black(truth.at(x, y))) ++n;
  return n;
}

Cell measure(const Image& truth, const Image& image) {
  Cell cell;
  cell.measured = true;
  cell.bad_fraction = double(accuracy::compare_image(truth, image).pixels_over_2) / double(truth.width * truth.height);
  cell.nan_pixels = count_nan(image);
  cell.black_pixels = count_new_black(truth, image);
  return cell;
}

// Runs job(i) for i in 0..n-1 on `threads` threads, each taking the next.
template <class Job>
void in_parallel(std::size_t n, int threads, Job job) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) job(i);
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
}

// At a decade, the reference's own render of the moved scene, and the rays
// it recorded there with its answers, which every configuration replays for
// the per-computation errors.
struct Decade {
  accuracy::Recording rec;
  std::vector<RayAnswer> expected;
};

LoadedScene moved_to(const LoadedScene& scene, Axis axis, double v) {
  return axis == Axis::Translate ? moved(scene, 1, {v, v, v}) : moved(scene, v, {0, 0, 0});
}

Sweep sweep_axis(const std::string& file, const LoadedScene& scene, const RenderSettings& rs, const Image& truth,
                 Axis axis, const SweepOptions& o, std::vector<std::unique_ptr<Config>>& configs) {
  Sweep s;
  s.scene = file;
  s.axis = axis;
  s.local_frame = o.local_frame;
  std::vector<double> g = grid_1_2_5(o.max_exponent);
  if (axis == Axis::Translate) {
    s.points = g;
  } else {  // 1, then down to 10^-max, then up to 10^max
    s.points.push_back(1);
    for (std::size_t i = 1; i < g.size(); ++i) s.points.push_back(1 / g[i]);
    for (std::size_t i = 1; i < g.size(); ++i) s.points.push_back(g[i]);
  }
  s.rows.push_back({accuracy::make_reference()->info(), {}});
  for (const auto& c : configs) s.rows.push_back({c->info(), {}});
  for (auto& r : s.rows) r.cells.resize(s.points.size());
  const std::string name = file + ": " + (axis == Axis::Translate ? "translate" : "scale");
  std::mutex progress_lock;
  auto progress = [&](const std::string& what) {
    std::lock_guard<std::mutex> lock(progress_lock);
    if (o.progress) o.progress(what);
  };

  // The reference at the decades, first: the configurations' replays need it.
  std::vector<std::size_t> decades;
  for (std::size_t p = 0; p < s.points.size(); ++p)
    if (is_decade(s.points[p])) decades.push_back(p);
  std::vector<Decade> at(s.points.size());
  std::atomic<std::size_t> done{0};
  in_parallel(decades.size(), o.threads, [&](std::size_t i) {
    std::size_t p = decades[i];
    LoadedScene m = moved_to(scene, axis, s.points[p]);
    Decade& d = at[p];
    d.rec = accuracy::record_reference(m, rs, o.rays);
    auto ref = accuracy::make_reference();
    ref->build(m, rs);
    ref->trace(d.rec.rays, d.expected);
    s.rows[0].cells[p] = measure(truth, d.rec.image);
    progress(name + ": the reference at " + std::to_string(++done) + "/" + std::to_string(decades.size()) + " decades");
  });

  // Then each configuration along the whole axis, on its own: no waiting for
  // the others at each point. The slowest (generic) first, so that the
  // threads finish together.
  std::vector<std::size_t> order(configs.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return (configs[a]->info().impl == rt::Impl::generic) > (configs[b]->info().impl == rt::Impl::generic);
  });
  done = 0;
  in_parallel(order.size(), o.threads, [&](std::size_t i) {
    std::size_t k = order[i];
    Config& c = *configs[k];
    std::vector<Cell>& cells = s.rows[k + 1].cells;
    // Broken at two points in a row of one direction, a configuration is not
    // run further in that direction: past its break-point the sweep only
    // confirms it (and the tail of a broken float model is the slowest part).
    int broken_run = 0;
    for (std::size_t p = 0; p < s.points.size(); ++p) {
      double v = s.points[p];
      if (axis == Axis::Scale && p > 0 && s.points[p - 1] < 1 && v > 1) broken_run = 0;
      bool decade = is_decade(v);
      if (broken_run >= 2 || (o.generic_every_decade_only && c.info().impl == rt::Impl::generic && !decade)) continue;
      LoadedScene m = moved_to(scene, axis, v);
      c.build(m, rs);
      std::vector<RayAnswer> got;
      if (decade) c.trace(at[p].rec.rays, got);
      Image image;
      c.render(image);
      c.release();
      cells[p] = measure(truth, image);
      if (decade) cells[p].geometry = accuracy::compare_rays(at[p].expected, got, at[p].rec.scene_radius);
      broken_run = cells[p].bad_fraction > kBrokenFraction ? broken_run + 1 : 0;
    }
    progress(name + ": " + std::to_string(++done) + "/" + std::to_string(configs.size()) + " configurations");
  });
  return s;
}

BreakPoints breaks(const Sweep& s, const Row& r, bool (*in)(double)) {
  BreakPoints b;
  // The points of one direction, nearest to 1 first.
  std::vector<std::size_t> order;
  for (std::size_t p = 0; p < s.points.size(); ++p)
    if (in(s.points[p])) order.push_back(p);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t c) {
    return std::abs(std::log10(s.points[a])) < std::abs(std::log10(s.points[c]));
  });
  for (std::size_t p : order) {
    const Cell& c = r.cells[p];
    if (!c.measured) continue;
    if (b.onset == 0 && c.bad_fraction > kOnsetFraction) b.onset = s.points[p];
    if (b.broken == 0 && c.bad_fraction > kBrokenFraction) b.broken = s.points[p];
  }
  return b;
}

}  // namespace

BreakPoints translate_breaks(const Sweep& s, const Row& r) {
  return breaks(s, r, [](double v) { return v >= 1; });
}
BreakPoints scale_breaks(const Sweep& s, const Row& r, bool down) {
  return down ? breaks(s, r, [](double v) { return v < 1; }) : breaks(s, r, [](double v) { return v > 1; });
}

std::vector<Sweep> run_sweeps(const SweepOptions& o) {
  std::vector<std::unique_ptr<Config>> configs = accuracy::sorted_configs(o.only);
  std::vector<Sweep> out;
  for (const std::string& file : o.scenes) {
    SceneDesc desc = parse_scene_file(file);
    desc.width = o.width, desc.height = o.height;
    LoadedScene scene = load_scene(std::move(desc));
    RenderSettings rs;
    rs.width = o.width;
    rs.height = o.height;
    rs.max_depth = scene.desc.max_depth;
    if (o.progress) o.progress(file + ": the truth (3dla long double, where the scene is)");
    Image truth = accuracy::record_reference(scene, rs, 0).image;
    rs.local_frame = o.local_frame;
    out.push_back(sweep_axis(file, scene, rs, truth, Axis::Translate, o, configs));
    out.push_back(sweep_axis(file, scene, rs, truth, Axis::Scale, o, configs));
  }
  return out;
}

}  // namespace rt::stability
