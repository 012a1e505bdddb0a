#include "stability_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace rt::stability {

namespace {

using accuracy::format;
using accuracy::sci;

std::string mag(double v) { return v == 0 ? "—" : format("%.0e", v); }
std::string percent(double f) { return f == 0 ? "0" : format(f < 0.001 ? "%.3f" : "%.2f", 100 * f); }
std::string axis_name(Axis a) { return a == Axis::Translate ? "translate" : "scale"; }

struct Breaks {
  BreakPoints translate, down, up;
};

// scene -> label -> break-points, from this run's sweeps.
std::map<std::string, std::map<std::string, Breaks>> collect(const std::vector<Sweep>& sweeps) {
  std::map<std::string, std::map<std::string, Breaks>> out;
  for (const Sweep& s : sweeps)
    for (const Row& r : s.rows) {
      Breaks& b = out[s.scene][r.info.label()];
      if (s.axis == Axis::Translate)
        b.translate = translate_breaks(s, r);
      else
        b.down = scale_breaks(s, r, true), b.up = scale_breaks(s, r, false);
    }
  return out;
}

std::string pair(const BreakPoints& b) { return mag(b.onset) + " / " + mag(b.broken); }

}  // namespace

std::string breakpoints_json(const std::vector<Sweep>& sweeps) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [scene, rows] : collect(sweeps))
    for (const auto& [label, b] : rows) {
      auto bp = [](const BreakPoints& p) { return nlohmann::json{{"onset", p.onset}, {"broken", p.broken}}; };
      j[scene][label] = {{"translate", bp(b.translate)}, {"scale_down", bp(b.down)}, {"scale_up", bp(b.up)}};
    }
  return j.dump(2) + "\n";
}

