#include "tools/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace rt {
namespace {

// The byte write_png stores for a value.
int quantize(float v) {
  const float c = std::isnan(v) ? 0.0f : std::clamp(v, 0.0f, 1.0f);
  return int(c * 255.0f + 0.5f);
}

bool nan_or_black(const float* px) {
  if (std::isnan(px[0]) || std::isnan(px[1]) || std::isnan(px[2])) return true;
  return quantize(px[0]) == 0 && quantize(px[1]) == 0 && quantize(px[2]) == 0;
}

void check_sizes(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height)
    throw std::invalid_argument("image sizes differ: " + std::to_string(a.width) + "x" + std::to_string(a.height) +
                                " and " + std::to_string(b.width) + "x" + std::to_string(b.height));
}

}  // namespace

ImageDiff compare_images(const Image& reference, const Image& image) {
  check_sizes(reference, image);
  ImageDiff d;
  d.pixels = std::size_t(reference.width) * std::size_t(reference.height);
  double sum = 0;
  int worst = 0;
  for (int y = 0; y < reference.height; ++y)
    for (int x = 0; x < reference.width; ++x) {
      const float* r = reference.at(x, y);
      const float* p = image.at(x, y);
      if (nan_or_black(p) && !nan_or_black(r)) ++d.nan_or_black_where_reference_is_not;
      int m = 0;
      for (int k = 0; k < 3; ++k) {
        int diff = std::abs(quantize(r[k]) - quantize(p[k]));
        sum += diff;
        m = std::max(m, diff);
      }
      if (m > 2) ++d.pixels_over_2_of_255;
      worst = std::max(worst, m);
    }
  d.mean_abs_diff = d.pixels ? sum / (3.0 * double(d.pixels)) : 0.0;
  d.max_abs_diff = worst;
  return d;
}

Image difference_image(const Image& reference, const Image& image, double gain) {
  check_sizes(reference, image);
  Image out = make_image(reference.width, reference.height);
  for (int y = 0; y < reference.height; ++y)
    for (int x = 0; x < reference.width; ++x) {
      const float* r = reference.at(x, y);
      const float* p = image.at(x, y);
      float* o = out.at(x, y);
      if (nan_or_black(p) && !nan_or_black(r)) {
        o[0] = 1, o[1] = 0, o[2] = 1;
        continue;
      }
      for (int k = 0; k < 3; ++k) o[k] = float(std::min(1.0, gain * std::abs(quantize(r[k]) - quantize(p[k])) / 255.0));
    }
  return out;
}

}  // namespace rt
