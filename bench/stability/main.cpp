// stability: where each model's numbers break (issue 12,
// docs/results/stability.md). Case 1, the translation and scale sweeps of
// the scenes (sweep.hpp), and cases 2-6 and 8, the stiff cases of each
// computation (cases.hpp), through every configuration against the long
// double 3dla reference. Exit status 0 ok, 1 failure, 2 bad command line.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "accuracy.hpp"
#include "assets/error.hpp"
#include "reference.hpp"
#include "report.hpp"
#include "stability_report.hpp"

namespace fs = std::filesystem;
using namespace rt::stability;

int main(int argc, char** argv) {
  CLI::App app{
      "stability: break-points of every model under translation and "
      "scale, and its stiff cases"};
  SweepOptions o;
  std::string size = "160x120", markdown, plot, json, configs;
  std::vector<std::string> before, before_labels;
  bool no_sweeps = false, no_cases = false, quiet = false, list = false;
  app.add_option("--scene", o.scenes, "scenes to sweep")->capture_default_str()->check(CLI::ExistingFile);
  app.add_option("--size", size, "image size WxH of the sweeps")->capture_default_str();
  app.add_option("--rays", o.rays, "rays replayed per point for the geometric errors")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--threads", o.threads, "configurations measured at once")
      ->capture_default_str()
      ->check(CLI::Range(1, 64));
  app.add_option("--max-exponent", o.max_exponent, "sweep to 10^N")->capture_default_str()->check(CLI::Range(0, 15));
  app.add_option("--configs", configs, "comma-separated configuration ids (see --list; default all)");
  bool world_frame = false;
  app.add_flag("--world-frame", world_frame,
               "sweep with every model in the scene's own coordinates, not "
               "World's local frame: each model's own digits");
  app.add_flag("--no-sweeps", no_sweeps, "skip case 1");
  app.add_flag("--no-cases", no_cases, "skip cases 2-6 and 8");
  app.add_option("--markdown", markdown, "write the document here");
  app.add_option("--plot", plot, "write the PNG plot here (gnuplot)");
  app.add_option("--json", json, "write the break-points as JSON here");
  app.add_option("--before", before,
                 "another run's --json, shown beside this run's break-points "
                 "(repeatable)")
      ->check(CLI::ExistingFile);
  app.add_option("--before-label", before_labels, "what that run was (one per --before, in order)");
  app.add_flag("--list", list, "list the configuration ids and exit");
  app.add_flag("--quiet", quiet, "no progress on stderr");
  try {
    app.parse(argc, argv);
    std::size_t x = size.find('x');
    if (x == std::string::npos || std::sscanf(size.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width <= 0 ||
        o.height <= 0)
      throw CLI::ValidationError("--size", "expected WxH with positive W and H, got '" + size + "'");
    std::stringstream s(configs);
    for (std::string id; std::getline(s, id, ',');)
      if (!id.empty()) o.only.push_back(id);
    auto ids = rt::accuracy::configuration_ids();
    for (const std::string& id : o.only)
      if (std::find(ids.begin(), ids.end(), id) == ids.end())
        throw CLI::ValidationError("--configs", "unknown configuration '" + id + "' (see --list)");
    if (before_labels.size() != before.size())
      throw CLI::ValidationError("--before-label", "give one label per --before (" + std::to_string(before.size()) +
                                                       " files, " + std::to_string(before_labels.size()) + " labels)");
    if (!plot.empty() && access(RT_GNUPLOT, X_OK) != 0)
      throw CLI::ValidationError("--plot", "gnuplot not found (Debian package gnuplot-nox)");
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  o.local_frame = !world_frame;
  if (list) {
    for (const std::string& id : rt::accuracy::configuration_ids()) std::cout << id << "\n";
    return 0;
  }
  std::string command = "build/bin/stability";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  bool tty = isatty(2);
  if (!quiet)
    o.progress = [tty](const std::string& s) {
      if (tty)
        std::cerr << "\r\033[Kstability: " << s << std::flush;
      else
        std::cerr << "stability: " << s << "\n";
    };
  rt::accuracy::Machine machine = rt::accuracy::this_machine(RT_SOURCE_ROOT);
  try {
    std::vector<Sweep> sweeps;
    if (!no_sweeps) sweeps = run_sweeps(o);
    std::vector<CaseResult> cases;
    if (!no_cases) {
      if (o.progress) o.progress("cases 2-6 and 8");
      Configs all;
      all.push_back(rt::accuracy::make_reference());
      for (auto& c : rt::accuracy::sorted_configs(o.only)) all.push_back(std::move(c));
      cases = run_cases(all);
    }
    if (!quiet && tty) std::cerr << "\r\033[K";
    std::vector<Earlier> earlier;
    for (std::size_t i = 0; i < before.size(); ++i) {
      std::ifstream in(before[i]);
      earlier.push_back({before_labels[i], std::string(std::istreambuf_iterator<char>(in), {})});
      if (!in) throw std::runtime_error(before[i] + ": cannot read file");
    }
    std::string link;
    if (!plot.empty() && !sweeps.empty()) {
      write_plot(sweeps, plot, RT_GNUPLOT);
      if (!markdown.empty())
        link = fs::absolute(plot)
                   .lexically_normal()
                   .lexically_relative(fs::absolute(markdown).lexically_normal().parent_path())
                   .string();
    }
    std::string doc = markdown_document(sweeps, cases, machine, command, earlier, link);
    std::cout << doc;
    if (!markdown.empty()) {
      std::ofstream out(markdown);
      out << doc;
      if (!out) throw std::runtime_error(markdown + ": cannot write");
    }
    if (!json.empty()) {
      std::ofstream out(json);
      out << breakpoints_json(sweeps);
      if (!out) throw std::runtime_error(json + ": cannot write");
    }
  } catch (const std::exception& e) {
    if (tty) std::cerr << "\n";
    std::cerr << "stability: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