std::string markdown_document(const std::vector<Sweep>& sweeps, const std::vector<CaseResult>& cases,
                              const accuracy::Machine& m, const std::string& command,
                              const std::vector<Earlier>& earlier, const std::string& plot_link) {
  std::ostringstream o;
  o << "# Numerical stability: where each model breaks\n\n"
    << "Made by `" << command << "` (`scripts/results.sh`), " << m.date << ", commit " << m.commit << ", " << m.cpu
    << ".\n\n"
    << "Every configuration renders each scene moved by `d (1, 1, 1)` and "
       "scaled by `s` about the origin "
       "(`bench/stability/scene_transform.hpp`: vertices, lights, camera and "
       "bump heights, in double before any "
       "model sees them). The truth is the long double 3dla reference's render "
       "of the scene where it is: a move "
       "changes nothing in the ideal image. A configuration's **onset** is the "
       "smallest magnitude on the 1-2-5 "
       "grid where more than 0.1% of the pixels differ from the truth by more "
       "than 2/255, and it is **broken** "
       "past 1%; scaling down, it is the largest such `s` below 1. `—`: never "
       "on the grid (10^0 to 10^12, "
       "10^-12 to 10^12). "
       "The generic implementations run at the decades only (their renders are "
       "8-18x slower; their equations are "
       "the specialized ones'). A configuration broken at two points in a row "
       "is not run further in that "
       "direction.\n\n"
    << "Limit: in float, a pixel black where the truth is not (■ below) can be a ray through a shared edge of a "
       "closed mesh that misses both triangles. Each triangle's barycentric weights (the paper's inside test, one "
       "triangle at a time) round by about eps |q| / h, q the hit point in the local frame and h the triangle's "
       "height, so two neighbours can both reject a ray that close to their edge. The sweeps count such pixels; "
       "the float limit that ctest holds is the watertightness test's (`tests/models/traversal_checks.hpp`: no "
       "leak at jitters down to 1e-4 of the radius in float, 1e-9 in double).\n\n";
  auto now = collect(sweeps);
  std::vector<nlohmann::json> prev;
  for (const Earlier& e : earlier) {
    try {
      prev.push_back(nlohmann::json::parse(e.json));
    } catch (const nlohmann::json::exception& x) {
      throw std::runtime_error(e.label + ": not stability --json output (" + x.what() + ")");
    }
  }
  std::vector<std::string> scenes;  // in the order swept (the command line's)
  for (const Sweep& s : sweeps)
    if (std::find(scenes.begin(), scenes.end(), s.scene) == scenes.end()) scenes.push_back(s.scene);
  const bool local = std::all_of(sweeps.begin(), sweeps.end(), [](const Sweep& s) { return s.local_frame; });
  for (const std::string& scene : scenes) {
    const auto& rows = now.at(scene);
    o << "## Break-points: " << scene << "\n\n";
    o << "onset / broken: translation d, scale s below 1 (down) and above (up). **This run**: "
      << (local ? "the local frame." : "every model in the scene's own coordinates (`--world-frame`).");
    for (std::size_t i = 0; i < earlier.size(); ++i) o << " **(" << i + 1 << ")**: " << earlier[i].label << ".";
    o << "\n\n| configuration | translate | scale down | scale up |";
    for (std::size_t i = 0; i < earlier.size(); ++i)
      o << " (" << i + 1 << ") translate | (" << i + 1 << ") scale down | (" << i + 1 << ") scale up |";
    o << "\n|---|---|---|---|";
    for (std::size_t i = 0; i < earlier.size(); ++i) o << "---|---|---|";
    o << "\n";
    for (const Sweep& s : sweeps) {
      if (s.scene != scene || s.axis != Axis::Translate) continue;
      for (const Row& r : s.rows) {
        const Breaks& b = rows.at(r.info.label());
        o << "| " << r.info.label() << " | " << pair(b.translate) << " | " << pair(b.down) << " | " << pair(b.up)
          << " |";
        for (const nlohmann::json& p : prev) {
          auto get = [&](const char* axis) {
            if (!p.contains(scene) || !p[scene].contains(r.info.label())) return std::string("n/a");
            const auto& x = p[scene][r.info.label()][axis];
            return mag(x["onset"].get<double>()) + " / " + mag(x["broken"].get<double>());
          };
          o << " " << get("translate") << " | " << get("scale_down") << " | " << get("scale_up") << " |";
        }
        o << "\n";
      }
    }
    o << "\n";
  }
  if (!plot_link.empty()) o << "![image error along the sweeps](" << plot_link << ")\n\n";
  for (const Sweep& s : sweeps) {
    o << "## " << s.scene << ", " << axis_name(s.axis) << ": pixels over 2/255 (%)\n\n";
    std::vector<std::size_t> cols;
    for (std::size_t p = 0; p < s.points.size(); ++p)
      if (is_decade(s.points[p])) cols.push_back(p);
    o << "| configuration |";
    for (std::size_t p : cols) o << " " << mag(s.points[p]) << " |";
    o << "\n|---|";
    for (std::size_t i = 0; i < cols.size(); ++i) o << "---:|";
    o << "\n";
    for (const Row& r : s.rows) {
      o << "| " << r.info.label() << " |";
      for (std::size_t p : cols) {
        const Cell& c = r.cells[p];
        o << " " << (c.measured ? percent(c.bad_fraction) : "") << (c.nan_pixels ? " NaN" : "")
          << (c.black_pixels ? " ■" + std::to_string(c.black_pixels) : "") << " |";
      }
      o << "\n";
    }
    o << "\n`NaN`: some pixel is NaN or Inf; `■N`: N pixels black where the "
         "truth is not. Empty: not run.\n\n";
    o << "Per computation, against the reference's own render of the moved "
         "scene (replayed rays): fraction of "
         "rays whose first face differs, and the largest hit point error |p - "
         "p_ref| / R, as `faces% / "
         "point`:\n\n| configuration |";
    for (std::size_t p : cols) o << " " << mag(s.points[p]) << " |";
    o << "\n|---|";
    for (std::size_t i = 0; i < cols.size(); ++i) o << "---:|";
    o << "\n";
    for (std::size_t k = 1; k < s.rows.size(); ++k) {
      const Row& r = s.rows[k];
      o << "| " << r.info.label() << " |";
      for (std::size_t p : cols) {
        const Cell& c = r.cells[p];
        o << " " << (c.measured ? percent(c.geometry.face_differs_fraction()) + " / " + sci(c.geometry.point.max) : "")
          << " |";
      }
      o << "\n";
    }
    o << "\n";
  }
  for (const CaseResult& c : cases) {
    o << "## " << c.name << "\n\n" << c.description << "\n\n";
    for (const std::string& l : c.limits) o << "- Limit: " << l << "\n";
    o << "\n| configuration |";
    for (const std::string& col : c.columns) o << " " << col << " |";
    o << " invariants |\n|---|";
    for (std::size_t i = 0; i < c.columns.size(); ++i) o << "---:|";
    o << "---|\n";
    for (const CaseRow& r : c.rows) {
      o << "| " << r.info.label() << " |";
      for (double v : r.values)
        o << " " << (v == std::floor(v) && std::abs(v) < 1e9 ? format("%.0f", v) : sci(v)) << " |";
      std::string broken;
      for (const std::string& v : r.violations) broken += (broken.empty() ? "" : "; ") + v;
      o << " " << (broken.empty() ? "hold" : "**" + broken + "**") << " |\n";
    }
    o << "\n";
  }
  return o.str();
}

