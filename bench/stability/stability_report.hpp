#pragma once
// The stability results as a markdown document (docs/results/stability.md),
// a JSON record of the break-points (to show a later run beside an earlier
// one), and a gnuplot PNG of image error along the sweeps.
#include <string>
#include <vector>

#include "assets/atomic_file.hpp"
#include "cases.hpp"
#include "report.hpp"  // accuracy's Machine
#include "sweep.hpp"

namespace rt::stability {

// The break-points of every row of every sweep, as JSON text.
std::string breakpoints_json(const std::vector<Sweep>& sweeps);

// Another run's break-points, shown beside this run's: what it was, and its
// breakpoints_json text.
struct Earlier {
  std::string label, json;
};

// `plot_link`: the plot relative to the document (empty: none).
std::string markdown_document(const std::vector<Sweep>& sweeps, const std::vector<CaseResult>& cases,
                              const accuracy::Machine& m, const std::string& command,
                              const std::vector<Earlier>& earlier, const std::string& plot_link);

// Two panels, translation and scale: pixels over 2/255 (percent, log scale)
// against the magnitude, one line per configuration, the paper scene's sweeps;
// written into `png` (the caller commits it).
void write_plot(const std::vector<Sweep>& sweeps, AtomicFile& png, const std::string& gnuplot);

}  // namespace rt::stability
