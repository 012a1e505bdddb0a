// Case 4: zero-area triangles must never be hit; needles and tiny
// triangles are hit where the reference hits them.
#include "case_support.hpp"

#include <cmath>
#include <random>

namespace rt::stability {

CaseResult degenerate_triangles(Configs& configs) {
  CaseResult res{"degenerate triangles",
                 "Zero-area triangles (three collinear corners, exactly: corners on a "
                 "2^-10 grid and their midpoint; "
                 "two equal corners; all three equal) hit by rays "
                 "aimed at points of their segment; needles of aspect ratio 1e6 (length "
                 "1, width 1e-6) hit at "
                 "their centroid; triangles with edges of 1e-6 seen from 1e3 away, aimed "
                 "at their centroid. Not "
                 "through load_scene, which drops zero-area triangles: these reach the "
                 "models.",
                 {"rays", "degenerate hits", "needle misses", "tiny misses", "NaN"},
                 {"float: the tiny triangles seen from 1e3 away are not asserted: the "
                  "ray's origin rounds to "
                  "2^-24 x 1e3 = 6e-5, sixty times the triangle's size.",
                  "float: needle misses are counted, not asserted: a width of 1e-6 at "
                  "coordinates near 1 is 16 "
                  "float ulps, and the edge tests round by several."},
                 {}};
  Mesh degenerate, needles, tiny;
  std::vector<RayInput> rays;
  std::vector<int> kind;  // 0 degenerate, 1 needle, 2 tiny
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1, 1);
  // Corners on a grid of 2^-10, so that b - a, the midpoint and every
  // model's products of them are exact: the triangles are exactly flat.
  auto dyadic = [&] { return std::round(u(rng) * 1024) / 1024; };
  for (int k = 0; k < 30; ++k) {
    Vec3d a{dyadic(), dyadic(), dyadic()}, b{dyadic(), dyadic(), dyadic()};
    uint32_t base = uint32_t(degenerate.positions.size());
    degenerate.positions.insert(degenerate.positions.end(), {a, b, scale(add(a, b), 0.5), a, b, a, a, a});
    degenerate.triangles.push_back({base, base + 1, base + 2});      // collinear
    degenerate.triangles.push_back({base + 3, base + 4, base + 5});  // two equal corners
    degenerate.triangles.push_back({base + 5, base + 6, base + 7});  // a point
    for (double w : {0.1, 0.5, 0.9}) {
      Vec3d q = add(scale(a, w), scale(b, 1 - w));
      Vec3d from = add(q, {0.3, 2, 0.1});
      rays.push_back(ray(from, sub(q, from)));
      kind.push_back(0);
    }
    rays.push_back(ray(add(a, {0, 1, 0}), {0, -1, 0}));
    kind.push_back(0);
  }
  for (int k = 0; k < 30; ++k) {
    Vec3d a{u(rng), u(rng), 5 + u(rng)}, axis = normalized({u(rng), u(rng), 0}), side{-axis[1], axis[0], 0};
    uint32_t base = uint32_t(needles.positions.size());
    Vec3d b = add(a, axis), c = add(a, add(scale(axis, 0.5), scale(side, 1e-6)));
    needles.positions.insert(needles.positions.end(), {a, b, c});
    needles.triangles.push_back({base, base + 1, base + 2});
    Vec3d centroid = scale(add(a, add(b, c)), 1.0 / 3);
    rays.push_back(ray(add(centroid, {0, 0, 2}), {0, 0, -1}));
    kind.push_back(1);
  }
  for (int k = 0; k < 30; ++k) {
    Vec3d a{-20 + u(rng), u(rng), u(rng)};
    uint32_t base = uint32_t(tiny.positions.size());
    Vec3d b = add(a, {1e-6, 0, 0}), c = add(a, {0, 1e-6, 0});
    tiny.positions.insert(tiny.positions.end(), {a, b, c});
    tiny.triangles.push_back({base, base + 1, base + 2});
    Vec3d centroid = scale(add(a, add(b, c)), 1.0 / 3);
    Vec3d from = add(centroid, scale(normalized({0.2, 0.1, 1}), 1e3));
    rays.push_back(ray(from, sub(centroid, from)));
    kind.push_back(2);
  }
  // The flat triangles in a scene of their own: its frame's origin is then
  // the centre of their grid-aligned box, so they stay exactly flat in it.
  LoadedScene flat = scene_of({degenerate}, {material("m")}, {0});
  LoadedScene thin = scene_of({needles, tiny}, {material("m")}, {0, 0});
  for (auto& c : configs) {
    std::vector<RayInput> flat_rays, thin_rays;
    for (std::size_t i = 0; i < rays.size(); ++i) (kind[i] == 0 ? flat_rays : thin_rays).push_back(rays[i]);
    std::vector<RayAnswer> out = trace_in(*c, flat, flat_rays);
    for (RayAnswer a : trace_in(*c, thin, thin_rays)) {
      if (a.face != kNoFace) a.face = pack_face(face_mesh(a.face) + 1, face_index(a.face));  // meshes 1, 2 as before
      out.push_back(a);
    }
    std::vector<int> kinds;
    for (int k : kind)
      if (k == 0) kinds.push_back(k);
    for (int k : kind)
      if (k != 0) kinds.push_back(k);
    CaseRow row = row_of(*c);
    std::size_t hits = 0, needle = 0, small = 0, nan = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const RayAnswer& a = out[i];
      if (!finite(a)) ++nan;
      if (kinds[i] == 0 && a.face != kNoFace) ++hits;
      if (kinds[i] == 1 && (a.face == kNoFace || face_mesh(a.face) != 1)) ++needle;
      if (kinds[i] == 2 && (a.face == kNoFace || face_mesh(a.face) != 2)) ++small;
    }
    row.values = {double(rays.size()), double(hits), double(needle), double(small), double(nan)};
    violate(row, hits, "hits on zero-area triangles");
    violate(row, nan, "answers with a NaN or Inf");
    if (is_double(*c)) {
      violate(row, needle, "needles missed at their centroid");
      violate(row, small, "tiny triangles missed from 1e3 away");
    }
    res.rows.push_back(row);
  }
  return res;
}

}  // namespace rt::stability