void write_plot(const std::vector<Sweep>& sweeps, AtomicFile& png, const std::string& gnuplot) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("stability-plot-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path drawn = dir / "plot.png";
  std::ostringstream script;
  script << "set terminal pngcairo size 1200,560 font 'Sans,9'\nset output '" << drawn.string() << "'\n"
         << "set multiplot layout 1,2\nset logscale xy\nset grid\nset format x "
            "'10^{%T}'\n"
         << "set ylabel 'pixels over 2/255 (%)'\nset yrange [0.005:100]\nset "
            "key outside bottom center horizontal "
            "font ',7' maxrows 6\n";
  const std::string scene = sweeps.empty() ? "" : sweeps[0].scene;
  for (Axis axis : {Axis::Translate, Axis::Scale}) {
    const Sweep* s = nullptr;
    for (const Sweep& w : sweeps)
      if (w.scene == scene && w.axis == axis) s = &w;
    if (!s) continue;
    script << "set title '" << scene << ": " << (axis == Axis::Translate ? "translated by d (1,1,1)" : "scaled by s")
           << " (0 plotted at 0.005)'\n"
           << "set xlabel '" << (axis == Axis::Translate ? "d" : "s") << "'\n";
    script << "plot ";
    for (std::size_t k = 0; k < s->rows.size(); ++k) {
      const Row& r = s->rows[k];
      fs::path data = dir / (std::to_string(int(axis)) + "_" + std::to_string(k) + ".dat");
      std::ofstream d(data);
      std::vector<std::pair<double, double>> pts;
      for (std::size_t p = 0; p < s->points.size(); ++p)
        if (r.cells[p].measured) pts.push_back({s->points[p], std::max(0.005, 100 * r.cells[p].bad_fraction)});
      std::sort(pts.begin(), pts.end());
      for (auto [x, y] : pts) d << format("%.17g", x) << ' ' << format("%.17g", y) << "\n";
      bool dbl = r.info.precision != rt::Precision::f32;
      script << (k ? ", \\\n     " : "") << "'" << data.string() << "' using 1:2 with linespoints pt " << (dbl ? 7 : 5)
             << " ps 0.5 dt " << (r.info.impl == rt::Impl::generic ? 2 : 1) << " title '" << r.info.label() << "'";
    }
    script << "\n";
  }
  script << "unset multiplot\n";
  {
    std::ofstream f(dir / "plot.gp");
    f << script.str();
  }
  try {
    accuracy::run_gnuplot((dir / "plot.gp").string(), gnuplot);
    std::ifstream in(drawn, std::ios::binary);
    const std::string bytes(std::istreambuf_iterator<char>(in), {});
    if (!in || std::fwrite(bytes.data(), 1, bytes.size(), png.stream()) != bytes.size())
      throw std::runtime_error(png.path() + ": cannot copy gnuplot's " + drawn.string());
  } catch (...) {
    fs::remove_all(dir);
    throw;
  }
  fs::remove_all(dir);
}

}  // namespace rt::stability
