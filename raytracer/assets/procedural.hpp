#pragma once
// Deterministic procedural textures for the benchmark scene. Everything
// derives from an integer lattice hash with fixed seeds (no std::rand, no
// clock), so every build and every machine produces the same pixels. All
// textures tile: their noise is periodic over the image, so the repeat-wrapping
// lookups of rt::Texture show no seams.
#include <array>
#include <cstdint>
#include <string_view>

#include "assets/image.hpp"

namespace rt {

// Hash of a lattice point to [0, 1).
double lattice_value(int x, int y, uint32_t seed);

// Smooth value noise in [0, 1], periodic: noise(x + period_x, y) = noise(x, y),
// likewise in y. Periods are positive integers.
double value_noise(double x, double y, int period_x, int period_y, uint32_t seed);

// Fractional Brownian motion: octaves of value noise, each at twice the
// frequency (and period) and half the amplitude, normalised to [0, 1].
double fbm(double x, double y, int octaves, int period_x, int period_y, uint32_t seed);

// size x size images; size >= 1.
Image make_wood_texture(int size);    // brown planks: growth rings bent by noise, fine grain
Image make_wood_bump(int size);       // the rings' height field (gray), for the wood's bump map
Image make_teapot_texture(int size);  // blue-veined white marble
Image make_teapot_bump(int size);     // hammered dimples (gray height field)

struct ProceduralTexture {
  std::string_view file_name;  // e.g. "wood.png"
  Image (*make)(int size);
};

// The textures make_textures writes, in the order it writes them.
const std::array<ProceduralTexture, 4>& procedural_textures();

}  // namespace rt
