#include "embree_scene.hpp"

#include <embree3/rtcore.h>

#include <chrono>
#include <limits>
#include <stdexcept>

namespace rt::embree_bench {

namespace {

[[noreturn]] void fail(RTCDevice device, const std::string& what) {
  RTCError e = device ? rtcGetDeviceError(device) : RTC_ERROR_UNKNOWN;
  throw std::runtime_error("embree: " + what + " (error " + std::to_string(int(e)) + ")");
}

// The context of one ray: Embree's, extended by the face to skip.
struct SkipContext {
  RTCIntersectContext ctx;  // first member: Embree passes &ctx back to the filter
  unsigned skip_geom, skip_prim;
};

void skip_filter(const RTCFilterFunctionNArguments* args) {
  const SkipContext* c = reinterpret_cast<const SkipContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    if (RTCHitN_geomID(args->hit, args->N, i) == c->skip_geom && RTCHitN_primID(args->hit, args->N, i) == c->skip_prim)
      args->valid[i] = 0;
  }
}

}  // namespace

EmbreeDevice::EmbreeDevice(const std::string& config) : config_(config) {
  device_ = reinterpret_cast<RTCDeviceTy*>(rtcNewDevice(config.c_str()));
  if (!device_) throw std::runtime_error("embree: rtcNewDevice(\"" + config + "\") failed");
  RTCDevice d = reinterpret_cast<RTCDevice>(device_);
  rtcSetDeviceMemoryMonitorFunction(
      d,
      [](void* counter, ssize_t bytes, bool) {
        *static_cast<std::atomic<long long>*>(counter) += bytes;
        return true;
      },
      allocated_.get());
  if (!rtcGetDeviceProperty(d, RTC_DEVICE_PROPERTY_FILTER_FUNCTION_SUPPORTED))
    throw std::runtime_error("embree: this build has no filter functions (needed to skip a ray's own face)");
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(reinterpret_cast<RTCDevice>(device_)); }

std::string EmbreeDevice::describe() const {
  RTCDevice d = reinterpret_cast<RTCDevice>(device_);
  auto prop = [&](RTCDeviceProperty p) { return rtcGetDeviceProperty(d, p); };
  long tasking = long(prop(RTC_DEVICE_PROPERTY_TASKING_SYSTEM));
  std::string s = "Embree " + std::to_string(prop(RTC_DEVICE_PROPERTY_VERSION_MAJOR)) + "." +
                  std::to_string(prop(RTC_DEVICE_PROPERTY_VERSION_MINOR)) + "." +
                  std::to_string(prop(RTC_DEVICE_PROPERTY_VERSION_PATCH));
  s += " (device \"" + config_ + "\"; backface culling " +
       std::string(prop(RTC_DEVICE_PROPERTY_BACKFACE_CULLING_ENABLED) ? "on" : "off") + "; tasking " +
       (tasking == 0   ? "internal"
        : tasking == 1 ? "TBB"
        : tasking == 2 ? "PPL"
                       : "?") +
       ")";
  return s;
}

EmbreeScene::EmbreeScene(const EmbreeDevice& device, const std::vector<MeshVertices>& meshes, bool robust) {
  RTCDevice d = reinterpret_cast<RTCDevice>(device.get());
  auto t0 = std::chrono::steady_clock::now();
  const long long bytes_before = device.allocated_bytes();
  RTCScene scene = rtcNewScene(d);
  if (!scene) fail(d, "rtcNewScene");
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
  rtcSetSceneFlags(scene, RTCSceneFlags(RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION | (robust ? RTC_SCENE_FLAG_ROBUST : 0)));
  for (std::size_t k = 0; k < meshes.size(); ++k) {
    const MeshVertices& m = meshes[k];
    RTCGeometry g = rtcNewGeometry(d, RTC_GEOMETRY_TYPE_TRIANGLE);
    if (!g) fail(d, "rtcNewGeometry");
    rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_HIGH);
    float* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                           3 * sizeof(float), m.positions.size()));
    unsigned* ix = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                                  3 * sizeof(unsigned), m.triangles.size()));
    if (!v || !ix) fail(d, "rtcSetNewGeometryBuffer");
    for (std::size_t i = 0; i < m.positions.size(); ++i)
      for (int j = 0; j < 3; ++j) v[3 * i + j] = float(m.positions[i][j]);
    for (std::size_t i = 0; i < m.triangles.size(); ++i)
      for (int j = 0; j < 3; ++j) ix[3 * i + j] = m.triangles[i][j];
    rtcCommitGeometry(g);
    rtcAttachGeometryByID(scene, g, unsigned(k));
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(scene);
  if (rtcGetDeviceError(d) != RTC_ERROR_NONE) fail(d, "scene build");
  build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  bytes_ = device.allocated_bytes() - bytes_before;
  scene_ = reinterpret_cast<RTCSceneTy*>(scene);
}

EmbreeScene::~EmbreeScene() { rtcReleaseScene(reinterpret_cast<RTCScene>(scene_)); }

void EmbreeScene::trace(const std::vector<RayRecord>& rays, std::vector<Answer>& out) const {
  RTCScene scene = reinterpret_cast<RTCScene>(scene_);
  out.resize(rays.size());
  SkipContext sc;
  rtcInitIntersectContext(&sc.ctx);
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const RayRecord& r = rays[i];
    RTCRayHit rh;
    rh.ray.org_x = float(r.origin[0]);
    rh.ray.org_y = float(r.origin[1]);
    rh.ray.org_z = float(r.origin[2]);
    rh.ray.tnear = float(r.tmin);
    rh.ray.dir_x = float(r.direction[0]);
    rh.ray.dir_y = float(r.direction[1]);
    rh.ray.dir_z = float(r.direction[2]);
    rh.ray.time = 0;
    rh.ray.tfar = float(r.tmax);
    rh.ray.mask = ~0u;
    rh.ray.id = 0;
    rh.ray.flags = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    if (r.skip_mesh >= 0) {
      sc.ctx.filter = skip_filter;
      sc.skip_geom = unsigned(r.skip_mesh);
      sc.skip_prim = unsigned(r.skip_tri);
    } else {
      sc.ctx.filter = nullptr;
    }
    rtcIntersect1(scene, &sc.ctx, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID)
      out[i] = {0xffffffffu, std::numeric_limits<double>::infinity()};
    else
      out[i] = {(rh.hit.geomID << 24) | rh.hit.primID, double(rh.ray.tfar)};
  }
}

}  // namespace rt::embree_bench
