#pragma once
// Embree 3 as the outside reference: the same triangles as a model's world
// (in double, converted to float), one Embree triangle geometry per mesh with
// geomID = mesh index and primID = triangle index, built with
// RTC_BUILD_QUALITY_HIGH on a device created with "threads=1". Rays are
// replayed one at a time with rtcIntersect1; a secondary ray's skipped face
// (the face it leaves from) is rejected by a context filter function, as the
// model's traversal skips it.
#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ray_file.hpp"

struct RTCDeviceTy;
struct RTCSceneTy;

namespace rt::embree_bench {

// One answer to a recorded ray: the nearest hit's packed face
// (mesh << 24 | triangle, as core/world.hpp packs it; 0xffffffff = none)
// and its t (+inf if none).
struct Answer {
  uint32_t face;
  double t;
};

// A mesh's triangles in world space, in plain doubles.
struct MeshVertices {
  std::vector<std::array<double, 3>> positions;
  std::vector<std::array<uint32_t, 3>> triangles;
};

class EmbreeDevice {
 public:
  explicit EmbreeDevice(const std::string& config = "threads=1");
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;
  RTCDeviceTy* get() const { return device_; }
  // The bytes Embree holds now, as its memory monitor reports its allocations.
  long long allocated_bytes() const { return *allocated_; }
  // "Embree 3.13.5 (threads=1, backface culling off, filter functions on, tasking: ...)"
  std::string describe() const;

 private:
  RTCDeviceTy* device_;
  std::string config_;
  std::unique_ptr<std::atomic<long long>> allocated_ = std::make_unique<std::atomic<long long>>(0);
};

class EmbreeScene {
 public:
  // robust: RTC_SCENE_FLAG_ROBUST (watertight traversal and intersection);
  // off by default, as a user gets it.
  EmbreeScene(const EmbreeDevice& device, const std::vector<MeshVertices>& meshes, bool robust = false);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // One pass over all rays, single-threaded: out[i] = the nearest hit of rays[i]
  // with tmin < t < tmax, skipping its skip face.
  void trace(const std::vector<RayRecord>& rays, std::vector<Answer>& out) const;
  double build_seconds() const { return build_seconds_; }
  // What the scene (its copies of the vertices and indices, and its BVH)
  // added to the device's allocations.
  long long bytes() const { return bytes_; }

 private:
  RTCSceneTy* scene_;
  double build_seconds_ = 0;
  long long bytes_ = 0;
};

}  // namespace rt::embree_bench
