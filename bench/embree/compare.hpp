#pragma once
// Agreement between two answers to the same recorded rays (a model's
// traversal and Embree's), with edge ties told apart from real disagreements.
//
// Per ray: the same first triangle (or both none) is agreement; then |dt|
// must be within tol.t (else counted as t_off). Otherwise look at the nearer
// of the two hits (the one the other engine did not report), recomputed in
// double against its triangle's own vertices. Both answers must be real hits
// (the ray meets the triangle at the reported t, up to the tolerances); then
// the difference is a tie when
//   edge tie:     the nearer hit lies within tol.edge of its triangle's
//                 boundary (an edge or a vertex, shared with a neighbour or
//                 a silhouette), or the ray is parallel to the triangle;
//   bound tie:    its t lies within tol.t of tmin or of tmax (the other
//                 engine put it just outside the query interval);
//   coplanar tie: the other answer is a real hit within tol.t of it (two
//                 surfaces in the same place).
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
  double max_dt = 0;                  // over rays with the same triangle
  std::vector<std::string> examples;  // the first few mismatches, described
};

// a[i], b[i]: the two engines' answers to rays[i] ("first", "second" in the examples).
Agreement compare(const std::vector<RayRecord>& rays, const std::vector<Answer>& a, const std::vector<Answer>& b,
                  const std::vector<MeshVertices>& geometry, Tolerances tol, std::size_t max_examples = 5);

// The answers the recording itself holds (the recorded first hits).
std::vector<Answer> recorded_answers(const std::vector<RayRecord>& rays);

}  // namespace rt::embree_bench
