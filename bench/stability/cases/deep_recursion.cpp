// Case 8: recursion: two facing mirrors, glass inside glass.
#include "case_support.hpp"

#include <cmath>
#include <stdexcept>

#include "assets/primitives.hpp"
#include "tools/image_compare.hpp"

namespace rt::stability {

CaseResult deep_recursion(Configs& configs) {
  CaseResult res{
      "deep recursion",
      "Two facing mirrors (reflectivity 1, so no ray falls under "
      "the weight cutoff) seen at a slant, at "
      "depth 10 and 60, and glass spheres nested three deep (ior "
      "1.5, 1.33, 1.5) at depth 20, rendered "
      "at 40x30 and compared with the reference's render; depth "
      "1000 must be refused with the limit "
      "(limits.hpp: 64).",
      {"pixels", "NaN pixels", "mirrors d10 > 2/255", "mirrors d60 > 2/255", "nested > 2/255", "d1000 refused"},
      {"The image columns are counted, not asserted: a slanted ray "
       "bouncing 60 times between mirrors "
       "magnifies its rounding by the bounces; NaN pixels and the "
       "refusal are asserted."},
      {}};
  Mesh a = make_box({3, 3, 0.1}), b = make_box({3, 3, 0.1});
  for (auto& p : a.positions) p = add(p, {0, 0, -2});
  for (auto& p : b.positions) p = add(p, {0, 0, 2});
  LoadedScene mirrors = scene_of({a, b}, {material("mirror", 0, 1, 1)}, {0, 0});
  mirrors.desc.camera.position = {0.3, 0.2, 1.5};
  mirrors.desc.camera.look_at = {0.5, 0.3, -2};
  mirrors.desc.lights[0].position = {0, 2.5, 0};
  mirrors.desc.background = {0.3, 0.3, 0.4};
  LoadedScene nested = scene_of(
      {make_sphere(1, 24, 32), make_sphere(0.7, 24, 32), make_sphere(0.4, 24, 32), grid(4, 6)},
      {material("glass", 0.9, 1.5, 0.05), material("water", 0.9, 1.33, 0.05), material("floor")}, {0, 1, 0, 2});
  for (auto& p : nested.meshes[3].positions) p = add(p, {0, -1.2, 0});
  nested.desc.camera.position = {0.5, 1.5, 4};
  nested.desc.camera.look_at = {0, 0, 0};
  auto render = [](Config& c, const LoadedScene& s, int depth) {
    RenderSettings rs;
    rs.width = 40, rs.height = 30, rs.max_depth = depth;
    Image im;
    with_world(c, s, rs, [&] { c.render(im); });
    return im;
  };
  auto nan_pixels = [](const Image& im) {
    std::size_t n = 0;
    for (float v : im.rgb) n += !std::isfinite(v);
    return n;
  };
  Config& ref = *configs[0];
  Image r10 = render(ref, mirrors, 10), r60 = render(ref, mirrors, 60), rn = render(ref, nested, 20);
  for (auto& c : configs) {
    Image i10 = render(*c, mirrors, 10), i60 = render(*c, mirrors, 60), in = render(*c, nested, 20);
    bool refused = false;
    try {
      render(*c, mirrors, 1000);
    } catch (const std::invalid_argument&) {
      refused = true;
    }
    std::size_t nan = nan_pixels(i10) + nan_pixels(i60) + nan_pixels(in);
    CaseRow row = row_of(*c);
    row.values = {double(3 * 40 * 30),
                  double(nan),
                  double(compare_images(r10, i10).pixels_over_2_of_255),
                  double(compare_images(r60, i60).pixels_over_2_of_255),
                  double(compare_images(rn, in).pixels_over_2_of_255),
                  refused ? 1.0 : 0.0};
    violate(row, nan, "pixels with a NaN or Inf");
    if (!refused) row.violations.push_back("depth 1000 was not refused");
    res.rows.push_back(row);
  }
  return res;
}

}  // namespace rt::stability
