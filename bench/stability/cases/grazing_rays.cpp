// Case 2: rays grazing a plane of triangles, parallel to it, in it, with a
// -0.0 component, and starting exactly on the kd-tree's split planes (the
// grid lines, where its candidate planes are).
#include "case_support.hpp"

#include <cmath>
#include <random>

namespace rt::stability {

CaseResult grazing_rays(Configs& configs) {
  CaseResult res{"grazing and parallel rays",
                 "A 10x10 grid of squares (200 triangles) over [-5, 5]^2 in "
                 "the plane y = 0. Rays through a point "
                 "P of the plane with d.n = +-1e-8 and +-1e-15 (|d| ~ 1) from "
                 "10 units away must hit at P; rays "
                 "parallel to the plane 1 unit above it (d.n = 0 and -0.0) "
                 "must miss; rays in the plane must give "
                 "no NaN (hit or miss both allowed); rays starting exactly on "
                 "a split plane (x = 1, z = -2) and "
                 "going straight down, onto a shared edge, must hit.",
                 {"rays", "NaN", "missed", "false hits", "max |p - P|"},
                 {"float: the rays with d.n = +-1e-15 are not asserted (the "
                  "line's direction is rounded to 2^-24 "
                  "relative, so its crossing with the plane can move by 10 x "
                  "2^-24 / 1e-15 ~ 1e9 units); their "
                  "results are counted in the table."},
                 {}};
  LoadedScene scene = scene_of({grid(10, 5)}, {material("plane")}, {0});
  struct Expect {
    RayInput r;
    enum { Hit, Miss, Any } what;
    Vec3d at;
    bool float_asserted = true;
  };
  std::vector<Expect> rays;
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-4.5, 4.5);
  for (int k = 0; k < 40; ++k) {
    Vec3d P{u(rng), 0, u(rng)};
    for (double s : {1e-8, -1e-8, 1e-15, -1e-15}) {
      Vec3d d = normalized({1, s, 0.25});
      rays.push_back({ray(sub(P, scale(d, 10)), d), Expect::Hit, P, std::abs(s) > 1e-12});
    }
    rays.push_back({ray({P[0], 1, P[2]}, {1, 0, 0.3}), Expect::Miss, {}});
    rays.push_back({ray({P[0], 1, P[2]}, {-1, -0.0, -0.0}), Expect::Miss, {}});
    rays.push_back({ray({P[0], 0, P[2]}, {1, 0, 0.3}), Expect::Any, {}});
    rays.push_back({ray({P[0], -0.0, P[2]}, {-0.0, 0, 1}), Expect::Any, {}});
  }
  for (double z : {-3.7, 0.4, 2.2}) {
    rays.push_back({ray({1, 3, z}, {0, -1, 0}), Expect::Hit, {1, 0, z}});
    rays.push_back({ray({1, 3, z}, {-0.0, -1, -0.0}), Expect::Hit, {1, 0, z}});
    rays.push_back({ray({z, 3, -2}, {0, -1, 0}), Expect::Hit, {z, 0, -2}});
  }
  for (auto& c : configs) {
    std::vector<RayInput> in;
    for (const auto& e : rays) in.push_back(e.r);
    std::vector<RayAnswer> out = trace_in(*c, scene, in);
    CaseRow row = row_of(*c);
    std::size_t nan = 0, missed = 0, false_hits = 0;
    double worst = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const Expect& e = rays[i];
      bool asserted = is_double(*c) || e.float_asserted;
      if (!finite(out[i])) ++nan;
      if (e.what == Expect::Hit) {
        if (out[i].face == kNoFace) {
          if (asserted) ++missed;
        } else if (asserted) {
          worst = std::max(worst, distance(out[i].point, e.at));
        }
      }
      if (e.what == Expect::Miss && out[i].face != kNoFace) ++false_hits;
    }
    row.values = {double(rays.size()), double(nan), double(missed), double(false_hits), worst};
    violate(row, nan, "answers with a NaN or Inf");
    violate(row, missed, "grazing or split-plane rays missed the plane");
    violate(row, false_hits, "parallel rays hit the plane");
    // A hit point is off by the crossing's rounding: |P| eps / |d.n| for
    // the 1e-8 rays, eps the type's epsilon.
    double tol = (is_double(*c) ? 1e-16 : 6e-8) * 20 / 1e-8;
    if (worst > tol) row.violations.push_back("a grazing hit is " + std::to_string(worst) + " from P");
    res.rows.push_back(row);
  }
  return res;
}

}  // namespace rt::stability
