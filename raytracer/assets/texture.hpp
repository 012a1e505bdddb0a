#pragma once
// Image textures looked up by (u, v): colour for diffuse maps, height-field
// slope for bump maps. Lookups repeat the image in both directions; v = 0 is
// the image's bottom row and v = 1 its top (the OBJ / OpenGL convention).
#include "assets/image.hpp"
#include "assets/vec.hpp"

namespace rt {

struct Texture {
  Image image;

  // Bilinear colour at (u, v), with pixel centres at ((x + 0.5) / w, 1 - (y + 0.5) / h).
  Vec3d sample(double u, double v) const;

  // Luminance (Rec. 709 weights) of the bilinear colour: the bump height.
  double height(double u, double v) const;

  // (d height / du, d height / dv) by central differences one pixel apart, in
  // height units per unit of u and v.
  Vec2d gradient(double u, double v) const;
};

}  // namespace rt
