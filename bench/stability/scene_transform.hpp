#pragma once
// A loaded scene moved to another place and size: every point p of it
// (vertices, lights, the eye, look-at) becomes scale * p + offset, in plain
// doubles, before any model sees it. This is how the stability sweeps place
// the paper scene 10^12 away from the origin or shrink it to 10^-12, past the
// limits on a loaded scene's place (limits::kMaxOffsetRatio), which only
// guard scene files.
#include "core/scene.hpp"

namespace rt::stability {

// Object-space vertices are scaled, each object's translation t becomes
// scale * t + offset (its rotation is kept), and the bump strength, a height,
// is scaled too, so that the ideal image is the same at every scale and
// offset. Throws std::invalid_argument unless scale > 0 and all is finite.
LoadedScene moved(const LoadedScene& scene, double scale, const Vec3d& offset);

}  // namespace rt::stability
