#include "assets/texture.hpp"

#include <cmath>

namespace rt {

namespace {

// Wraps any integer into 0..n-1, negative ones too.
int wrap(long long i, int n) {
  const long long m = i % n;
  return int(m < 0 ? m + n : m);
}

}  // namespace

Vec3d Texture::sample(double u, double v) const {
  if (image.width <= 0 || image.height <= 0 || !std::isfinite(u) || !std::isfinite(v)) return {0, 0, 0};
  // Far from 0 (an OBJ's uvs may be as large as a float), wrap first so that
  // the pixel index fits its integer; near 0 the result is the same either way.
  if (!(std::abs(u) < 1e9)) u -= std::floor(u);
  if (!(std::abs(v) < 1e9)) v -= std::floor(v);
  // Continuous pixel coordinates with centres at integers; rows run top down.
  const double x = u * image.width - 0.5;
  const double y = (1 - v) * image.height - 0.5;
  const double x0 = std::floor(x), y0 = std::floor(y);
  const double fx = x - x0, fy = y - y0;
  const int xa = wrap((long long)x0, image.width), xb = wrap((long long)x0 + 1, image.width);
  const int ya = wrap((long long)y0, image.height), yb = wrap((long long)y0 + 1, image.height);
  Vec3d c{};
  for (int k = 0; k < 3; ++k) {
    const double top = (1 - fx) * image.at(xa, ya)[k] + fx * image.at(xb, ya)[k];
    const double bottom = (1 - fx) * image.at(xa, yb)[k] + fx * image.at(xb, yb)[k];
    c[k] = (1 - fy) * top + fy * bottom;
  }
  return c;
}

double Texture::height(double u, double v) const {
  const Vec3d c = sample(u, v);
  return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
}

Vec2d Texture::gradient(double u, double v) const {
  if (image.width <= 0 || image.height <= 0) return {0, 0};
  const double du = 1.0 / image.width, dv = 1.0 / image.height;
  return {(height(u + du, v) - height(u - du, v)) / (2 * du), (height(u, v + dv) - height(u, v - dv)) / (2 * dv)};
}

}  // namespace rt
