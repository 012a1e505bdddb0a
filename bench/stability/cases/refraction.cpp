// Case 6: refraction at and around the critical angle, at normal incidence,
// with eta = 1, at grazing entry, and through a flat slab.
#include "case_support.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "assets/primitives.hpp"

namespace rt::stability {

CaseResult refraction(Configs& configs) {
  const double ior = 1.5, critical = std::asin(1 / ior);
  CaseResult res{"refraction",
                 "A glass slab (ior 1.5, 1 unit thick, |x|, |z| < 5) and one "
                 "of ior 1. From inside the slab, rays "
                 "meet its top face at the critical angle asin(1/1.5) and 1e-9 "
                 "and 1e-6 rad past it (total "
                 "internal reflection) and 1e-6 rad before it (refracts); from "
                 "outside, at normal incidence "
                 "(refracted = incident), at 89.9999 degrees (grazing entry: a "
                 "unit direction at about the "
                 "critical angle), and through ior 1 (refracted = incident). "
                 "Through the slab, each model follows "
                 "its own refracted line to the bottom face: the exit "
                 "direction must equal the entry direction and "
                 "the exit point be displaced by the analytic offset.",
                 {"rays", "NaN", "wrong TIR", "max |u - u_exact|", "slab: max |u_out - u_in|", "slab: max exit error"},
                 {"float: rays 1e-9 rad past the critical angle are not "
                  "asserted (cos of the angle in float moves "
                  "by 6e-8, more than 1e-9); float's tolerances are 1e-5 for "
                  "directions and exit points, double's "
                  "1e-12."},
                 {}};
  Mesh slab = make_box({5, 0.5, 5}), thin = make_box({5, 0.5, 5});
  for (auto& p : thin.positions) p = add(p, {0, -10, 0});
  LoadedScene scene = scene_of({slab, thin}, {material("glass", 1, ior), material("air", 1, 1)}, {0, 1});
  struct Ray {
    RayInput in;
    int kind;  // 0 TIR expected, 1 refracts to u, 2 no NaN only, 3 TIR expected
               // in double only, 4 refracts
    Vec3d u;
  };
  std::vector<Ray> rays;
  auto inside = [&](double theta, double phi) {
    Vec3d d{std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
    return ray({0.1, 0, 0.2}, d);
  };
  for (double phi : {0.0, 0.7, 2.1, 4.0}) {
    rays.push_back({inside(critical, phi), 2, {}});
    rays.push_back({inside(critical + 1e-9, phi), 3, {}});
    rays.push_back({inside(critical + 1e-6, phi), 0, {}});
    rays.push_back({inside(critical + 0.2, phi), 0, {}});
    rays.push_back({inside(critical - 1e-6, phi), 4, {}});
    Vec3d down{0, -1, 0};
    rays.push_back({ray({std::cos(phi), 3, std::sin(phi)}, down), 1, down});
    Vec3d through = normalized({std::cos(phi), -1, std::sin(phi)});
    rays.push_back({ray(sub({0, -9.5, 0}, scale(through, 2)), through), 1, through});
    double g = (90 - 1e-4) * std::numbers::pi / 180;
    rays.push_back({ray({-4 * std::cos(phi), 0.5 + 4 * std::cos(g) / std::sin(g), -4 * std::sin(phi)},
                        {std::cos(phi) * std::sin(g), -std::cos(g), std::sin(phi) * std::sin(g)}),
                    2,
                    {}});
  }
  // The slab: entry at angle a from the normal, in the plane of phi.
  std::vector<RayInput> entries;
  std::vector<Vec3d> entry_dirs, exits;
  for (double a : {0.1, 0.5, 0.9, 1.3})
    for (double phi : {0.3, 2.5}) {
      Vec3d d{std::sin(a) * std::cos(phi), -std::cos(a), std::sin(a) * std::sin(phi)};
      Vec3d hit{0.2, 0.5, -0.1};
      entries.push_back(ray(sub(hit, scale(d, 2)), d));
      entry_dirs.push_back(d);
      // Snell: sin b = sin a / ior; the exit is 1 unit down, tan b sideways.
      double b = std::asin(std::sin(a) / ior);
      exits.push_back({hit[0] + std::tan(b) * std::cos(phi), -0.5, hit[2] + std::tan(b) * std::sin(phi)});
    }
  for (auto& c : configs) {
    bool dbl = is_double(*c);
    double tol = dbl ? 1e-12 : 1e-5;
    std::vector<RayInput> in;
    for (const auto& r : rays) in.push_back(r.in);
    // The rays; then through the slab: the model's own refracted line, from
    // its own hit point, in its own frame.
    std::vector<RayAnswer> out, first, second;
    with_world(*c, scene, trace_settings(), [&] {
      out = trace(*c, in);
      c->trace(in_frame(*c, entries), first);
      std::vector<RayInput> inner;
      for (const auto& a : first) {
        RayInput r;
        r.a = {double(a.point[0]), double(a.point[1]), double(a.point[2])};
        r.b = {double(a.point[0] + a.refracted[0]), double(a.point[1] + a.refracted[1]),
               double(a.point[2] + a.refracted[2])};
        r.tmax = std::numeric_limits<double>::infinity();
        r.skip = a.face;
        inner.push_back(r);
      }
      c->trace(inner, second);
      const LocalFrame& f = c->frame();
      for (RayAnswer& a : second)
        for (int i = 0; i < 3; ++i) a.point[i] = Real(f.origin[i]) + Real(f.unit) * a.point[i];
    });
    std::size_t nan = 0, tir = 0, missed = 0;
    double worst = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const RayAnswer& a = out[i];
      if (!finite(a)) ++nan;
      if (a.face == kNoFace) {
        ++missed;  // every one of these rays meets a slab
        continue;
      }
      if ((rays[i].kind == 0 || (rays[i].kind == 3 && dbl)) && a.refracts) ++tir;
      if (rays[i].kind == 4 && !a.refracts) ++tir;
      if (rays[i].kind == 1) {
        if (!a.refracts)
          ++tir;
        else
          worst = std::max(worst, distance(a.refracted, rays[i].u));
      }
    }
    double parallel = 0, offset = 0;
    std::size_t lost = 0;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      if (!first[i].refracts || !second[i].refracts) {
        ++lost;
        continue;
      }
      parallel = std::max(parallel, distance(second[i].refracted, entry_dirs[i]));
      offset = std::max(offset, distance(second[i].point, exits[i]));
    }
    CaseRow row = row_of(*c);
    row.values = {double(rays.size() + 2 * entries.size()), double(nan), double(tir), worst, parallel, offset};
    violate(row, nan, "answers with a NaN or Inf");
    violate(row, tir,
            "rays with total internal reflection where there is none, or none "
            "where there is");
    violate(row, missed, "rays missed the slab");
    violate(row, lost, "slab rays that did not pass through");
    if (worst > tol) row.violations.push_back("a refracted direction is " + std::to_string(worst) + " off");
    if (parallel > tol) row.violations.push_back("a slab's exit direction is " + std::to_string(parallel) + " off");
    if (offset > tol) row.violations.push_back("a slab's exit point is " + std::to_string(offset) + " off");
    res.rows.push_back(row);
  }
  return res;
}

}  // namespace rt::stability
