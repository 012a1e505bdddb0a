#pragma once
// The command line of raytrace and of the single-model executables
// (rt-3dla-double, ...): parsing, and the registry of built models.
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include "app/config.hpp"

namespace rt::app {

struct Options {
  std::string scene, model, out, stats_json;
  std::string profile_out;     // a profiling build's profile (GAIGEN_PROFILE=ON); empty: NAME.profile
  std::string print_features;  // --print-features SCENE: print the features it needs (RT_FEATURES), render nothing
  std::string impl;            // empty: the model's default
  std::string precision;       // empty: double, or the only precision built
  int width = 0, height = 0;   // 0: the scene's size
  int depth = -1;              // -1: the scene's depth
  int threads = 0;             // 0: all cores
  double min_seconds = 0;      // repeat the render phase until its CPU time reaches this (0: render once)
  bool prepass = false;
  bool quiet = false;         // no progress bar
  bool list_configs = false;  // --list-configs: print the configurations, render nothing
  bool json = false;          // --json: the list as JSON
};

// A bad command line: the message says what is wrong; exit code 2.
struct UsageError : std::runtime_error {
  using runtime_error::runtime_error;
};

// A configuration this program holds, and its run.
struct ModelEntry {
  Config config;
  int (*run)(const Options&);
};

// Finds the entry for the options' model/impl/precision among `built`;
// throws UsageError: a model the registry does not list, a model not built
// here, a bad --impl for the model, or a configuration not built.
const ModelEntry& select_model(const Options& o, std::span<const ModelEntry> built);

// Runs the program: parse (CLI11, cli/cli.hpp: --help, --version), select,
// run (or --print-features, --list-configs); prints errors as "program: error: ..." and
// returns the exit code (0 ok, 1 bad input/failure, 2 bad command line).
// `fixed_model` (non-empty for single-model executables) makes --model
// optional and, when given, required to be that model.
int main_with(int argc, char** argv, std::span<const ModelEntry> built, std::string_view fixed_model = {});

}  // namespace rt::app
