#include "report.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace rt::accuracy {

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}
std::string sci(double v) { return v == 0 ? "0" : format("%.1e", v); }

namespace {

// The first line of a command's output, or "" on failure.
std::string first_line_of(const std::string& command) {
  std::string line;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buf[256];
    if (std::fgets(buf, sizeof buf, p)) line = buf;
    pclose(p);
  }
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
  return line;
}

}  // namespace

Machine this_machine(const std::string& source_dir) {
  Machine m;
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);)
    if (line.rfind("model name", 0) == 0 && line.find(':') != std::string::npos) {
      m.cpu = line.substr(line.find(':') + 2);
      break;
    }
  if (m.cpu.empty()) m.cpu = "unknown CPU";
  std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  m.date = buf;
  m.commit = first_line_of("git -C '" + source_dir + "' describe --always --dirty --abbrev=12 2>/dev/null");
  if (m.commit.empty()) m.commit = "unknown";
  std::ifstream loadavg("/proc/loadavg");
  double one = -1;
  if (loadavg >> one) m.load = format("%.2f", one);
  return m;
}

std::string markdown_table(const Results& r) {
  std::ostringstream md;
  md << "| configuration | full render (s) | hit point median | hit point max | reflected median | reflected max"
        " | refracted median | refracted max | faces differ | PSNR (dB) | pixels > 2/255 |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& row : r.rows) {
    const GeometricError& g = row.geometry;
    std::string time = row.seconds.empty() ? "-" : format("%.3f", row.seconds_median);
    if (row.seconds.size() > 1) {
      auto [lo, hi] = std::minmax_element(row.seconds.begin(), row.seconds.end());
      time += " [" + format("%.3f", *lo) + "-" + format("%.3f", *hi) + "]";
    }
    md << "| " << row.info.label() << " | " << time << " | " << sci(g.point.median) << " | " << sci(g.point.max)
       << " | " << sci(g.reflected.median) << " | " << sci(g.reflected.max) << " | " << sci(g.refracted.median) << " | "
       << sci(g.refracted.max) << " | " << g.face_differs << " (" << format("%.3f", 100 * g.face_differs_fraction())
       << " %) | " << (std::isinf(row.image.psnr_db) ? std::string("inf") : format("%.1f", row.image.psnr_db)) << " | "
       << row.image.pixels_over_2 << " |\n";
  }
  return md.str();
}

std::string markdown_document(const Results& r, const Machine& m, const std::string& command,
                              const std::string& plot_link) {
  std::ostringstream md;
  md << "# Accuracy against run time\n\n"
     << "Every configuration's numerical error against a long double reference, beside its full-render time "
        "(the error against run time). Written by `build/bin/accuracy` (`bench/accuracy/`); regenerate with\n\n"
     << "```\n"
     << command << "\n```\n\n"
     << "Machine: " << m.cpu << " (" << std::thread::hardware_concurrency() << " cores"
     << (m.load.empty() ? std::string() : ", load average " + m.load + " when the run started") << "); " << m.date
     << "; commit " << m.commit << ".\n\n"
     << "Scene `" << r.scene << "` at " << r.width << "x" << r.height << "; the reference render traced "
     << r.rays_traced << " rays, of which " << r.rays_sampled
     << " (evenly spaced in render order) are replayed by every configuration. ";
  if (r.times_from_figure4)
    md << "Times: figure4's median full render (its `--json` output, which must be of the same scene and size).\n\n";
  else
    md << "Times: median of " << r.runs << " single-thread full renders per configuration (min-max in brackets), "
       << "in alternating rounds A B C ... A B C ...; the render phase only, BSP traversal included, scene loading and "
          "BSP build excluded, as figure4's \"full render\".\n\n";
  md << markdown_table(r) << "\n";
  if (!plot_link.empty()) md << "![median hit point error against full-render time](" << plot_link << ")\n\n";
  md << "## What is measured\n\n"
     << "- **Reference**: the 3dla model (`raytracer/models/la3d.hpp`, a template on its scalar) instantiated with "
        "`long double` inside this tool only. On x86-64 that is the x87 80-bit format: a 64-bit significand, 11 bits "
        "(about 2000 times) finer than double, in hardware. `__float128` would be finer still but is emulated in "
        "software (tens of times slower), and is not a `std::floating_point`, so the Model concept rejects it; long "
        "double's rounding is 2000 times below double's, which is what a reference for double needs.\n"
     << "- **Rays**: recorded from the reference's own render (every kind: primary, shadow, reflected, refracted), "
        "each stored as two points in double, its reference point a and b = a + R u (R the scene radius). Every "
        "configuration, the reference too, builds its line from these same numbers, `M::line(M::point(a), "
        "M::point(b))`, finds the nearest hit by its own world and BSP traversal (`World<M>::nearest`, with its own "
        "epsilon, skipping the face the ray leaves), and at the hit reflects and refracts the line in the hit face's "
        "plane (`M::reflect`, `M::refract` with `plane_of(face)`; eta from the material's index when it is "
        "transparent, else 1.5, entering or leaving by the model's own `cos_angle`).\n"
     << "- **Read back** through the Model concept: the hit point by `M::coordinates`, a line's unit direction by "
        "`M::cos_angle(line, axis)` against the model's own lines along the three axes (one coordinate, no rounding).\n"
     << "- **Geometric error**, over the rays whose nearest face is the reference's: hit point |p - p_ref| / R, "
        "directions |u - u_ref| (refracted: where both refract). **Faces differ**: rays whose nearest face, or miss, "
        "is not the reference's (near edges and grazing hits: there the other columns would measure a different "
        "surface, so those rays are left out of them).\n"
     << "- **Image error**: the configuration's render against the reference's, on the 8-bit values written to PNG: "
        "PSNR, and pixels with a channel more than 2/255 off.\n"
     << "- The plot shows the median hit point error (log scale) against the full-render time (log scale).\n";
  return md.str();
}

