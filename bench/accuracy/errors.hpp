#pragma once
// Error of one configuration against the reference: geometric (per ray) and
// in the image.
#include <cstddef>
#include <vector>

#include "assets/image.hpp"
#include "config.hpp"

namespace rt::accuracy {

struct Summary {
  std::size_t n = 0;  // samples
  double median = 0, max = 0;
};

struct GeometricError {
  std::size_t rays = 0;
  std::size_t face_differs = 0;  // rays whose nearest face (or "none") is not the reference's
  // Over the rays that hit the reference's face, relative errors:
  //   hit point  |p - p_ref| / R, R the scene radius (|p_ref| itself would
  //              blow up near the coordinate origin, where the rounding of
  //              the ray's own far-away coordinates still is about eps R)
  //   reflected, refracted  |u - u_ref| (unit directions; refracted where
  //              both refract)
  Summary point, reflected, refracted;
  double face_differs_fraction() const { return rays ? double(face_differs) / double(rays) : 0; }
};

// `got` and `ref` answer the same rays. Throws std::invalid_argument if their sizes differ.
GeometricError compare_rays(const std::vector<RayAnswer>& ref, const std::vector<RayAnswer>& got, double scene_radius);

// The median (mean of the middle two for an even count) and maximum; zeros when empty.
Summary summarize(std::vector<double> values);

struct ImageError {
  double psnr_db = 0;             // +inf when identical
  std::size_t pixels_over_2 = 0;  // pixels with any channel more than 2/255 off
};

// On the 8-bit values write_png would store (tools/image_compare.hpp).
ImageError compare_image(const Image& reference, const Image& image);

}  // namespace rt::accuracy
