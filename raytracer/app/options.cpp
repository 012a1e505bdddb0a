#include "app/options.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>

#include "assets/error.hpp"
#include "assets/limits.hpp"
#include "command.hpp"
#include "core/features.hpp"
#include "core/scene.hpp"

namespace rt::app {

bool is_ga_model(std::string_view m) { return m == "3dga" || m == "4dga" || m == "5dga"; }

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
  auto model = cmd.option("--model", o.model, "the model of 3D geometry").type_name("3dla|3dga|4dla|4dga|5dga");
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
  cmd.option("--impl", o.impl, "the GA models' implementation (3dga, 4dga, 5dga)")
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
      throw UsageError("--model: this executable contains only model " + std::string(fixed_model) + ", not '" + o.model + "'");
  }
  if (!o.print_features.empty()) {
    for (const std::string& name : cmd.given())
      if (name != "--print-features") throw UsageError("--print-features SCENE takes no other option");
    return;
  }
  if (o.scene.empty()) throw UsageError("--scene FILE is required");
  if (o.model.empty()) throw UsageError("--model is required (3dla, 3dga, 4dla, 4dga, 5dga)");
  if (o.out.empty()) throw UsageError("--out FILE.png is required");
  if (!o.precision.empty() && o.precision != "double" && o.precision != "float")
    throw UsageError("--precision: expected double or float, got '" + o.precision + "'");
}
}  // namespace

const ModelEntry& select_model(const Options& o, std::span<const ModelEntry> built) {
  if (std::find(std::begin(kModelNames), std::end(kModelNames), o.model) == std::end(kModelNames))
    throw UsageError("--model: unknown model '" + o.model + "' (expected 3dla, 3dga, 4dla, 4dga or 5dga)");
  // Unstated impl and precision: specialized and double, unless the program
  // holds only one of them for this model (rt-5dga-generic-float).
  auto only = [&](auto field, const std::string& fallback) {
    std::string value;
    for (const ModelEntry& e : built)
      if (o.model == e.model) {
        if (!value.empty() && value != field(e)) return fallback;
        value = field(e);
      }
    return value.empty() ? fallback : value;
  };
  std::string impl = o.impl, precision = o.precision;
  if (precision.empty()) precision = only([](const ModelEntry& e) { return std::string(e.precision); }, "double");
  if (is_ga_model(o.model)) {
    if (impl.empty()) impl = only([](const ModelEntry& e) { return std::string(e.impl); }, "specialized");
    if (impl != "specialized" && impl != "generic")
      throw UsageError("--impl: expected specialized or generic, got '" + impl + "'");
  } else {
    if (!impl.empty() && impl != "none")
      throw UsageError("--impl: model " + o.model + " has no implementations to choose from (--impl is for 3dga, 4dga, 5dga)");
    impl = "none";
  }
  bool any = false;
  for (const ModelEntry& e : built) {
    if (o.model != e.model) continue;
    any = true;
    if (impl == e.impl && precision == e.precision) return e;
  }
  if (!any) throw UsageError("--model: model " + o.model + " is not built yet");
  throw UsageError("--model: model " + o.model + (impl == "none" ? "" : " --impl " + impl) + " --precision " +
                   precision + " is not built");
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
}  // namespace

int main_with(int argc, char** argv, std::span<const ModelEntry> built, std::string_view fixed_model) {
  std::string program = argc > 0 ? argv[0] : "raytrace";
  if (auto s = program.rfind('/'); s != std::string::npos) program = program.substr(s + 1);
  Options o;
  Words w;
  five_models::cli::Command cmd(program, fixed_model.empty()
                                             ? "Renders a scene with one of the five models of 3D geometry."
                                             : "Renders a scene with model " + std::string(fixed_model) + ".");
  add_options(cmd, o, w, fixed_model);
  if (int status = cmd.parse(argc, argv); status >= 0) return status;
  const ModelEntry* e = nullptr;
  try {
    check_options(cmd, o, w, fixed_model);
    if (!o.print_features.empty()) return print_features(o.print_features);
    e = &select_model(o, built);
    o.impl = e->impl;
    o.precision = e->precision;
    if (!o.profile_out.empty()) {
      // The instrumented algebra writes its profile at exit, where this says.
      if (!GAIGEN_PROFILED) throw UsageError("--profile-out: this build is not profiled (configure with -DGAIGEN_PROFILE=ON)");
      if (!is_ga_model(o.model)) throw UsageError("--profile-out: model " + o.model + " has no generated algebra to profile");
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
