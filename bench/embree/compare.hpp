#pragma once
// Agreement between two answers to the same recorded rays (a model's
// traversal and Embree's), with edge ties told apart from real disagreements.
//
// Per ray: the same first triangle (or both none) is agreement; then |dt|
// must be within tol.t (else counted as t_off). A different answer is a tie
// when the nearer of the two hits (the one the other engine did not report)
// is a near-miss by construction:
//   edge tie:  the hit point, recomputed in double against that triangle's
//              own vertices, lies within tol.edge of the triangle's boundary
//              (an edge or vertex, shared with a neighbour or a silhouette),
//              or the ray is parallel to the triangle's plane;
//   bound tie: its t lies within tol.t of tmin or of tmax (the other engine
//              put it just outside the query interval).
// Before these: when both hit, at t within tol.t of each other, it is a
// coplanar tie (two surfaces in the same place: the paper scene's glass
// stands on the table, its bottom in the table's top plane).
// Anything else is a mismatch.
#include <cstdint>
#include <string>
#include <vector>

#include "embree_scene.hpp"
#include "ray_file.hpp"

namespace rt::embree_bench {

struct Tolerances {
  double t;     // absolute, scene units
  double edge;  // absolute, scene units
};
// t: 1e-5 x scene radius; edge: 1e-6 x scene radius (R = World::radius, half the
// scene box's diagonal). Float models are compared with 100x looser bounds.
Tolerances default_tolerances(double scene_radius, bool single_precision);

struct Agreement {
  uint64_t rays = 0;
  uint64_t same = 0;        // same first triangle (or both none) ...
  uint64_t same_t_off = 0;  // ... of which |dt| > tol.t
  uint64_t coplanar_ties = 0, edge_ties = 0, bound_ties = 0, mismatches = 0;
  uint64_t hits_a = 0, hits_b = 0;
  double max_dt = 0;                 // over rays with the same triangle
  std::vector<std::string> examples;  // the first few mismatches, described
};

Agreement compare(const std::vector<RayRecord>& rays, const std::vector<Answer>& a, const std::vector<Answer>& b,
                  const std::vector<MeshVertices>& geometry, Tolerances tol, std::size_t max_examples = 5);

// The answers the recording itself holds (the recorded first hits).
std::vector<Answer> recorded_answers(const std::vector<RayRecord>& rays);

}  // namespace rt::embree_bench
