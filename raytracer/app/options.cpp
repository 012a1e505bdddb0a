#include "app/options.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>

#include "assets/error.hpp"
#include "assets/limits.hpp"
#include "command.hpp"
#include "core/features.hpp"
#include "core/scene.hpp"

namespace rt::app {

namespace {
// The models with implementations to choose from, comma-separated.
std::string ga_model_names() {
  std::string s;
  for (const ModelInfo& m : models())
    if (m.has_impls()) s += (s.empty() ? "" : ", ") + std::string(m.name);
  return s;
}
}  // namespace

namespace {
int to_int(const std::string& flag, const std::string& v, int lo, int hi = std::numeric_limits<int>::max()) {
  int x = 0;
  auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (ec == std::errc::result_out_of_range) throw UsageError(flag + ": number '" + v + "' is out of range");
  if (ec != std::errc() || p != v.data() + v.size()) throw UsageError(flag + ": malformed number '" + v + "'");
  if (x < lo || x > hi)
    throw UsageError(flag + ": must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + v);
  return x;
}

// The raw words of numeric options; check_options converts them.
struct Words {
  std::string size, depth, threads;
};

// The command line's options (cli/command.hpp, on CLI11): the allowed values in
// each option's type name, the defaults in its help.
void add_options(five_models::cli::Command& cmd, Options& o, Words& w, std::string_view fixed) {
  cmd.option("--scene", o.scene, "the scene to render (docs/scene-format.md)").type_name("FILE");
  auto model = cmd.option("--model", o.model, "the model of 3D geometry").type_name(model_names("|", "|"));
  if (!fixed.empty()) model.default_str(std::string(fixed) + " (this executable's only model)");
  cmd.option("--out", o.out, "the image to write").type_name("FILE.png");
  cmd.option("--size", w.size, "the image size").type_name("WxH").default_str("the scene's");
  cmd.option("--depth", w.depth, "the recursion depth of reflection and refraction")
      .type_name("0.." + std::to_string(limits::kMaxDepth))
      .default_str("the scene's");
  cmd.option("--threads", w.threads, "render threads (0: every core)").type_name("N").default_str("0");
  cmd.option("--precision", o.precision, "the float type")
      .type_name("double|float")
      .default_str("double, or the only one built");
  cmd.option("--impl", o.impl, "the GA models' implementation (" + ga_model_names() + ")")
      .type_name("specialized|generic")
      .default_str("specialized, or the only one built");
  cmd.flag("--prepass", o.prepass, "trace the primary rays once before timing the render");
  cmd.option("--min-seconds", o.min_seconds,
             "repeat the render phase (over one prepass record) until the rendering threads' CPU time reaches S; "
             "the statistics are then per render")
      .type_name("S")
      .default_str("0: render once");
  cmd.option("--stats-json", o.stats_json, "write the run's statistics as JSON").type_name("FILE");
  cmd.flag("--quiet", o.quiet, "no progress bar");
  cmd.option("--profile-out", o.profile_out, "profiling builds: where the algebra's profile goes")
      .type_name("FILE")
      .default_str("NAME.profile");
  cmd.flag("--list-configs", o.list_configs, "print the configurations this program holds, and render nothing");
  cmd.flag("--json", o.json, "with --list-configs: as JSON, with each model's registry fields");
  cmd.option("--print-features", o.print_features,
             "print the RT_FEATURES a build for SCENE needs, and render nothing (no other option)")
      .type_name("SCENE");
  cmd.footer("this build's features: " + feature_list(kBuilt));
}

// The checks and conversions after parsing; throws UsageError.
void check_options(const five_models::cli::Command& cmd, Options& o, const Words& w, std::string_view fixed_model) {
  if (!w.depth.empty()) o.depth = to_int("--depth", w.depth, 0, limits::kMaxDepth);
  if (!w.threads.empty()) o.threads = to_int("--threads", w.threads, 0);
  if (!(o.min_seconds >= 0 && o.min_seconds <= 3600))  // also refuses nan
    throw UsageError("--min-seconds: must be a number of seconds in 0..3600");
  if (!w.size.empty()) {
    const std::string& v = w.size;
    auto x = v.find('x');
    if (x == std::string::npos) throw UsageError("--size: expected WxH, got '" + v + "'");
    int W = to_int("--size", v.substr(0, x), 0), H = to_int("--size", v.substr(x + 1), 0);
    if (W == 0 || H == 0) throw UsageError("--size: zero-size image " + v);
    if (std::string problem = limits::image_size_problem(W, H); !problem.empty())
      throw UsageError("--size: " + problem);
    o.width = W, o.height = H;
  }
  if (!fixed_model.empty()) {
    if (o.model.empty()) o.model = fixed_model;
    if (o.model != fixed_model)
      throw UsageError("--model: this executable contains only model " + std::string(fixed_model) + ", not '" +
                       o.model + "'");
  }
  if (o.json && !o.list_configs) throw UsageError("--json: only with --list-configs");
  if (!o.print_features.empty() || o.list_configs) {
    const std::string flag = o.list_configs ? "--list-configs" : "--print-features";
    for (const std::string& name : cmd.given())
      if (name != flag && !(o.list_configs && name == "--json"))
        throw UsageError(o.list_configs ? "--list-configs takes no other option but --json"
                                        : "--print-features SCENE takes no other option");
    return;
  }
  if (o.scene.empty()) throw UsageError("--scene FILE is required");
  if (o.model.empty()) throw UsageError("--model is required (" + model_names(", ", ", ") + ")");
  if (o.out.empty()) throw UsageError("--out FILE.png is required");
  if (!o.precision.empty() && o.precision != "double" && o.precision != "float")
    throw UsageError("--precision: expected double or float, got '" + o.precision + "'");
}
}  // namespace

const ModelEntry& select_model(const Options& o, std::span<const ModelEntry> built) {
  const ModelInfo* model = find_model(o.model);
  if (!model) throw UsageError("--model: unknown model '" + o.model + "' (expected " + model_names(", ", " or ") + ")");
  // Unstated impl and precision: specialized and double, unless the program
  // holds only one of them for this model (a single-configuration executable).
  auto only = [&](auto field, auto fallback) {
    std::optional<decltype(fallback)> value;
    for (const ModelEntry& e : built)
      if (e.config.model == o.model) {
        if (value && *value != field(e.config)) return fallback;
        value = field(e.config);
      }
    return value.value_or(fallback);
  };
  std::optional<Precision> precision = o.precision.empty()
                                           ? only([](const Config& c) { return c.precision; }, Precision::f64)
                                           : parse_precision(o.precision);
  if (!precision) throw UsageError("--precision: expected double or float, got '" + o.precision + "'");
  std::optional<Impl> impl;
  if (model->has_impls()) {
    impl = o.impl.empty() ? only([](const Config& c) { return c.impl.value_or(Impl::specialized); }, Impl::specialized)
                          : parse_impl(o.impl);
    if (!impl) throw UsageError("--impl: expected specialized or generic, got '" + o.impl + "'");
  } else if (!o.impl.empty() && o.impl != "none") {
    throw UsageError("--impl: model " + o.model + " has no implementations to choose from (--impl is for " +
                     ga_model_names() + ")");
  }
  Config wanted{model->name, impl, *precision};
  bool any = false;
  for (const ModelEntry& e : built) {
    if (e.config.model != o.model) continue;
    any = true;
    if (e.config == wanted) return e;
  }
  if (!any) throw UsageError("--model: model " + o.model + " is not built in this program");
  throw UsageError("--model: model " + o.model + (impl ? " --impl " + std::string(impl_name(impl)) : "") +
                   " --precision " + std::string(precision_name(*precision)) + " is not built");
}

namespace {
// The scene's features as CMake's RT_FEATURES takes them (any build can say).
int print_features(const std::string& scene) {
  try {
    std::cout << feature_list(scene_features(parse_scene_file(scene))) << "\n";
    return 0;
  } catch (const InputError& err) {
    std::cerr << err.what() << "\n";
    return 1;
  }
}

// --list-configs: one configuration a line, its name (Config::name());
// with --json, an array of its fields and its model's registry fields.
int list_configs(std::span<const ModelEntry> built, bool json) {
  if (!json) {
    for (const ModelEntry& e : built) std::cout << e.config.name() << "\n";
    return 0;
  }
  nlohmann::json out = nlohmann::json::array();
  for (const ModelEntry& e : built) {
    const ModelInfo& m = *find_model(e.config.model);
    out.push_back({{"name", e.config.name()},
                   {"exe", "rt-" + e.config.name()},
                   {"model", m.name},
                   {"impl", impl_name(e.config.impl)},
                   {"precision", precision_name(e.config.precision)},
                   {"header", m.header},
                   {"type", m.type},
                   {"algebra", m.algebra},
                   {"paper_row", m.paper_row},
                   {"baseline", m.baseline}});
  }
  std::cout << out.dump(2) << "\n";
  return 0;
}
}  // namespace

int main_with(int argc, char** argv, std::span<const ModelEntry> built, std::string_view fixed_model) {
  std::string program = argc > 0 ? argv[0] : "raytrace";
  if (auto s = program.rfind('/'); s != std::string::npos) program = program.substr(s + 1);
  Options o;
  Words w;
  five_models::cli::Command cmd(program, fixed_model.empty()
                                             ? "Renders a scene with one of the models of 3D geometry."
                                             : "Renders a scene with model " + std::string(fixed_model) + ".");
  add_options(cmd, o, w, fixed_model);
  if (int status = cmd.parse(argc, argv); status >= 0) return status;
  const ModelEntry* e = nullptr;
  try {
    check_options(cmd, o, w, fixed_model);
    if (!o.print_features.empty()) return print_features(o.print_features);
    if (o.list_configs) return list_configs(built, o.json);
    e = &select_model(o, built);
    o.impl = impl_name(e->config.impl);
    o.precision = precision_name(e->config.precision);
    if (!o.profile_out.empty()) {
      // The instrumented algebra writes its profile at exit, where this says.
      if (!GAIGEN_PROFILED)
        throw UsageError("--profile-out: this build is not profiled (configure with -DGAIGEN_PROFILE=ON)");
      if (!find_model(o.model)->has_impls())
        throw UsageError("--profile-out: model " + o.model + " has no generated algebra to profile");
      setenv("GAIGEN_PROFILE_OUT", o.profile_out.c_str(), 1);
    }
  } catch (const UsageError& err) {
    return cmd.usage_error(err.what());
  }
  try {
    return e->run(o);
  } catch (const InputError& err) {
    std::cerr << err.what() << "\n";
    return 1;
  } catch (const UsageError& err) {
    return cmd.usage_error(err.what());
  } catch (const std::exception& err) {
    std::cerr << program << ": error: " << err.what() << "\n";
    return 1;
  }
}

}  // namespace rt::app
