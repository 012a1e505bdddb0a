#pragma once
// The accuracy results as a markdown document (the table, the method, the
// machine) and as a gnuplot PNG of error against full-render time.
#include <string>

#include "../gnuplot.hpp"
#include "accuracy.hpp"

namespace rt::accuracy {

struct Machine {
  std::string cpu;     // /proc/cpuinfo "model name"
  std::string date;    // UTC, YYYY-MM-DD HH:MM
  std::string commit;  // git describe --always --dirty of the source tree
  std::string load;    // 1-minute load average (other work on the machine skews the times)
};
Machine this_machine(const std::string& source_dir);

// One number through a printf format ("%.3f"), for the tables.
std::string format(const char* fmt, double v);
// "1.2e-05", or "0".
std::string sci(double v);

// The table alone: one row per configuration.
std::string markdown_table(const Results& r);
// The table with what it measures, where, and the command that made it.
// `plot_link`: the plot's path relative to the document (empty: no plot).
std::string markdown_document(const Results& r, const Machine& m, const std::string& command,
                              const std::string& plot_link);

// Writes `png` with gnuplot's pngcairo terminal: the median hit point error
// (log scale) against the median full-render time (log scale), one labelled
// point per configuration (the reference, with zero error, is left out).
// Throws std::runtime_error if gnuplot fails.
void write_plot(const Results& r, const std::string& png, const std::string& gnuplot);

using rt::run_gnuplot;  // bench/gnuplot.hpp

}  // namespace rt::accuracy
