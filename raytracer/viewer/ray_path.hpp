#pragma once
// A pixel's ray paths in several models, aligned ray by ray (spawn order), with
// the largest distance between the models' hit points: why two models differ
// at a pixel. Plain C++; the window shows format_paths().
#include <optional>
#include <string>
#include <vector>

#include "viewer/model_render.hpp"

namespace rt::viewer {

struct PathRow {
  int index = 0;
  RayKind kind = RayKind::Primary;  // of the first model that has this ray
  int depth = 0;
  std::vector<std::optional<RayStep>> steps;  // per path (model); empty when its path is shorter
  double max_distance = 0;  // the largest distance between two models' hit points (0 when fewer than two hit)
  bool differs = false;     // kinds, depths, faces or hit/no hit differ, or a model has no such ray
};

std::vector<PathRow> align_paths(const std::vector<RayPath>& paths);
const char* kind_name(RayKind k);
// The table the window shows: per ray, one line per model with the face and
// the hit point, and the largest distance between the hit points.
std::string format_paths(const std::vector<RayPath>& paths, int x, int y);

}  // namespace rt::viewer
