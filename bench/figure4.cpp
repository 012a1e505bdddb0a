// figure4: the paper's Figure 4 on this machine. Runs every per-configuration
// executable (build/bin/rt-<model>[-<impl>]-<precision>) in rounds, A B C ...
// A B C ..., so that drift of the machine hits all of them alike, and prints
// the medians as a markdown table with the paper's 2003 ratios beside ours.
//
//   figure4 [--scene scenes/paper.scene] [--size 320x240] [--runs N] [--threads 1]
//           [--min-seconds 1] [--quick] [--json FILE] [--markdown FILE] [--plot FILE.png] [--bin DIR]
//
// Per configuration and round: one full run (its render phase is the "full
// rendering time": line-BSP intersection included, scene loading and BSP
// build excluded) and one with --prepass (its render phase is the "rendering
// time without BSP"). Each render phase is repeated until the rendering
// thread has spent --min-seconds of CPU time (rt-* --min-seconds; the
// without-BSP phase alone lasts tens of milliseconds, at the noise floor),
// and its time is the CPU time per render. A row whose max/min over rounds
// exceeds 1.05 in either column is flagged. Executable size is that of a
// stripped copy; "scene" is the bytes of the scene in the model's
// representation (triangles, normals, spheres, lights, BSP tree: rt-*'s
// scene_bytes, from the sizes of the model's types); peak memory is the
// full run's peak RSS; the image is compared with 3dla's of the same precision.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/config.hpp"
#include "assets/image.hpp"
#include "command.hpp"
#include "gnuplot.hpp"
#include "tools/image_compare.hpp"

namespace fs = std::filesystem;

