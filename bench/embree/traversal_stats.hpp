#pragma once
// What the models' traversal does per ray, counted on 3dla double (the tree
// and the decisions are the same in every model, up to rounding): bounding
// sphere tests, node crossings (M::cross) and line-triangle tests
// (M::intersect), in total, per mesh and per ray kind. Counted by a wrapper
// model that forwards to LA3D<double> and counts the calls, so the core is
// untouched.
#include <cstdint>
#include <string>
#include <vector>

#include "core/scene.hpp"
#include "ray_file.hpp"

namespace rt::embree_bench {

struct TraversalStats {
  struct Counts {
    uint64_t rays = 0, spheres = 0, crossings = 0, triangles = 0;
  };
  Counts all;
  Counts by_kind[4];
  std::vector<uint64_t> triangles_by_mesh;  // line-triangle tests per mesh
  std::vector<std::string> mesh_names;
  std::vector<std::size_t> mesh_triangles;
  std::vector<std::size_t> mesh_nodes;
};

TraversalStats traversal_stats(const LoadedScene& scene, const std::vector<RayRecord>& rays);

}  // namespace rt::embree_bench
