// Case 3: closed meshes hit through their shared edges and vertices, by
// rays aimed at each vertex and edge midpoint from outside, jittered by a
// few ulps. Every ray enters the closed surface, so a miss is a leak.
#include "case_support.hpp"

#include <algorithm>
#include <random>
#include <set>
#include <utility>

#include "assets/primitives.hpp"

namespace rt::stability {

CaseResult shared_edges(Configs& configs) {
  CaseResult res{"shared edges and vertices",
                 "A sphere mesh (radius 1, 16 rings, 24 segments) and a box (half extents 1, 0.5, 2) are the "
                 "closed meshes. For each "
                 "vertex and edge midpoint Q, rays from "
                 "3 Q + (0.1, 0.2, 0.3) towards Q, with Q jittered by up to 4 "
                 "ulps per coordinate (seed 3), enter "
                 "the mesh; a ray with no hit is a leak.",
                 {"rays", "leaks", "NaN"},
                 {"float: leaks are counted, not asserted. The model computes "
                  "in float from double inputs, so a "
                  "jitter of 4 double ulps is below its resolution; a float "
                  "leak is a crack of the float "
                  "model's own edge test."},
                 {}};
  std::vector<Mesh> meshes{make_sphere(1, 16, 24), make_box({1, 0.5, 2})};
  for (auto& p : meshes[1].positions) p = add(p, {3, 0, 0});
  for (auto& p : meshes[0].positions) p = add(p, {-3, 0, 0});
  std::vector<RayInput> rays;
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> ulps(-4, 4);
  auto jitter = [&](Vec3d q) {
    for (double& c : q) c = c == 0 ? ulps(rng) * 4.9e-324 : c * (1 + ulps(rng) * 0x1p-53);
    return q;
  };
  for (std::size_t m = 0; m < meshes.size(); ++m) {
    const Mesh& mesh = meshes[m];
    Vec3d centre = m == 0 ? Vec3d{-3, 0, 0} : Vec3d{3, 0, 0};
    std::set<std::pair<uint32_t, uint32_t>> edges;
    for (const auto& t : mesh.triangles)
      for (int j = 0; j < 3; ++j) edges.insert(std::minmax(t[j], t[(j + 1) % 3]));
    std::vector<Vec3d> targets(mesh.positions.begin(), mesh.positions.end());
    for (const auto& [a, b] : edges) targets.push_back(scale(add(mesh.positions[a], mesh.positions[b]), 0.5));
    for (const Vec3d& q : targets) {
      Vec3d Q = jitter(q);
      Vec3d from = add(centre, add(scale(sub(q, centre), 3), {0.1, 0.2, 0.3}));
      rays.push_back(ray(from, sub(Q, from)));
    }
  }
  LoadedScene scene = scene_of(std::move(meshes), {material("solid")}, {0, 0});
  for (auto& c : configs) {
    std::vector<RayAnswer> out = trace_in(*c, scene, rays);
    CaseRow row = row_of(*c);
    std::size_t leaks = 0, nan = 0;
    for (const auto& a : out) {
      if (a.face == kNoFace) ++leaks;
      if (!finite(a)) ++nan;
    }
    row.values = {double(rays.size()), double(leaks), double(nan)};
    if (is_double(*c)) violate(row, leaks, "rays leaked through shared edges or vertices");
    violate(row, nan, "answers with a NaN or Inf");
    res.rows.push_back(row);
  }
  return res;
}

}  // namespace rt::stability
