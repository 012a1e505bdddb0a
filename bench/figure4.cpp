// figure4: the paper's Figure 4 on this machine. Runs every per-configuration
// executable (build/bin/rt-<model>[-<impl>]-<precision>) in rounds, A B C ...
// A B C ..., so that drift of the machine hits all of them alike, and prints
// the medians as a markdown table with the paper's 2003 ratios beside ours.
//
//   figure4 [--scene scenes/paper.scene] [--size 320x240] [--runs N] [--threads 1]
//           [--json FILE] [--markdown FILE] [--bin DIR]
//
// Per configuration and round: one full render (its render phase is the "full
// rendering time": line-BSP intersection included, scene loading and BSP
// build excluded) and one with --prepass (its render phase is the "rendering
// time without BSP"). Executable size is that of a stripped copy; memory is
// the full run's peak RSS; the image is compared with 3dla's of the same
// precision.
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
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "assets/image.hpp"
#include "command.hpp"
#include "tools/image_compare.hpp"

namespace fs = std::filesystem;

namespace {

struct Config {
  std::string model, impl, precision;   // impl "none" for the LA models
  fs::path exe;
  std::vector<double> full, without_bsp;
  long long peak_rss = 0;
  std::uintmax_t stripped_bytes = 0;
  rt::ImageDiff diff;
  std::string key() const { return model + "/" + impl + "/" + precision; }
};

struct Options {
  std::string scene = "scenes/paper.scene", size = "320x240", json, markdown;
  int runs = 5, threads = 1;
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
  std::string bin;
  cmd.option("--bin", bin, "where the rt-* executables are").type_name("DIR").default_str("figure4's directory");
  if (int status = cmd.parse(argc, argv); status >= 0) std::exit(status);
  if (!bin.empty()) o.bin = bin;
  if (!fs::exists(o.scene)) usage("--scene: " + o.scene + ": no such file");
  return o;
}

// The configurations built, in the paper's row order, double before float.
std::vector<Config> discover(const fs::path& bin) {
  static const std::regex name("rt-(3dla|3dga|4dla|4dga|5dga)(-(specialized|generic))?-(double|float)");
  std::vector<Config> out;
  for (const auto& entry : fs::directory_iterator(bin)) {
    std::smatch m;
    std::string file = entry.path().filename().string();
    if (!std::regex_match(file, m, name)) continue;
    Config c;
    c.model = m[1];
    c.impl = m[3].matched ? m[3].str() : "none";
    c.precision = m[4];
    c.exe = entry.path();
    out.push_back(std::move(c));
  }
  auto rank = [](const Config& c) {
    static const std::vector<std::string> models = {"3dla", "3dga", "4dla", "4dga", "5dga"};
    int model = int(std::find(models.begin(), models.end(), c.model) - models.begin());
    return std::make_tuple(c.precision == "float", model, c.impl == "specialized" ? 0 : c.impl == "generic" ? 1 : 0);
  };
  std::sort(out.begin(), out.end(), [&](const Config& a, const Config& b) { return rank(a) < rank(b); });
  return out;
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

nlohmann::json render(const Options& o, const Config& c, bool prepass, const fs::path& png, const fs::path& stats) {
  std::vector<std::string> args = {c.exe.string(), "--scene", o.scene, "--out", png.string(), "--size", o.size,
                                   "--threads", std::to_string(o.threads), "--stats-json", stats.string(), "--quiet",
                                   "--model", c.model, "--precision", c.precision};
  if (c.impl != "none") args.insert(args.end(), {"--impl", c.impl});
  if (prepass) args.push_back("--prepass");
  if (int rc = run(args); rc != 0) throw std::runtime_error(c.exe.filename().string() + " exited with status " + std::to_string(rc));
  std::ifstream in(stats);
  return nlohmann::json::parse(in);
}

std::uintmax_t stripped_size(const fs::path& exe, const fs::path& work) {
  fs::path copy = work / (exe.filename().string() + ".stripped");
  if (run({"/usr/bin/strip", "-o", copy.string(), exe.string()}) != 0) throw std::runtime_error("strip failed on " + exe.string());
  return fs::file_size(copy);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The paper's Figure 4 (Pentium III 700 MHz, 2003): full, without BSP, size, memory.
struct PaperRow { const char* full; const char* without; const char* size; const char* memory; };
const std::map<std::string, PaperRow> paper = {
    {"3dla", {"1.00 (23.3 s)", "1.00 (0.99 s)", "52 KB", "6.2 MB"}},
    {"3dga", {"2.56", "1.86", "64 KB", "6.7 MB"}},
    {"4dla", {"1.05", "1.22", "56 KB", "6.4 MB"}},
    {"4dga", {"2.97", "2.62", "72 KB", "7.7 MB"}},
    {"5dga", {"5.71", "4.58", "100 KB", "9.9 MB"}},
};

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  Options o = parse(argc, argv);
  std::vector<Config> configs = discover(o.bin);
  if (configs.empty()) usage("no rt-* executables in " + o.bin.string());
  fs::path work = fs::temp_directory_path() / ("figure4-" + std::to_string(getpid()));
  fs::create_directories(work);
  try {
    int total = o.runs * int(configs.size()), done = 0;
    for (int round = 0; round < o.runs; ++round) {
      for (Config& c : configs) {
        std::cerr << "\rfigure4: round " << round + 1 << "/" << o.runs << ", " << c.exe.filename().string() << " ("
                  << ++done << "/" << total << ")          " << std::flush;
        fs::path png = work / (c.exe.filename().string() + ".png");
        nlohmann::json full = render(o, c, false, png, work / "stats.json");
        nlohmann::json pre = render(o, c, true, work / "prepass.png", work / "stats.json");
        c.full.push_back(full["seconds_render"]);
        c.without_bsp.push_back(pre["seconds_render"]);
        c.peak_rss = std::max(c.peak_rss, full["peak_rss_bytes"].get<long long>());
      }
    }
    std::cerr << "\n";
    for (Config& c : configs) {
      c.stripped_bytes = stripped_size(c.exe, work);
      const Config* base = nullptr;
      for (const Config& b : configs)
        if (b.model == "3dla" && b.precision == c.precision) base = &b;
      if (base) c.diff = rt::compare_images(rt::read_png((work / (base->exe.filename().string() + ".png")).string()),
                                            rt::read_png((work / (c.exe.filename().string() + ".png")).string()));
    }
  } catch (const std::exception& e) {
    std::cerr << "\nfigure4: " << e.what() << "\n";
    fs::remove_all(work);
    return 1;
  }
  fs::remove_all(work);

  nlohmann::json rows = nlohmann::json::array();
  std::ostringstream md;
  md << "Scene " << o.scene << " at " << o.size << ", " << o.threads << " thread(s), median of " << o.runs
     << " alternating rounds (min-max in brackets). Ratios are to 3dla in the same precision.\n\n"
     << "| model | impl | precision | full render | ratio | without BSP | ratio | 2003 full | 2003 w/o BSP | executable (stripped) | peak memory | pixels > 2/255 | mean diff (1/255) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Config& c : configs) {
    const Config* base = nullptr;
    for (const Config& b : configs)
      if (b.model == "3dla" && b.precision == c.precision) base = &b;
    double full = median(c.full), without = median(c.without_bsp);
    double ratio_full = base ? full / median(base->full) : 0, ratio_without = base ? without / median(base->without_bsp) : 0;
    auto range = [](const std::vector<double>& v) {
      return " [" + fixed(*std::min_element(v.begin(), v.end()), 3) + "-" + fixed(*std::max_element(v.begin(), v.end()), 3) + "]";
    };
    const PaperRow& p = paper.at(c.model);
    bool paper_row = c.precision == "double";
    md << "| " << c.model << " | " << c.impl << " | " << c.precision << " | " << fixed(full, 3) << " s" << range(c.full) << " | "
       << fixed(ratio_full, 2) << " | " << fixed(without, 3) << " s" << range(c.without_bsp) << " | " << fixed(ratio_without, 2)
       << " | " << (paper_row ? p.full : "") << " | " << (paper_row ? p.without : "")
       << " | " << c.stripped_bytes << " | " << fixed(double(c.peak_rss) / (1024 * 1024), 1) << " MiB | "
       << c.diff.pixels_over_2_of_255 << " | " << fixed(c.diff.mean_abs_diff, 3) << " |\n";
    rows.push_back({{"model", c.model}, {"impl", c.impl}, {"precision", c.precision}, {"seconds_full", full},
                    {"seconds_without_bsp", without}, {"ratio_full", ratio_full}, {"ratio_without_bsp", ratio_without},
                    {"executable_bytes", c.stripped_bytes}, {"peak_rss_bytes", c.peak_rss},
                    {"pixels_over_2", c.diff.pixels_over_2_of_255}, {"mean_abs_diff", c.diff.mean_abs_diff}});
  }
  md << "\nThe 2003 columns are the paper's Figure 4 (Gaigen 1 for the GA models, shown beside both of our implementations).\n";
  std::cout << md.str();
  if (!o.markdown.empty()) std::ofstream(o.markdown) << md.str();
  if (!o.json.empty()) std::ofstream(o.json) << rows.dump(2) << "\n";
  return 0;
}
