#pragma once
// The reference: 3D LA (raytracer/models/la3d.hpp, a template on its scalar)
// instantiated with long double, here only (no rt-* executable). It renders
// the reference image and records the rays the measured configurations replay.
#include <cstddef>
#include <memory>
#include <vector>

#include "config.hpp"
#include "models/la3d.hpp"

namespace rt::accuracy {

using Reference = LA3D<Real>;

// A fresh reference configuration (label "3dla long double").
std::unique_ptr<Config> make_reference();

struct Recording {
  std::vector<RayInput> rays;  // the sample, in the renderer's order
  std::size_t traced = 0;      // rays the render traced (all kinds)
  Image image;                 // the reference image
  double scene_radius = 1;     // World::radius, the scale of hit point errors
};

// Renders `scene` with the reference on the calling thread, recording every
// ray, and keeps at most `max_rays` of them, evenly spaced in render order.
// A ray is stored as the two points a = its reference point and
// b = a + radius * direction, rounded to double.
Recording record_reference(const LoadedScene& scene, const RenderSettings& rs, std::size_t max_rays);

// The indices floor(i * n / k), i < k: k of n evenly spaced (all if k >= n).
std::vector<std::size_t> even_sample(std::size_t n, std::size_t k);

}  // namespace rt::accuracy
