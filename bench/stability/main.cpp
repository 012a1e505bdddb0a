// stability: where each model's numbers break (docs/results/stability.md). Case 1, the translation and scale sweeps of
// the scenes (sweep.hpp), and cases 2-8, the stiff cases of each
// computation and the long chains of motions (cases.hpp), through every
// configuration against the long double 3dla reference. Exit status 0 ok, 1 failure, 2 bad command line.
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <sstream>

#include "accuracy.hpp"
#include "app/output_paths.hpp"
#include "assets/error.hpp"
#include "command.hpp"
#include "reference.hpp"
#include "report.hpp"
#include "stability_report.hpp"

namespace fs = std::filesystem;
using namespace rt::stability;
using rt::AtomicFile;

namespace {

struct Cli {
  SweepOptions o;
  std::string size = "160x120", markdown, plot, json, configs;
  std::vector<std::string> before, before_labels;
  int rays = 0;
  bool world_frame = false, no_sweeps = false, no_cases = false, quiet = false, list = false;
};

void add_options(five_models::cli::Command& cmd, Cli& c) {
  c.rays = int(c.o.rays);
  cmd.option("--scene", c.o.scenes, "scenes to sweep (repeatable)").type_name("FILE").capture_default();
  cmd.option("--size", c.size, "image size of the sweeps").type_name("WxH").capture_default();
  cmd.option("--rays", c.rays, "rays replayed per decade for the geometric errors (N >= 1)")
      .type_name("N")
      .at_least(1)
      .capture_default();
  cmd.option("--threads", c.o.threads, "configurations measured at once (1..64)")
      .type_name("N")
      .between(1, 64)
      .capture_default();
  cmd.option("--max-exponent", c.o.max_exponent, "sweep to 10^N (0..15)")
      .type_name("N")
      .between(0, 15)
      .capture_default();
  cmd.option("--configs", c.configs, "only these configurations (see --list)").type_name("ID,...").default_str("all");
  cmd.flag("--world-frame", c.world_frame,
           "sweep with every model in the scene's own coordinates, not World's local frame: each model's own digits");
  cmd.flag("--no-sweeps", c.no_sweeps, "skip case 1");
  cmd.flag("--no-cases", c.no_cases, "skip cases 2-8");
  cmd.option("--markdown", c.markdown, "write the document").type_name("FILE");
  cmd.option("--plot", c.plot, "write the plot (gnuplot)").type_name("FILE.png");
  cmd.option("--json", c.json, "write the break-points as JSON").type_name("FILE");
  cmd.option("--before", c.before, "another run's --json, shown beside this run's break-points (repeatable)")
      .type_name("FILE")
      .one_per_occurrence();
  cmd.option("--before-label", c.before_labels, "what that run was (one per --before, in order)")
      .type_name("TEXT")
      .one_per_occurrence();
  cmd.flag("--list", c.list, "list the configuration ids and exit");
  cmd.flag("--quiet", c.quiet, "no progress on stderr");
}

// The options' checks and conversions, and the output files, before any
// work; throws rt::app::UsageError.
std::vector<std::unique_ptr<AtomicFile>> check(Cli& c, std::vector<Earlier>& earlier) {
  using rt::app::UsageError;
  std::size_t x = c.size.find('x');
  if (x == std::string::npos || std::sscanf(c.size.c_str(), "%dx%d", &c.o.width, &c.o.height) != 2 || c.o.width <= 0 ||
      c.o.height <= 0)
    throw UsageError("--size: expected WxH with positive W and H, got '" + c.size + "'");
  c.o.rays = std::size_t(c.rays);
  c.o.local_frame = !c.world_frame;
  std::stringstream s(c.configs);
  for (std::string id; std::getline(s, id, ',');)
    if (!id.empty()) c.o.only.push_back(id);
  auto ids = rt::accuracy::configuration_ids();
  for (const std::string& id : c.o.only)
    if (std::find(ids.begin(), ids.end(), id) == ids.end())
      throw UsageError("--configs: unknown configuration '" + id + "' (see --list)");
  if (c.list) return {};
  std::vector<std::string> inputs;
  if (!c.no_sweeps)
    for (const std::string& f : c.o.scenes) {
      if (!fs::is_regular_file(f)) throw UsageError("--scene: " + f + ": no such file");
      inputs.push_back(f);
    }
  if (c.before_labels.size() != c.before.size())
    throw UsageError("--before-label: give one label per --before (" + std::to_string(c.before.size()) + " files, " +
                     std::to_string(c.before_labels.size()) + " labels)");
  for (std::size_t i = 0; i < c.before.size(); ++i) {
    std::ifstream in(c.before[i]);
    std::string text(std::istreambuf_iterator<char>(in), {});
    if (!in || !fs::is_regular_file(c.before[i])) throw UsageError("--before: " + c.before[i] + ": cannot read file");
    earlier.push_back({c.before_labels[i], std::move(text)});
    inputs.push_back(c.before[i]);
  }
  if (!c.plot.empty() && c.no_sweeps) throw UsageError("--plot: plots the sweeps, which --no-sweeps skips");
  if (!c.plot.empty() && access(RT_GNUPLOT, X_OK) != 0)
    throw UsageError("--plot: gnuplot not found (Debian package gnuplot-nox)");
  // Each output: a writable place, not an input, not another output; its
  // temporary file now, renamed over it once everything has succeeded.
  std::vector<std::unique_ptr<AtomicFile>> files;
  const std::pair<const char*, const std::string*> outputs[] = {
      {"--markdown", &c.markdown}, {"--plot", &c.plot}, {"--json", &c.json}};
  for (const auto& [flag, path] : outputs) {
    if (path->empty()) {
      files.push_back(nullptr);
      continue;
    }
    rt::app::check_output_path(flag, *path);
    for (const std::string& in : inputs)
      if (rt::app::same_file(*path, in)) throw UsageError(std::string(flag) + ": '" + *path + "' is an input");
    for (const auto& f : files)
      if (f && rt::app::same_file(*path, f->path()))
        throw UsageError(std::string(flag) + ": '" + *path + "' is also another output");
    files.push_back(rt::app::create_output(flag, *path));
  }
  return files;
}

void write_text(AtomicFile& f, const std::string& text) {
  if (std::fwrite(text.data(), 1, text.size(), f.stream()) != text.size())
    throw std::runtime_error(f.path() + ": cannot write");
}

}  // namespace