namespace {

struct Run {
  std::string model, impl, precision;  // as raytrace prints them (impl "none" for a model without implementations)
  std::string paper_row;               // the model's row in the paper's Figure 4, if any
  bool baseline = false;               // the model the ratios and image differences are taken against
  fs::path exe;
  std::vector<double> full, without_bsp;  // CPU seconds per render, one per round
  int renders_full = 0, renders_without_bsp = 0;
  long long peak_rss = 0;
  nlohmann::json scene_bytes;  // rt-*'s scene_bytes_by_part
  long long scene_total = 0;
  std::uintmax_t stripped_bytes = 0;
  rt::ImageDiff diff;
  std::string key() const { return model + "/" + impl + "/" + precision; }
};

struct Options {
  std::string scene = "scenes/paper.scene", size = "320x240", json, markdown, plot;
  int runs = 5, threads = 1;
  double min_seconds = 1;
  bool quick = false;
  fs::path bin;
};

[[noreturn]] void usage(const std::string& message) {
  std::cerr << "figure4: error: " << message << "\nRun 'figure4 --help' for the options.\n";
  std::exit(2);  // a usage error (cli/cli.hpp)
}

Options parse(int argc, char** argv) {
  Options o;
  o.bin = fs::canonical("/proc/self/exe").parent_path();
  five_models::cli::Command cmd(
      "figure4", "The paper's Figure 4 table on this machine: every rt-* executable in rounds, medians as markdown.");
  cmd.option("--scene", o.scene, "the scene to render").capture_default().type_name("FILE");
  cmd.option("--size", o.size, "the image size").capture_default().type_name("WxH");
  cmd.option("--runs", o.runs, "rounds over every configuration (N >= 1)").capture_default().type_name("N").at_least(1);
  cmd.option("--threads", o.threads, "render threads (N >= 1)").capture_default().type_name("N").at_least(1);
  cmd.option("--json", o.json, "also write the results as JSON").type_name("FILE");
  cmd.option("--markdown", o.markdown, "also write the table as markdown").type_name("FILE");
  cmd.option("--min-seconds", o.min_seconds, "CPU time of each render phase, repeated until reached")
      .capture_default()
      .type_name("S")
      .positive_number();
  cmd.flag("--quick", o.quick, "a check of the tool, not a measurement: --min-seconds 0.01");
  cmd.option("--plot", o.plot, "also plot the ratios to 3dla beside the paper's (gnuplot)").type_name("FILE.png");
  std::string bin;
  cmd.option("--bin", bin, "where the rt-* executables are").type_name("DIR").default_str("figure4's directory");
  if (int status = cmd.parse(argc, argv); status >= 0) std::exit(status);
  if (!bin.empty()) o.bin = bin;
  if (!fs::exists(o.scene)) usage("--scene: " + o.scene + ": no such file");
  if (o.quick) o.min_seconds = 0.01;
  if (!o.plot.empty() && access(RT_GNUPLOT, X_OK) != 0) usage("--plot: gnuplot not found (Debian package gnuplot-nox)");
  return o;
}

// Every configuration of the registry, double before float, models in the
// registry's order, specialized before generic; each must be built in `bin`.
std::vector<Run> discover(const fs::path& bin) {
  std::vector<Run> out;
  for (rt::Precision precision : {rt::Precision::f64, rt::Precision::f32})
    for (const rt::ModelInfo& m : rt::models())
      for (const rt::Config& config : rt::configs()) {
        if (config.model != m.name || config.precision != precision) continue;
        Run c;
        c.model = m.name;
        c.impl = rt::impl_name(config.impl);
        c.precision = rt::precision_name(precision);
        c.paper_row = m.paper_row;
        c.baseline = m.baseline;
        c.exe = bin / ("rt-" + config.name());
        if (!fs::exists(c.exe)) usage("--bin: " + c.exe.string() + ": no such executable (build the tree first)");
        out.push_back(std::move(c));
      }
  return out;
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

// Runs a command with its output discarded; returns its exit status.
int run(const std::vector<std::string>& args) {
  pid_t pid = fork();
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

nlohmann::json render(const Options& o, const Run& c, bool prepass, const fs::path& png, const fs::path& stats) {
  std::vector<std::string> args = {c.exe.string(), "--scene",      o.scene,
                                   "--out",        png.string(),   "--size",
                                   o.size,         "--threads",    std::to_string(o.threads),
                                   "--stats-json", stats.string(), "--quiet",
                                   "--model",      c.model,        "--precision",
                                   c.precision};
  args.insert(args.end(), {"--min-seconds", fixed(o.min_seconds, 6)});
  if (c.impl != "none") args.insert(args.end(), {"--impl", c.impl});
  if (prepass) args.push_back("--prepass");
  if (int rc = run(args); rc != 0)
    throw std::runtime_error(c.exe.filename().string() + " exited with status " + std::to_string(rc));
  std::ifstream in(stats);
  return nlohmann::json::parse(in);
}

std::uintmax_t stripped_size(const fs::path& exe, const fs::path& work) {
  fs::path copy = work / (exe.filename().string() + ".stripped");
  if (run({"/usr/bin/strip", "-o", copy.string(), exe.string()}) != 0)
    throw std::runtime_error("strip failed on " + exe.string());
  return fs::file_size(copy);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The paper's Figure 4 (Pentium III 700 MHz, 2003): full, without BSP, size, memory.
struct PaperRow {
  const char* full;
  const char* without;
  const char* size;
  const char* memory;
  double full_ratio, without_ratio;
};
const std::map<std::string, PaperRow> paper = {
    {"3D LA", {"1.00 (23.3 s)", "1.00 (0.99 s)", "52 KB", "6.2 MB", 1.00, 1.00}},
    {"3D GA", {"2.56", "1.86", "64 KB", "6.7 MB", 2.56, 1.86}},
    {"4D LA", {"1.05", "1.22", "56 KB", "6.4 MB", 1.05, 1.22}},
    {"4D GA", {"2.97", "2.62", "72 KB", "7.7 MB", 2.97, 2.62}},
    {"5D GA", {"5.71", "4.58", "100 KB", "9.9 MB", 5.71, 4.58}},
};
// A configuration's row of the paper's Figure 4 (its model's), or null.
const PaperRow* paper_of(const Run& c) {
  auto it = paper.find(c.paper_row);
  return it == paper.end() ? nullptr : &it->second;
}

double spread(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end()) / *std::min_element(v.begin(), v.end());
}
constexpr double kNoisy = 1.05;  // max/min over rounds above this: the row is flagged

// The plot: ratios to 3dla for both columns, ours in double and float beside
// the paper's, one group per GA or 4D model and implementation.
void write_plot(const std::vector<Run>& configs, const std::map<std::string, double>& ratio_full,
                const std::map<std::string, double>& ratio_without, const Options& o) {
  fs::path dir = fs::temp_directory_path() / ("figure4-plot-" + std::to_string(getpid()));
  fs::create_directories(dir);
  {
    std::ofstream data(dir / "ratios.dat");
    data << "# label full_double full_float full_2003 without_double without_float without_2003\n";
    std::vector<std::string> seen;
    for (const Run& c : configs) {
      std::string key = c.model + "/" + c.impl + "/", label = c.model + (c.impl == "none" ? "" : " " + c.impl);
      if (c.baseline || std::find(seen.begin(), seen.end(), key) != seen.end()) continue;
      seen.push_back(key);
      auto get = [](const std::map<std::string, double>& m, const std::string& k) {
        auto it = m.find(k);
        return it == m.end() ? std::string("NaN") : fixed(it->second, 4);
      };
      const PaperRow* p = paper_of(c);
      auto paper_ratio = [&](double PaperRow::*r) { return p ? fixed(p->*r, 2) : std::string("NaN"); };
      data << '"' << label << "\" " << get(ratio_full, key + "double") << ' ' << get(ratio_full, key + "float") << ' '
           << paper_ratio(&PaperRow::full_ratio) << ' ' << get(ratio_without, key + "double") << ' '
           << get(ratio_without, key + "float") << ' ' << paper_ratio(&PaperRow::without_ratio) << "\n";
    }
    // A precision not built has no bars (gnuplot refuses a column of NaN).
    auto built = [&](const char* precision) {
      return std::any_of(configs.begin(), configs.end(), [&](const Run& c) { return c.precision == precision; });
    };
    auto plot_line = [&](int column) {
      std::string file = "'" + (dir / "ratios.dat").string() + "'", line = "plot ";
      if (built("double"))
        line += file + " using " + std::to_string(column) + ":xtic(1) title 'double' lc rgb '#1f5fa8', ";
      if (built("float"))
        line += file + " using " + std::to_string(column + 1) + ":xtic(1) title 'float' lc rgb '#c0392b', ";
      return line + file + " using " + std::to_string(column + 2) +
             ":xtic(1) title 'paper 2003' lc rgb '#909090', 1 notitle lc rgb 'black' dt 2\n";
    };
    std::ofstream script(dir / "plot.gp");
    script
        << "set terminal pngcairo size 960,720 font 'Sans,10'\n"
        << "set output '" << o.plot << "'\n"
        << "set style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.85 border -1\n"
        << "set logscale y\nset yrange [0.5:*]\nset grid ytics\nset ytics (0.5, 0.8, 1, 1.25, 1.5, 2, 3, 5, 10, 20)\n"
        << "set key top left\nset xtics rotate by -20 font ',9'\n"
        << "set ylabel 'time / 3dla time (same precision)'\n"
        << "set multiplot layout 2,1 title \"Figure 4 on this machine (" << o.scene << ", " << o.size << ", median of "
        << o.runs << " rounds) beside the paper's 2003 ratios\"\n"
        << "set title 'full render'\n"
        << plot_line(2) << "set title 'render without BSP (prepass)'\n"
        << plot_line(5) << "unset multiplot\n";
  }
  try {
    rt::run_gnuplot((dir / "plot.gp").string(), RT_GNUPLOT);
  } catch (...) {
    fs::remove_all(dir);
    throw;
  }
  fs::remove_all(dir);
}

}  // namespace

int main(int argc, char** argv) {
  Options o = parse(argc, argv);
  std::vector<Run> configs = discover(o.bin);
  if (configs.empty()) usage("no rt-* executables in " + o.bin.string());
  fs::path work = fs::temp_directory_path() / ("figure4-" + std::to_string(getpid()));
  fs::create_directories(work);
  try {
    int total = o.runs * int(configs.size()), done = 0;
    const bool tty = isatty(2);  // a progress line on a terminal; in a log, one plain line per configuration
    for (int round = 0; round < o.runs; ++round) {
      for (Run& c : configs) {
        ++done;
        if (tty)
          std::cerr << "\rfigure4: round " << round + 1 << "/" << o.runs << ", " << c.exe.filename().string() << " ("
                    << done << "/" << total << ")          " << std::flush;
        fs::path png = work / (c.exe.filename().string() + ".png");
        nlohmann::json full = render(o, c, false, png, work / "stats.json");
        nlohmann::json pre = render(o, c, true, work / "prepass.png", work / "stats.json");
        c.full.push_back(full["seconds_render_cpu"]);
        c.without_bsp.push_back(pre["seconds_render_cpu"]);
        c.renders_full = full["renders"], c.renders_without_bsp = pre["renders"];
        c.peak_rss = std::max(c.peak_rss, full["peak_rss_bytes"].get<long long>());
        c.scene_bytes = full["scene_bytes_by_part"];
        c.scene_total = full["scene_bytes"];
        if (!tty)
          std::cerr << "figure4: round " << round + 1 << "/" << o.runs << ", " << c.exe.filename().string() << " ("
                    << done << "/" << total << "): full " << fixed(c.full.back(), 4) << " s x" << c.renders_full
                    << ", without BSP " << fixed(c.without_bsp.back(), 4) << " s x" << c.renders_without_bsp << "\n";
      }
    }
    if (tty) std::cerr << "\n";
    for (Run& c : configs) {
      c.stripped_bytes = stripped_size(c.exe, work);
      const Run* base = nullptr;
      for (const Run& b : configs)
        if (b.baseline && b.precision == c.precision) base = &b;
      if (base)
        c.diff = rt::compare_images(rt::read_png((work / (base->exe.filename().string() + ".png")).string()),
                                    rt::read_png((work / (c.exe.filename().string() + ".png")).string()));
    }
  } catch (const std::exception& e) {
    std::cerr << "\nfigure4: " << e.what() << "\n";
    fs::remove_all(work);
    return 1;
  }
  fs::remove_all(work);

  nlohmann::json rows = nlohmann::json::array();
  std::map<std::string, double> ratio_full_of, ratio_without_of;
  std::ostringstream md;
  md << "Scene " << o.scene << " at " << o.size << ", " << o.threads << " thread(s), median of " << o.runs
     << " alternating rounds (min-max in brackets) of the render phase's CPU time per render, each phase repeated to at"
     << " least " << fixed(o.min_seconds, 2) << " s of CPU time. Ratios are to 3dla in the same precision; spread is"
     << " max/min over the rounds, **bold** above " << fixed(kNoisy, 2) << ". Scene: the bytes of the scene in the"
     << " model's representation (triangles, normals, spheres, lights, BSP tree), and its ratio to 3dla.\n\n"
     << "| model | impl | precision | full render | ratio | spread | without BSP | ratio | spread | 2003 full"
     << " | 2003 w/o BSP | executable (stripped) | scene | ratio | 2003 memory | peak memory | pixels > 2/255"
     << " | mean diff (1/255) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Run& c : configs) {
    const Run* base = nullptr;
    for (const Run& b : configs)
      if (b.baseline && b.precision == c.precision) base = &b;
    double full = median(c.full), without = median(c.without_bsp);
    double ratio_full = base ? full / median(base->full) : 0,
           ratio_without = base ? without / median(base->without_bsp) : 0;
    double ratio_scene = base ? double(c.scene_total) / double(base->scene_total) : 0;
    ratio_full_of[c.key()] = ratio_full, ratio_without_of[c.key()] = ratio_without;
    double spread_full = spread(c.full), spread_without = spread(c.without_bsp);
    bool noisy = spread_full > kNoisy || spread_without > kNoisy;
    auto range = [](const std::vector<double>& v) {
      return " [" + fixed(*std::min_element(v.begin(), v.end()), 4) + "-" +
             fixed(*std::max_element(v.begin(), v.end()), 4) + "]";
    };
    auto flagged = [](double s) { return s > kNoisy ? "**" + fixed(s, 3) + "**" : fixed(s, 3); };
    const PaperRow* p = c.precision == "double" ? paper_of(c) : nullptr;
    md << "| " << c.model << " | " << c.impl << " | " << c.precision << " | " << fixed(full, 4) << " s" << range(c.full)
       << " | " << fixed(ratio_full, 2) << " | " << flagged(spread_full) << " | " << fixed(without, 4) << " s"
       << range(c.without_bsp) << " | " << fixed(ratio_without, 2) << " | " << flagged(spread_without) << " | "
       << (p ? p->full : "") << " | " << (p ? p->without : "") << " | " << c.stripped_bytes << " | "
       << fixed(double(c.scene_total) / 1024, 1) << " KiB | " << fixed(ratio_scene, 2) << " | " << (p ? p->memory : "")
       << " | " << fixed(double(c.peak_rss) / (1024 * 1024), 1) << " MiB | " << c.diff.pixels_over_2_of_255 << " | "
       << fixed(c.diff.mean_abs_diff, 3) << " |\n";
    nlohmann::json row = {{"model", c.model}, {"impl", c.impl}, {"precision", c.precision}};
    // One column's keys: its median, min, max and rounds, renders per round, spread.
    auto column = [&row](const std::string& name, const std::vector<double>& rounds, double median, int renders,
                         double spread) {
      row["seconds_" + name] = median;
      row["seconds_" + name + "_min"] = *std::min_element(rounds.begin(), rounds.end());
      row["seconds_" + name + "_max"] = *std::max_element(rounds.begin(), rounds.end());
      row["seconds_" + name + "_rounds"] = rounds;
      row["renders_" + name] = renders;
      row["spread_" + name] = spread;
    };
    column("full", c.full, full, c.renders_full, spread_full);
    column("without_bsp", c.without_bsp, without, c.renders_without_bsp, spread_without);
    row.update({{"noisy", noisy},
                {"ratio_full", ratio_full},
                {"ratio_without_bsp", ratio_without},
                {"scene_bytes", c.scene_total},
                {"scene_bytes_by_part", c.scene_bytes},
                {"ratio_scene_bytes", ratio_scene},
                {"executable_bytes", c.stripped_bytes},
                {"peak_rss_bytes", c.peak_rss},
                {"pixels_over_2", c.diff.pixels_over_2_of_255},
                {"mean_abs_diff", c.diff.mean_abs_diff}});
    rows.push_back(std::move(row));
  }
  md << "\nThe 2003 columns are the paper's Figure 4 (Gaigen 1 for the GA models, shown beside both of our "
        "implementations); its memory is the whole process's.\n";
  if (!o.plot.empty()) {
    try {
      write_plot(configs, ratio_full_of, ratio_without_of, o);
    } catch (const std::exception& e) {
      std::cerr << "figure4: " << e.what() << "\n";
      return 1;
    }
  }
  std::cout << md.str();
  if (!o.markdown.empty()) std::ofstream(o.markdown) << md.str();
  if (!o.json.empty()) std::ofstream(o.json) << rows.dump(2) << "\n";
  return 0;
}
