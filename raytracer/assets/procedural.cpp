#include "assets/procedural.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace rt {

namespace {

// A 32-bit integer mixer (xorshift-multiply rounds): well spread output for
// nearby inputs, so neighbouring lattice points are uncorrelated.
uint32_t mix(uint32_t h) {
  h ^= h >> 16;
  h *= 0x7feb352dU;
  h ^= h >> 15;
  h *= 0x846ca68bU;
  h ^= h >> 16;
  return h;
}

int positive_mod(int a, int n) {
  const int m = a % n;
  return m < 0 ? m + n : m;
}

// Quintic fade: C2-continuous interpolation, so bump gradients have no creases.
double fade(double t) { return t * t * t * (t * (t * 6 - 15) + 10); }
double lerp(double a, double b, double t) { return a + (b - a) * t; }
double smoothstep(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

constexpr double two_pi = 2 * std::numbers::pi;

// Fixed seeds: one per independent noise field.
constexpr uint32_t seed_wood_bend = 0x1a2b3c4dU;
constexpr uint32_t seed_wood_grain = 0x5e6f7081U;
constexpr uint32_t seed_marble = 0x92a3b4c5U;
constexpr uint32_t seed_dimples = 0xd6e7f809U;

// Fills a size x size image from f(s, t) -> RGB with s, t the pixel centre in [0, 1).
template <typename ColourAt>
Image render(int size, ColourAt colour_at) {
  if (size < 1) throw std::invalid_argument("procedural texture size must be >= 1");
  Image image = make_image(size, size);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const auto c = colour_at((x + 0.5) / size, (y + 0.5) / size);
      float* p = image.at(x, y);
      for (int k = 0; k < 3; ++k) p[k] = float(std::clamp(c[k], 0.0, 1.0));
    }
  return image;
}

std::array<double, 3> mix_colour(const std::array<double, 3>& a, const std::array<double, 3>& b, double t) {
  return {lerp(a[0], b[0], t), lerp(a[1], b[1], t), lerp(a[2], b[2], t)};
}

// Growth rings across the plank (along t), bent by low-frequency noise:
// 0 in the light earlywood, 1 in the dark latewood.
double wood_rings(double s, double t) {
  constexpr int rings_per_tile = 9;
  const double bend = fbm(s * 2, t * 2, 4, 2, 2, seed_wood_bend) - 0.5;
  const double w = t * rings_per_tile + 1.6 * bend + 0.25 * std::sin(two_pi * s);
  const double phase = w - std::floor(w);
  // Latewood: a narrow dark band with a soft leading edge and a sharp end.
  return smoothstep(0.55, 0.85, phase) * (1 - smoothstep(0.92, 1.0, phase));
}

}  // namespace

double lattice_value(int x, int y, uint32_t seed) {
  const uint32_t h = mix(uint32_t(x) * 0x8da6b343U ^ mix(uint32_t(y) * 0xd8163841U ^ mix(seed)));
  return (h >> 8) * (1.0 / 16777216.0);  // the top 24 bits, exact in a double
}

double value_noise(double x, double y, int period_x, int period_y, uint32_t seed) {
  if (period_x < 1 || period_y < 1) throw std::invalid_argument("value_noise: periods must be >= 1");
  const double fx = std::floor(x), fy = std::floor(y);
  const double tx = fade(x - fx), ty = fade(y - fy);
  const int x0 = positive_mod(int(fx), period_x), x1 = positive_mod(int(fx) + 1, period_x);
  const int y0 = positive_mod(int(fy), period_y), y1 = positive_mod(int(fy) + 1, period_y);
  const double bottom = lerp(lattice_value(x0, y0, seed), lattice_value(x1, y0, seed), tx);
  const double top = lerp(lattice_value(x0, y1, seed), lattice_value(x1, y1, seed), tx);
  return lerp(bottom, top, ty);
}

double fbm(double x, double y, int octaves, int period_x, int period_y, uint32_t seed) {
  double sum = 0, amplitude = 1, total = 0;
  for (int o = 0; o < octaves; ++o) {
    const int scale = 1 << o;
    sum += amplitude * value_noise(x * scale, y * scale, period_x * scale, period_y * scale, seed + uint32_t(o));
    total += amplitude;
    amplitude *= 0.5;
  }
  return total > 0 ? sum / total : 0.5;
}

Image make_wood_texture(int size) {
  return render(size, [](double s, double t) {
    const double ring = wood_rings(s, t);
    // Fine grain: noise stretched along the plank (s), dense across it (t).
    const double grain = fbm(s * 6, t * 96, 3, 6, 96, seed_wood_grain);
    const std::array<double, 3> earlywood{0.78, 0.55, 0.32}, latewood{0.46, 0.27, 0.12};
    const auto base = mix_colour(earlywood, latewood, ring);
    const double shade = 0.85 + 0.3 * grain;
    return std::array<double, 3>{base[0] * shade, base[1] * shade, base[2] * shade};
  });
}

Image make_wood_bump(int size) {
  return render(size, [](double s, double t) {
    const double h = 1 - wood_rings(s, t);  // latewood lies a little lower
    return std::array<double, 3>{h, h, h};
  });
}

Image make_teapot_texture(int size) {
  return render(size, [](double s, double t) {
    constexpr int veins_per_tile = 3;
    const double turbulence = fbm(s * 4, t * 4, 5, 4, 4, seed_marble);
    const double w = s * veins_per_tile + t * veins_per_tile + 2.5 * turbulence;
    const double vein = std::pow(1 - std::abs(std::sin(std::numbers::pi * w)), 6.0);
    const std::array<double, 3> stone{0.93, 0.91, 0.87}, vein_colour{0.20, 0.28, 0.52};
    return mix_colour(stone, vein_colour, vein);
  });
}

Image make_teapot_bump(int size) {
  return render(size, [](double s, double t) {
    // Round dimples on a jittered 16 x 16 grid, like hammered metal.
    constexpr int cells = 16;
    const double jitter = 0.25 * (value_noise(s * cells, t * cells, cells, cells, seed_dimples) - 0.5);
    const double cs = s * cells + jitter, ct = t * cells - jitter;
    const double ds = cs - std::floor(cs) - 0.5, dt = ct - std::floor(ct) - 0.5;
    const double r = std::sqrt(ds * ds + dt * dt) / 0.5;  // 0 at a dimple's centre, 1 at its cell edge
    const double h = 0.5 + 0.5 * smoothstep(0.0, 1.0, r);
    return std::array<double, 3>{h, h, h};
  });
}

const std::array<ProceduralTexture, 4>& procedural_textures() {
  static const std::array<ProceduralTexture, 4> textures{{
      {"wood.png", make_wood_texture},
      {"wood_bump.png", make_wood_bump},
      {"teapot.png", make_teapot_texture},
      {"teapot_bump.png", make_teapot_bump},
  }};
  return textures;
}

}  // namespace rt
