#include "errors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tools/image_compare.hpp"

namespace rt::accuracy {

namespace {

Real distance(const Vec3L& a, const Vec3L& b) {
  Real dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

// The byte write_png stores (as tools/image_compare.cpp quantises).
int quantize(float v) {
  const float c = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
  return int(c * 255.0f + 0.5f);
}

}  // namespace

Summary summarize(std::vector<double> v) {
  Summary s;
  s.n = v.size();
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  std::size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  s.max = v.back();
  return s;
}

GeometricError compare_rays(const std::vector<RayAnswer>& ref, const std::vector<RayAnswer>& got, double scene_radius) {
  if (ref.size() != got.size()) throw std::invalid_argument("compare_rays: different numbers of rays");
  GeometricError e;
  e.rays = ref.size();
  std::vector<double> point, reflected, refracted;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const RayAnswer &r = ref[i], &g = got[i];
    if (r.face != g.face) {
      ++e.face_differs;
      continue;
    }
    if (r.face == kNoFace) continue;
    point.push_back(double(distance(g.point, r.point) / Real(scene_radius)));
    reflected.push_back(double(distance(g.reflected, r.reflected)));
    if (r.refracts && g.refracts) refracted.push_back(double(distance(g.refracted, r.refracted)));
  }
  e.point = summarize(std::move(point));
  e.reflected = summarize(std::move(reflected));
  e.refracted = summarize(std::move(refracted));
  return e;
}

ImageError compare_image(const Image& reference, const Image& image) {
  ImageError e;
  e.pixels_over_2 = compare_images(reference, image).pixels_over_2_of_255;  // throws on a size mismatch
  double sum = 0;
  for (std::size_t i = 0; i < reference.rgb.size(); ++i) {
    double d = quantize(reference.rgb[i]) - quantize(image.rgb[i]);
    sum += d * d;
  }
  double mse = reference.rgb.empty() ? 0 : sum / double(reference.rgb.size());
  e.psnr_db = mse == 0 ? std::numeric_limits<double>::infinity() : 10 * std::log10(255.0 * 255.0 / mse);
  return e;
}

}  // namespace rt::accuracy
