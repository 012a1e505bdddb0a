#pragma once
// An optional observer of every ray the renderer traces (for recording rays,
// e.g. bench/embree's record_rays). Renderer<M>::observe() traces the image
// as render() does, on the calling thread, tile by tile in order, and calls
// the observer once per ray, in spawn order, with the query exactly as the
// renderer asked it. The normal render paths (render, prepass, render_tile)
// never call an observer: their context carries a null pointer, and the only
// cost there is one predictable test of that pointer per ray.
#include <cstdint>

#include "core/model.hpp"

namespace rt {

enum class RayKind : uint8_t { Primary = 0, Shadow = 1, Reflected = 2, Refracted = 3 };

template <class M>
struct RayObserver {
  using F = typename M::Scalar;
  virtual ~RayObserver() = default;
  // One ray: `line` queried for tmin < t < tmax (tmax = +inf except for
  // shadow rays), ignoring the packed face `skip` (kNoFace for primary rays).
  // `face` is the renderer's answer: the nearest hit's packed face for
  // primary, reflected and refracted rays, and for a shadow ray the face its
  // any-hit query found first (not necessarily the nearest); kNoFace if none.
  // `t` is the nearest hit's parameter (+inf if none; for shadow rays +inf).
  virtual void ray(RayKind kind, int depth, const typename M::Line& line, F tmin, F tmax, uint32_t skip, uint32_t face,
                   F t) = 0;
};

}  // namespace rt
