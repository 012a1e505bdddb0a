#pragma once
// Every size and count the ray tracer accepts, in one place (docs/limits.md).
// Each is checked before the memory or time it governs is spent, and going
// past one is an InputError (or a usage error on the command line) that
// names the value and the limit.
#include <cstdint>
#include <sstream>
#include <string>

#include "assets/error.hpp"

namespace rt::limits {

// Image: each side, and width * height (8K UHD fits; 12 bytes per pixel as floats).
inline constexpr int kMaxImageSide = 65536;
inline constexpr std::int64_t kMaxImagePixels = std::int64_t(1) << 25;
// Recursion depth of reflected and refracted rays.
inline constexpr int kMaxDepth = 64;
// A ray whose weight (the product of the reflectivities and transparencies
// along its path) is below this is not traced.
inline constexpr double kMinRayWeight = 1.0 / 512;
// Objects (a face is packed as 8 bits of object, 24 of triangle) and
// triangles of the whole scene, counted before tessellation: 2^20 triangles
// take about 0.6 GB in 3dla and 2.3 GB in the largest generic configuration.
inline constexpr int kMaxObjects = 255;
inline constexpr std::uint64_t kMaxTriangles = std::uint64_t(1) << 20;
static_assert(kMaxTriangles <= (std::uint64_t(1) << 24));
// Texture pixels, all textures of a scene together (checked from each PNG header).
inline constexpr std::int64_t kMaxTexturePixels = std::int64_t(1) << 25;
// Any file read (scene, OBJ, teapot patches, PNG).
inline constexpr std::int64_t kMaxInputFileBytes = std::int64_t(64) << 20;
// Where the scene is and how large (docs/limits.md, "Coordinates"). Every
// model computes in the scene's local frame (core/scene.hpp: LocalFrame), so
// these bound what that frame needs, not where the scene is:
// - each coordinate, length and translation, and each object's reach, within
//   kMaxMagnitude, and the objects' half diagonal at least kMinExtent: the
//   plain-double steps before the frame raise sizes to the fourth power (the
//   degenerate-triangle test squares an edge cross product), which stays
//   within 1e-200 .. 1e200;
// - the frame's origin within kMaxOffsetRatio half diagonals of the world
//   origin: translating into the frame rounds by about 1.1e-16 of the offset,
//   at most 1.1e-7 of the scene's size;
// - the camera and the lights within kMaxViewRatio half diagonals of the
//   frame's origin: float's rays from there still hit to within a pixel.
inline constexpr double kMaxMagnitude = 1e50;
inline constexpr double kMinExtent = 1e-50;
inline constexpr double kMaxOffsetRatio = 1e9;
inline constexpr double kMaxViewRatio = 1e4;
// A number in messages, as "1e+100" or "9.5" (6 significant digits).
inline std::string number_text(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}
inline std::string magnitude_limit_text() { return "the limit of " + number_text(kMaxMagnitude) + " from the origin"; }
// Render threads, at most: also never more than the tiles or the hardware's threads.
inline constexpr int kMaxThreads = 256;

// Empty if a width x height image is allowed, else what is wrong with it.
inline std::string image_size_problem(std::int64_t width, std::int64_t height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width <= 0 || height <= 0) return "image size must be positive, got " + size;
  if (width > kMaxImageSide || height > kMaxImageSide)
    return "image " + size + " has a side over the limit of " + std::to_string(kMaxImageSide) + " pixels";
  if (width * height > kMaxImagePixels)
    return "image " + size + " has " + std::to_string(width * height) + " pixels, over the limit of " +
           std::to_string(kMaxImagePixels);
  return {};
}

// Throws InputError if a mesh of `triangles` triangles is over the limit; `what` names it.
inline void check_triangle_count(const std::string& what, std::uint64_t triangles) {
  if (triangles > kMaxTriangles)
    throw InputError(what + " would have " + std::to_string(triangles) + " triangles, over the limit of " +
                     std::to_string(kMaxTriangles) + " for a scene");
}

}  // namespace rt::limits