void write_plot(const Results& r, const std::string& png, const std::string& gnuplot) {
  namespace fs = std::filesystem;
  struct Point {
    std::string label;
    double time, error, label_y = 0;
  };
  std::vector<Point> pts;
  for (const Row& row : r.rows)
    if (row.info.precision != rt::Precision::long_double && row.geometry.point.median > 0 && row.seconds_median > 0)
      pts.push_back({row.info.label(), row.seconds_median, row.geometry.point.median});
  if (pts.empty()) throw std::runtime_error("plot: no configuration with a non-zero error and a time");
  // Labels beside their points, pushed up (in log units) just enough not to
  // overlap the labels already placed at a similar time.
  double lo = pts[0].error, hi = pts[0].error;
  double tmin = pts[0].time, tmax = pts[0].time;
  for (const Point& p : pts) {
    lo = std::min(lo, p.error), hi = std::max(hi, p.error);
    tmin = std::min(tmin, p.time), tmax = std::max(tmax, p.time);
  }
  double decades = std::log10(hi / lo) + 2, gap = decades * 16 / 520;  // ~16 px per label line
  // A label spans about 5.5 px per character of the ~860 px wide plot, in log10 units of time.
  double per_char = std::log10(tmax * 3.5 / (tmin / 1.6)) * 5.5 / 860;
  auto span = [&](const Point& p) {
    double x = std::log10(p.time * 1.06);
    return std::make_pair(x, x + per_char * double(p.label.size()));
  };
  std::sort(pts.begin(), pts.end(), [](const Point& a, const Point& b) { return a.error < b.error; });
  for (std::size_t i = 0; i < pts.size(); ++i) {
    double y = std::log10(pts[i].error);
    auto [a0, a1] = span(pts[i]);
    for (std::size_t j = 0; j < i; ++j) {
      auto [b0, b1] = span(pts[j]);
      if (a0 < b1 && b0 < a1) y = std::max(y, std::log10(pts[j].label_y) + gap);
    }
    pts[i].label_y = std::pow(10.0, y);
  }
  fs::path dir = fs::temp_directory_path() / ("accuracy-plot-" + std::to_string(getpid()));
  fs::create_directories(dir);
  {
    std::ofstream data(dir / "points.dat");
    for (const Point& p : pts)
      data << '"' << p.label << "\" " << format("%.17g", p.time) << ' ' << format("%.17g", p.error) << ' '
           << format("%.17g", p.label_y) << ' ' << (p.label.find("float") != std::string::npos ? 1 : 0) << "\n";
    std::ofstream script(dir / "plot.gp");
    script << "set terminal pngcairo size 960,640 font 'Sans,10'\n"
           << "set output '" << png << "'\n"
           << "set title \"Median hit point error against full-render time (" << r.scene << ", " << r.width << "x"
           << r.height << ", 1 thread)\"\n"
           << "set logscale xy\nset grid\nset format y '10^{%T}'\n"
           << "set xlabel 'full render, 1 thread (s)'\n"
           << "set ylabel 'median hit point error |p - p_{ref}| / R'\n"
           << "set xrange [" << format("%.6g", tmin / 1.6) << ":" << format("%.6g", tmax * 3.5) << "]\n"
           << "set offsets 0, 0, graph 0.08, graph 0.08\n"
           << "set key top right\n"
           << "plot '" << (dir / "points.dat").string()
           << "' using 2:($5==0?$3:1/0) with points pt 7 ps 1.3 lc rgb '#1f5fa8' title 'double', \\\n"
           << "     '' using 2:($5==1?$3:1/0) with points pt 5 ps 1.3 lc rgb '#c0392b' title 'float', \\\n"
           << "     '' using 2:3:($2*0.05):($4-$3) with vectors nohead lc rgb '#a0a0a0' notitle, \\\n"
           << "     '' using ($2*1.06):4:1 with labels left font ',8' notitle\n";
  }
  try {
    run_gnuplot((dir / "plot.gp").string(), gnuplot);
  } catch (...) {
    fs::remove_all(dir);
    throw;
  }
  fs::remove_all(dir);
}

}  // namespace rt::accuracy
