#include "accuracy.hpp"

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <tuple>

#include "assets/error.hpp"
#include "reference.hpp"

namespace rt::accuracy {

namespace {

// figure4's order: the reference, then double before float, models as in
// the paper, specialized before generic.
auto rank(const rt::Config& c) {
  int precision = c.precision == rt::Precision::long_double ? 0 : c.precision == rt::Precision::f64 ? 1 : 2;
  auto models = rt::models();
  int model =
      int(std::find_if(models.begin(), models.end(), [&](const rt::ModelInfo& m) { return m.name == c.model; }) -
          models.begin());
  return std::make_tuple(precision, model, c.impl == rt::Impl::generic ? 1 : 0);
}

double median(std::vector<double> v) { return summarize(std::move(v)).median; }

}  // namespace

std::vector<std::unique_ptr<Config>> sorted_configs(const std::vector<std::string>& only) {
  auto all = make_all_configs();
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return rank(a->info()) < rank(b->info()); });
  if (only.empty()) return all;
  for (const std::string& id : only)
    if (std::none_of(all.begin(), all.end(), [&](const auto& c) { return config_id(c->info()) == id; }))
      throw std::invalid_argument("unknown configuration '" + id + "'");
  std::vector<std::unique_ptr<Config>> kept;
  for (auto& c : all)
    if (std::find(only.begin(), only.end(), config_id(c->info())) != only.end()) kept.push_back(std::move(c));
  return kept;
}

std::vector<std::string> configuration_ids() {
  std::vector<std::string> ids;
  for (const auto& c : sorted_configs()) ids.push_back(config_id(c->info()));
  return ids;
}

std::map<std::string, double> read_figure4_times(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read file");
  std::map<std::string, double> times;
  try {
    for (const auto& row : nlohmann::json::parse(in))
      times[row.at("model").get<std::string>() + "/" + row.at("impl").get<std::string>() + "/" +
            row.at("precision").get<std::string>()] = row.at("seconds_full").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": not figure4 --json output (" + e.what() + ")");
  }
  return times;
}

Results run_accuracy(const Options& o) {
  auto progress = [&](const std::string& s) {
    if (o.progress) o.progress(s);
  };
  std::vector<std::unique_ptr<Config>> configs = sorted_configs(o.only);
  if (o.with_reference) configs.insert(configs.begin(), make_reference());
  std::map<std::string, double> figure4;
  if (!o.times_json.empty()) {
    figure4 = read_figure4_times(o.times_json);
    for (const auto& c : configs) {
      const rt::Config& i = c->info();
      if (i.precision != rt::Precision::long_double && !figure4.count(figure4_key(i)))
        throw std::runtime_error(o.times_json + ": no row for " + i.label());
    }
  }

  SceneDesc desc = parse_scene_file(o.scene);
  if (o.width > 0) desc.width = o.width, desc.height = o.height;
  if (desc.width <= 0 || desc.height <= 0) throw InputError(o.scene + ": zero-size image");
  LoadedScene scene = load_scene(std::move(desc));
  RenderSettings rs;
  rs.width = scene.desc.width;
  rs.height = scene.desc.height;
  rs.max_depth = scene.desc.max_depth;

  Results res;
  res.scene = o.scene;
  res.width = rs.width;
  res.height = rs.height;
  res.times_from_figure4 = !o.times_json.empty();
  res.runs = res.times_from_figure4 ? 0 : o.runs;

  progress("reference: render and record the rays (3dla long double)");
  Recording rec = record_reference(scene, rs, o.max_rays);
  res.rays_traced = rec.traced;
  res.rays_sampled = rec.rays.size();
  res.scene_radius = rec.scene_radius;
  std::vector<RayAnswer> expected;
  {
    auto ref = make_reference();
    ref->build(scene, rs);
    progress("reference: replay " + std::to_string(rec.rays.size()) + " rays");
    ref->trace(rec.rays, expected);
  }

  // Geometry, one configuration at a time; each keeps its world for the renders.
  res.rows.resize(configs.size());
  std::vector<RayAnswer> got;
  for (std::size_t k = 0; k < configs.size(); ++k) {
    Config& c = *configs[k];
    res.rows[k].info = c.info();
    progress("geometry " + std::to_string(k + 1) + "/" + std::to_string(configs.size()) + ": " + c.info().label());
    c.build(scene, rs);
    c.trace(rec.rays, got);
    res.rows[k].geometry = compare_rays(expected, got, rec.scene_radius);
  }

  // Renders in rounds A B C ... A B C ..., so that drift of the machine hits
  // every configuration alike; the first round's images are compared.
  int rounds = res.times_from_figure4 ? 1 : std::max(1, o.runs);
  for (int r = 0; r < rounds; ++r) {
    for (std::size_t k = 0; k < configs.size(); ++k) {
      progress("render round " + std::to_string(r + 1) + "/" + std::to_string(rounds) + ", " + std::to_string(k + 1) +
               "/" + std::to_string(configs.size()) + ": " + configs[k]->info().label());
      Image image;
      double s = configs[k]->render(image);
      if (!res.times_from_figure4) res.rows[k].seconds.push_back(s);
      if (r == 0) res.rows[k].image = compare_image(rec.image, image);
    }
  }
  for (std::size_t k = 0; k < configs.size(); ++k) {
    Row& row = res.rows[k];
    const rt::Config& i = row.info;
    if (res.times_from_figure4 && i.precision != rt::Precision::long_double) row.seconds = {figure4.at(figure4_key(i))};
    row.seconds_median = row.seconds.empty() ? 0 : median(row.seconds);
    configs[k]->release();
  }
  return res;
}

}  // namespace rt::accuracy
