// accuracy: every configuration's numerical error against the long double
// reference, beside its full-render time (docs/results/accuracy.md).
//
//   accuracy [--scene FILE] [--size WxH] [--rays N] [--runs N] [--configs ID,...]
//            [--with-reference] [--times-json FILE] [--markdown FILE] [--plot FILE.png]
//            [--list] [--quiet]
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
#include "report.hpp"

namespace fs = std::filesystem;
using namespace rt::accuracy;

namespace {

const char* kUsage =
    "usage: accuracy [--scene FILE] [--size WxH] [--rays N] [--runs N] [--configs ID,...]\n"
    "                [--with-reference] [--times-json FIGURE4.json] [--markdown FILE] [--plot FILE.png]\n"
    "                [--list] [--quiet]\n";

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

Cli parse(int argc, char** argv) {
  Cli c;
  c.command = "build/bin/accuracy";
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    c.command += " " + a;
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(a + " needs a value");
      c.command += std::string(" ") + argv[i + 1];
      return argv[++i];
    };
    if (a == "--scene") {
      c.o.scene = value();
    } else if (a == "--size") {
      std::string v = value();
      std::size_t x = v.find('x');
      if (x == std::string::npos) throw UsageError("--size: expected WxH, got '" + v + "'");
      c.o.width = int(positive("--size", v.substr(0, x)));
      c.o.height = int(positive("--size", v.substr(x + 1)));
    } else if (a == "--rays") {
      c.o.max_rays = std::size_t(positive(a, value()));
    } else if (a == "--runs") {
      c.o.runs = int(positive(a, value()));
    } else if (a == "--configs") {
      std::stringstream s(value());
      for (std::string id; std::getline(s, id, ',');)
        if (!id.empty()) c.o.only.push_back(id);
      if (c.o.only.empty()) throw UsageError("--configs: expected a comma-separated list of ids (see --list)");
    } else if (a == "--with-reference") {
      c.o.with_reference = true;
    } else if (a == "--times-json") {
      c.o.times_json = value();
    } else if (a == "--markdown") {
      c.markdown = value();
    } else if (a == "--plot") {
      c.plot = value();
    } else if (a == "--list") {
      c.list = true;
    } else if (a == "--quiet") {
      c.quiet = true;
    } else if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      std::exit(0);
    } else {
      throw UsageError("unknown option '" + a + "'");
    }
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
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  Cli c;
  try {
    c = parse(argc, argv);
  } catch (const UsageError& e) {
    std::cerr << "accuracy: error: " << e.what() << "\n" << kUsage;
    return 2;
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
        link = fs::absolute(c.plot).lexically_normal().lexically_relative(fs::absolute(c.markdown).lexically_normal().parent_path()).string();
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
