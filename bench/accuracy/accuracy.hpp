#pragma once
// The accuracy measurement: every configuration's error against the long
// double reference, beside its full-render time (docs/results/accuracy.md)..
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "config.hpp"
#include "errors.hpp"

namespace rt::accuracy {

struct Options {
  std::string scene = "scenes/paper.scene";
  int width = 0, height = 0;                         // 0: the scene's own size
  std::size_t max_rays = 100000;                     // rays replayed, evenly sampled from the render's
  int runs = 3;                                      // timed renders per configuration, in alternating rounds
  std::vector<std::string> only;                     // configuration ids to measure (empty: all)
  bool with_reference = false;                       // also measure a second reference against the first (a self-check)
  std::string times_json;                            // figure4 --json output: its seconds_full instead of timing here
  std::function<void(const std::string&)> progress;  // called with a line of progress, may be empty
};

struct Row {
  rt::Config info;
  GeometricError geometry;
  ImageError image;
  std::vector<double> seconds;  // the timed runs (one value, figure4's median, with times_json)
  double seconds_median = 0;
};

struct Results {
  std::string scene;
  int width = 0, height = 0, runs = 0;
  bool times_from_figure4 = false;
  std::size_t rays_traced = 0, rays_sampled = 0;
  double scene_radius = 0;
  std::vector<Row> rows;  // reference first (when measured), then double before float, in model order
};

// Throws rt::InputError for scene problems, std::runtime_error otherwise,
// std::invalid_argument for an unknown configuration id in `only`.
Results run_accuracy(const Options& o);

// The registered configurations in the table's order (double before float,
// models in the paper's order, specialized before generic); only those in
// `only` unless it is empty. Throws std::invalid_argument for an unknown id.
std::vector<std::unique_ptr<Config>> sorted_configs(const std::vector<std::string>& only = {});

// The ids of every registered configuration, in the table's order.
std::vector<std::string> configuration_ids();

// figure4's --json rows: "model/impl/precision" -> seconds_full. Throws std::runtime_error.
std::map<std::string, double> read_figure4_times(const std::string& path);

}  // namespace rt::accuracy