int main(int argc, char** argv) {
  Cli c;
  five_models::cli::Command cmd("stability",
                                "Break-points of every model under translation and scale, and its stiff cases\n"
                                "(docs/results/stability.md). Exit status 0 ok, 1 failure, 2 bad command line.");
  add_options(cmd, c);
  if (int status = cmd.parse(argc, argv); status >= 0) return status;
  std::vector<Earlier> earlier;
  std::vector<std::unique_ptr<AtomicFile>> files;
  try {
    files = check(c, earlier);
  } catch (const rt::app::UsageError& e) {
    return cmd.usage_error(e.what());
  }
  if (c.list) {
    for (const std::string& id : rt::accuracy::configuration_ids()) std::cout << id << "\n";
    return 0;
  }
  AtomicFile *markdown = files[0].get(), *plot = files[1].get(), *json = files[2].get();
  std::string command = "build/bin/stability";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  bool tty = isatty(2);
  if (!c.quiet)
    c.o.progress = [tty](const std::string& s) {
      if (tty)
        std::cerr << "\r\033[Kstability: " << s << std::flush;
      else
        std::cerr << "stability: " << s << "\n";
    };
  rt::accuracy::Machine machine = rt::accuracy::this_machine(RT_SOURCE_ROOT);
  try {
    std::vector<Sweep> sweeps;
    if (!c.no_sweeps) sweeps = run_sweeps(c.o);
    std::vector<CaseResult> cases;
    if (!c.no_cases) {
      if (c.o.progress) c.o.progress("cases 2-8");
      Configs all;
      all.push_back(rt::accuracy::make_reference());
      for (auto& config : rt::accuracy::sorted_configs(c.o.only)) all.push_back(std::move(config));
      cases = run_cases(all);
    }
    if (!c.quiet && tty) std::cerr << "\r\033[K";
    std::string link;
    if (plot) {
      write_plot(sweeps, *plot, RT_GNUPLOT);
      if (markdown)
        link = fs::absolute(plot->path())
                   .lexically_normal()
                   .lexically_relative(fs::absolute(markdown->path()).lexically_normal().parent_path())
                   .string();
    }
    std::string doc = markdown_document(sweeps, cases, machine, command, earlier, link);
    std::cout << doc;
    if (markdown) write_text(*markdown, doc);
    if (json) write_text(*json, breakpoints_json(sweeps));
    for (const auto& f : files)
      if (f) f->commit();
  } catch (const std::exception& e) {
    if (tty) std::cerr << "\n";
    std::cerr << "stability: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
