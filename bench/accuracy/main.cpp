// accuracy: every configuration's numerical error against the long double
// reference, beside its full-render time (docs/results/accuracy.md).
//
//   accuracy [--scene FILE] [--size WxH] [--rays N] [--runs N] [--configs
//   ID,...]
//            [--with-reference] [--times-json FILE] [--markdown FILE] [--plot
//            FILE.png]
//            [--list] [--quiet] [--help] [--version]
//
// Prints the table on stdout. Exit status 0 ok, 1 bad input or failure,
// 2 bad command line.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "accuracy.hpp"
#include "assets/error.hpp"
#include "command.hpp"
#include "report.hpp"

namespace fs = std::filesystem;
using namespace rt::accuracy;

namespace {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

long positive(const std::string& flag, const std::string& v) {
  try {
    std::size_t used = 0;
    long n = std::stol(v, &used);
    if (used == v.size() && n > 0) return n;
  } catch (const std::exception&) {
  }
  throw UsageError(flag + ": expected a positive integer, got '" + v + "'");
}

void check_output(const std::string& flag, const std::string& path) {
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir)) throw UsageError(flag + ": directory '" + dir.string() + "' does not exist");
  if (fs::is_directory(path)) throw UsageError(flag + ": '" + path + "' is a directory");
}

struct Cli {
  Options o;
  std::string markdown, plot;
  bool list = false, quiet = false;
  std::string command;  // as stated in the document
};

void add_options(five_models::cli::Command& cmd, Cli& c, std::string& size, std::string& rays, std::string& runs,
                 std::string& configs) {
  cmd.option("--scene", c.o.scene, "the scene").capture_default().type_name("FILE");
  cmd.option("--size", size, "the image size").type_name("WxH").default_str("the scene's");
  cmd.option("--rays", rays, "at most this many rays per configuration (N >= 1)")
      .type_name("N")
      .default_str(std::to_string(c.o.max_rays));
  cmd.option("--runs", runs, "timed renders per configuration, in alternating rounds (N >= 1)")
      .type_name("N")
      .default_str(std::to_string(c.o.runs));
  cmd.option("--configs", configs, "only these configurations (see --list)").type_name("ID,...").default_str("all");
  cmd.flag("--with-reference", c.o.with_reference, "also measure a second reference against the first (a self-check)");
  cmd.option("--times-json", c.o.times_json, "take the full-render times from figure4 --json")
      .type_name("FIGURE4.json");
  cmd.option("--markdown", c.markdown, "write the document").type_name("FILE");
  cmd.option("--plot", c.plot, "plot error against time (gnuplot)").type_name("FILE.png");
  cmd.flag("--list", c.list, "list the configuration ids and exit");
  cmd.flag("--quiet", c.quiet, "no progress on stderr");
}

// The options' checks and conversions after parsing; throws UsageError.
void check(Cli& c, const std::string& size, const std::string& rays, const std::string& runs,
           const std::string& configs, const five_models::cli::Command& cmd) {
  if (!size.empty()) {
    std::size_t x = size.find('x');
    if (x == std::string::npos) throw UsageError("--size: expected WxH, got '" + size + "'");
    c.o.width = int(positive("--size", size.substr(0, x)));
    c.o.height = int(positive("--size", size.substr(x + 1)));
  }
  if (!rays.empty()) c.o.max_rays = std::size_t(positive("--rays", rays));
  if (!runs.empty()) c.o.runs = int(positive("--runs", runs));
  auto given = cmd.given();
  if (std::find(given.begin(), given.end(), "--configs") != given.end()) {
    std::stringstream s(configs);
    for (std::string id; std::getline(s, id, ',');)
      if (!id.empty()) c.o.only.push_back(id);
    if (c.o.only.empty()) throw UsageError("--configs: expected a comma-separated list of ids (see --list)");
  }
  // Everything that can be checked before the work starts.
  if (!c.list && !fs::is_regular_file(c.o.scene)) throw UsageError("--scene: " + c.o.scene + ": no such file");
  if (!c.o.times_json.empty() && !fs::is_regular_file(c.o.times_json))
    throw UsageError("--times-json: " + c.o.times_json + ": no such file");
  if (!c.markdown.empty()) check_output("--markdown", c.markdown);
  if (!c.plot.empty()) {
    check_output("--plot", c.plot);
    if (access(RT_GNUPLOT, X_OK) != 0) throw UsageError("--plot: gnuplot not found (Debian package gnuplot-nox)");
  }
  if (!c.o.only.empty()) {
    auto ids = configuration_ids();
    for (const std::string& id : c.o.only)
      if (std::find(ids.begin(), ids.end(), id) == ids.end())
        throw UsageError("--configs: unknown configuration '" + id + "' (see --list)");
  }
}

}  // namespace

int main(int argc, char** argv) {
  Cli c;
  c.command = "build/bin/accuracy";  // as stated in the document
  for (int i = 1; i < argc; ++i) c.command += std::string(" ") + argv[i];
  std::string size, rays, runs, configs;
  five_models::cli::Command cmd(
      "accuracy",
      "Every configuration's numerical error against the long double reference, beside its\n"
      "full-render time (docs/results/accuracy.md). Exit status 0 ok, 1 bad input or failure,\n"
      "2 bad command line.");
  add_options(cmd, c, size, rays, runs, configs);
  if (int status = cmd.parse(argc, argv); status >= 0) return status;
  try {
    check(c, size, rays, runs, configs, cmd);
  } catch (const UsageError& e) {
    return cmd.usage_error(e.what());
  }
  if (c.list) {
    for (const std::string& id : configuration_ids()) std::cout << id << "\n";
    return 0;
  }
  bool tty = isatty(2);
  if (!c.quiet)
    c.o.progress = [tty](const std::string& s) {
      if (tty)
        std::cerr << "\r\033[Kaccuracy: " << s << std::flush;
      else
        std::cerr << "accuracy: " << s << "\n";
    };
  Machine machine = this_machine(RT_SOURCE_ROOT);  // before the run: its load average and date
  try {
    Results r = run_accuracy(c.o);
    if (!c.quiet && tty) std::cerr << "\r\033[K";
    std::cout << markdown_table(r);
    if (!c.plot.empty()) write_plot(r, c.plot, RT_GNUPLOT);
    if (!c.markdown.empty()) {
      std::string link;
      if (!c.plot.empty())
        link = fs::absolute(c.plot)
                   .lexically_normal()
                   .lexically_relative(fs::absolute(c.markdown).lexically_normal().parent_path())
                   .string();
      std::ofstream out(c.markdown);
      out << markdown_document(r, machine, c.command, link);
      if (!out) throw std::runtime_error(c.markdown + ": cannot write");
    }
  } catch (const std::exception& e) {
    if (tty) std::cerr << "\n";
    std::cerr << "accuracy: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
