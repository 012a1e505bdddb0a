#include "app/options.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <limits>

#include "assets/error.hpp"
#include "assets/limits.hpp"
#include "core/features.hpp"
#include "core/scene.hpp"

namespace rt::app {

bool is_ga_model(std::string_view m) { return m == "3dga" || m == "4dga" || m == "5dga"; }

std::string usage(std::string_view program, std::string_view fixed) {
  std::string s = "usage: " + std::string(program) + " --scene FILE" +
                  (fixed.empty() ? " --model 3dla|3dga|4dla|4dga|5dga" : "") +
                  " --out FILE.png\n"
                  "       [--size WxH] [--depth N] [--threads N] [--precision double|float]\n"
                  "       [--impl specialized|generic] [--prepass] [--stats-json FILE] [--quiet]\n"
                  "       [--profile-out FILE]   (profiling builds: where the algebra's profile goes)\n"
                  "   or: " + std::string(program) + " --print-features SCENE   (the RT_FEATURES a build for SCENE needs)\n"
                  "this build's features: " + feature_list(kBuilt) + "\n";
  return s;
}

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
}  // namespace

Options parse_options(int argc, char** argv, std::string_view fixed_model) {
  Options o;
  bool have_size = false;
  int print_words = 0;  // argv words of --print-features
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    std::string value;
    bool has_inline = false;
    if (a.rfind("--", 0) == 0) {
      if (auto eq = a.find('='); eq != std::string::npos) value = a.substr(eq + 1), a.resize(eq), has_inline = true;
    }
    auto arg = [&]() -> std::string {
      if (has_inline) return value;
      if (i + 1 >= argc) throw UsageError(a + ": missing value");
      return argv[++i];
    };
    if (a == "--scene") o.scene = arg();
    else if (a == "--model") o.model = arg();
    else if (a == "--out") o.out = arg();
    else if (a == "--stats-json") o.stats_json = arg();
    else if (a == "--profile-out") o.profile_out = arg();
    else if (a == "--print-features") o.print_features = arg(), print_words = has_inline ? 1 : 2;
    else if (a == "--impl") o.impl = arg();
    else if (a == "--precision") o.precision = arg();
    else if (a == "--depth") o.depth = to_int(a, arg(), 0, limits::kMaxDepth);
    else if (a == "--threads") o.threads = to_int(a, arg(), 0);
    else if (a == "--prepass" && !has_inline) o.prepass = true;
    else if (a == "--quiet" && !has_inline) o.quiet = true;
    else if (a == "--size") {
      std::string v = arg();
      auto x = v.find('x');
      if (x == std::string::npos) throw UsageError("--size: expected WxH, got '" + v + "'");
      std::string w = v.substr(0, x), h = v.substr(x + 1);
      int W = to_int("--size", w, 0), H = to_int("--size", h, 0);
      if (W == 0 || H == 0) throw UsageError("--size: zero-size image " + v);
      if (std::string problem = limits::image_size_problem(W, H); !problem.empty()) throw UsageError("--size: " + problem);
      o.width = W, o.height = H;
      have_size = true;
    } else if (a == "--help" || a == "-h") {
      throw UsageError("help");
    } else {
      throw UsageError("unknown option '" + std::string(argv[i]) + "'");
    }
  }
  (void)have_size;
  if (!fixed_model.empty()) {
    if (o.model.empty()) o.model = fixed_model;
    if (o.model != fixed_model)
      throw UsageError("--model: this executable contains only model " + std::string(fixed_model) + ", not '" + o.model + "'");
  }
  if (!o.print_features.empty()) {
    if (argc - 1 != print_words) throw UsageError("--print-features SCENE takes no other option");
    return o;
  }
  if (o.scene.empty()) throw UsageError("--scene FILE is required");
  if (o.model.empty()) throw UsageError("--model is required (3dla, 3dga, 4dla, 4dga, 5dga)");
  if (o.out.empty()) throw UsageError("--out FILE.png is required");
  if (!o.precision.empty() && o.precision != "double" && o.precision != "float")
    throw UsageError("--precision: expected double or float, got '" + o.precision + "'");
  return o;
}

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
  const ModelEntry* e = nullptr;
  try {
    o = parse_options(argc, argv, fixed_model);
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
    if (std::string_view(err.what()) == "help") {
      std::cout << usage(program, fixed_model);
      return 0;
    }
    std::cerr << program << ": error: " << err.what() << "\n" << usage(program, fixed_model);
    return 2;
  }
  try {
    return e->run(o);
  } catch (const InputError& err) {
    std::cerr << err.what() << "\n";
    return 1;
  } catch (const UsageError& err) {
    std::cerr << program << ": error: " << err.what() << "\n";
    return 2;
  } catch (const std::exception& err) {
    std::cerr << program << ": error: " << err.what() << "\n";
    return 1;
  }
}

}  // namespace rt::app
