// Case 5: the model's own sphere test (M::intersect(line, sphere), the
// bounding spheres of the core): tangent lines, origins on the surface and
// inside. In the conformal model a tangent line is the point pair of radius^2 ~ 0.
#include "case_support.hpp"

#include <array>
#include <cmath>
#include <random>

namespace rt::stability {

CaseResult spheres(Configs& configs) {
  CaseResult res{"spheres",
                 "A sphere of radius 1.7 at (0.3, -0.2, 0.1) (seed 5): lines "
                 "tangent to it moved inwards or "
                 "outwards by 1e-12 and 1e-6 of the radius (in the conformal model, point "
                 "pairs with r.r ~ 0), origins on the "
                 "surface and halfway inside. Inward tangents must hit; "
                 "origins inside and on the surface must "
                 "hit with t0 <= 0 <= t1 (on the surface to within 4 sqrt(eps) "
                 "of the radius, eps the type's unit roundoff: a root near "
                 "tangency keeps half the digits); no NaN. Outward "
                 "tangents that hit are counted: the Model concept allows a "
                 "looser interval.",
                 {"lines", "NaN", "inner misses", "inside wrong", "outer hits"},
                 {"float: the tangents moved by 1e-12 are not asserted (below "
                  "float's 2^-24 resolution), nor "
                  "those by 1e-6 (16 float ulps of the radius; the squared "
                  "terms of a sphere test leave about "
                  "half the digits)."},
                 {}};
  const std::array<double, 3> c{0.3, -0.2, 0.1};
  const double r = 1.7;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  struct Line {
    RayInput in;
    int kind;  // 0 inner tangent 1e-12, 1 outer 1e-12, 2 inner 1e-6, 3 outer
               // 1e-6, 4 on the surface, 5 inside
  };
  std::vector<Line> lines;
  Vec3d C{c[0], c[1], c[2]};
  for (int k = 0; k < 50; ++k) {
    Vec3d n = normalized({g(rng), g(rng), g(rng)}), t = normalized({g(rng), g(rng), g(rng)});
    double nt = detail::dot(t, n);
    Vec3d d = normalized(sub(t, scale(n, nt)));  // tangent direction
    const double offsets[4] = {1 - 1e-12, 1 + 1e-12, 1 - 1e-6, 1 + 1e-6};
    for (int j = 0; j < 4; ++j) lines.push_back({ray(sub(add(C, scale(n, r * offsets[j])), scale(d, 5)), d), j});
    lines.push_back({ray(add(C, scale(n, r)), t), 4});
    lines.push_back({ray(add(C, scale(n, 0.5 * r)), t), 5});
  }
  for (auto& cfg : configs) {
    CaseRow row = row_of(*cfg);
    std::size_t nan = 0, inner = 0, inside = 0, outer = 0;
    bool dbl = is_double(*cfg);
    // Near tangency a sphere test's square root leaves half the digits: 4
    // sqrt(eps).
    const double surface_tol = 4 * std::sqrt(dbl ? 0x1p-53 : 0x1p-24);
    for (const Line& l : lines) {
      accuracy::SphereAnswer a = cfg->sphere(l.in, c, r);
      if (a.hit && (std::isnan(a.t0) || std::isnan(a.t1))) ++nan;
      if (l.kind == 0 && dbl && !a.hit) ++inner;
      if (l.kind == 2 && dbl && !a.hit) ++inner;
      if (l.kind == 1 || l.kind == 3) outer += a.hit;
      if (l.kind == 4 && (!a.hit || a.t0 > surface_tol * r || a.t1 < -surface_tol * r)) ++inside;
      if (l.kind == 5 && (!a.hit || !(a.t0 < 0 && a.t1 > 0))) ++inside;
    }
    row.values = {double(lines.size()), double(nan), double(inner), double(inside), double(outer)};
    violate(row, nan, "sphere intervals with a NaN");
    violate(row, inner, "lines just inside the sphere reported as missing it");
    violate(row, inside, "origins inside or on the sphere without 0 in [t0, t1]");
    res.rows.push_back(row);
  }
  return res;
}

}  // namespace rt::stability
