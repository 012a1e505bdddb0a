#pragma once
// Case 1 of the stability suite: the scene translated by d (1, 1, 1) for d
// on a 1-2-5 grid from 10^0 to 10^12, and scaled by s from 10^-12 to 10^12,
// rendered by every configuration and compared with the truth: the long
// double reference's render of the scene where it is (scale 1, offset 0),
// since a move changes nothing in the ideal image (scene_transform.hpp).
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "config.hpp"
#include "errors.hpp"

namespace rt::stability {

// A configuration is broken at a point when more than 1% of the pixels
// differ from the truth by more than 2/255, and past its onset over 0.1%
// (the outside review's definitions).
inline constexpr double kOnsetFraction = 0.001, kBrokenFraction = 0.01;

enum class Axis { Translate, Scale };

struct SweepOptions {
  std::vector<std::string> scenes{"scenes/paper.scene"};
  int width = 160, height = 120;
  std::size_t rays = 5000;                // rays replayed per decade for the geometric errors (the
                                          // break-points are the images')
  int threads = 2;                        // configurations measured at once, each along a whole axis
  bool generic_every_decade_only = true;  // generic configurations at 10^k only
                                          // (their renders are 8-18x slower)
  int max_exponent = 12;                  // translations up to 10^max, scales 10^-max .. 10^max
  std::vector<std::string> only;          // configuration ids (empty: all)
  bool local_frame = true;                // false: every model in the scene's own coordinates (World)
  std::function<void(const std::string&)> progress;
};

struct Cell {
  bool measured = false;              // false: skipped (generic between decades, or broken twice before)
  double bad_fraction = 0;            // pixels over 2/255 against the truth
  std::size_t nan_pixels = 0;         // pixels with a NaN or Inf channel
  std::size_t black_pixels = 0;       // pure black where the truth is not
  accuracy::GeometricError geometry;  // replayed rays against the moved reference (at the decades)
};

struct Row {
  rt::Config info;          // the reference row first
  std::vector<Cell> cells;  // one per point
};

struct Sweep {
  std::string scene;
  Axis axis;
  std::vector<double> points;  // translation d or scale s, in the order run
                               // (scales: 1 down, then up)
  std::vector<Row> rows;
  bool local_frame = true;  // SweepOptions::local_frame of the run
};

struct BreakPoints {
  double onset = 0, broken = 0;  // the smallest |magnitude| past the threshold,
                                 // 0: never on the grid
};

// 1, 2, 5, 10, ... up to 10^max (max >= 0).
std::vector<double> grid_1_2_5(int max_exponent);
bool is_decade(double v);

// Runs both axes on every scene. Throws InputError for scene problems.
std::vector<Sweep> run_sweeps(const SweepOptions& o);

// Over a row's measured cells: for Translate, the smallest d with the
// fraction past each threshold; for Scale, the largest s < 1 (`down`) or
// smallest s > 1 (up).
BreakPoints translate_breaks(const Sweep& s, const Row& r);
BreakPoints scale_breaks(const Sweep& s, const Row& r, bool down);

}  // namespace rt::stability
