#pragma once
// Recursive ray tracing over a World<M>: primary rays from the camera,
// Phong shading with one shadow ray per light, reflection, refraction with
// total internal reflection, textures and bump maps. Rendering runs tile by
// tile (render_tile can be called from any thread, e.g. a viewer's, with a
// cancel flag); render() spreads the tiles over threads. The image does not
// depend on the thread count: each pixel is computed on its own.
//
// The prepass (paper section 5.3): prepass_tile() traces exactly as the
// render does and records, in spawn order, the first face hit by every ray
// (primary, shadow, reflected, refracted). After a prepass, render_tile()
// replays that record: no bounding sphere, no BSP, only the recorded
// triangle's line-triangle intersection and the shading, so the render time
// without BSP can be measured. The image is the same.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "assets/image.hpp"
#include "assets/limits.hpp"
#include "core/features.hpp"
#include "core/model.hpp"
#include "core/ray_record.hpp"
#include "core/scene.hpp"
#include "core/workers.hpp"
#include "core/world.hpp"

namespace rt {

struct Color {
  float r = 0, g = 0, b = 0;
  Color() = default;
  Color(float r_, float g_, float b_) : r(r_), g(g_), b(b_) {}
  explicit Color(const Vec3d& v) : r(float(v[0])), g(float(v[1])), b(float(v[2])) {}
  Color& operator+=(const Color& o) { return r += o.r, g += o.g, b += o.b, *this; }
  friend Color operator*(const Color& a, const Color& o) { return {a.r * o.r, a.g * o.g, a.b * o.b}; }
  friend Color operator*(float s, const Color& a) { return {s * a.r, s * a.g, s * a.b}; }
};

struct RayCounts {
  uint64_t primary = 0, shadow = 0, reflected = 0, refracted = 0;
  uint64_t total() const { return primary + shadow + reflected + refracted; }
  RayCounts& operator+=(const RayCounts& o) {
    primary += o.primary, shadow += o.shadow, reflected += o.reflected, refracted += o.refracted;
    return *this;
  }
};

struct Tile {
  int x0, y0, x1, y1;  // [x0, x1) x [y0, y1)
  int index;
};

struct RenderSettings {
  int width = 320, height = 240;
  int max_depth = 5;
  int tile_size = 16;
  bool local_frame = true;  // World's local frame (core/scene.hpp); false only to measure a model's own digits
  int build_threads = 1;    // the trees' build's threads (World)
};

// The members that trace are defined below the class, not inline, so that
// each configuration's Renderer compiles once: in its rtm_ library, which
// instances/MODEL.hpp declares to the files that use it.
template <Model M>
class Renderer {
 public:
  using F = typename M::Scalar;
  using Line = typename M::Line;
  using Point = typename M::Point;
  using Plane = typename M::Plane;

  // `scene` must outlive the renderer (materials and textures are used from it).
  // Throws std::invalid_argument for sizes or a depth over limits.hpp's.
  Renderer(const LoadedScene& scene, RenderSettings s);

  const World<M>& world() const { return world_; }
  const std::vector<Tile>& tiles() const { return tiles_; }
  const RenderSettings& settings() const { return s_; }
  // Whether render_tile replays the prepass record (set by prepass(), or by
  // use_prepass(true) after prepass_tile() ran on every tile).
  bool has_prepass() const { return replay_; }
  void use_prepass(bool on) { replay_ = on; }
  void clear_prepass() {
    replay_ = false;
    for (auto& r : records_) std::vector<uint32_t>().swap(r);
  }
  std::size_t prepass_bytes() const {
    std::size_t n = 0;
    for (const auto& r : records_) n += r.capacity() * sizeof(uint32_t);
    return n;
  }

  // Renders one tile into `image` (which must be width x height). Returns
  // false if cancelled (the tile is then partly written).
  bool render_tile(const Tile& tile, Image& image, const std::atomic<bool>* cancel, RayCounts& counts) const;
  // Records the first faces for one tile (tiles may be done concurrently).
  bool prepass_tile(const Tile& tile, const std::atomic<bool>* cancel, RayCounts& counts);

  // All tiles on worker_count(threads, tiles) threads (0 = all cores).
  // on_tile is called after each tile (from worker threads) with the number
  // of tiles done. `cpu_seconds`, if not null, gets the CPU time of the
  // rendering threads, summed (CLOCK_THREAD_CPUTIME_ID: what another process
  // takes of the machine is not counted). Throws std::runtime_error if a
  // thread cannot start.
  RayCounts prepass(int threads, const std::function<void(int)>& on_tile = {});
  RayCounts render(Image& image, int threads, const std::function<void(int)>& on_tile = {},
                   double* cpu_seconds = nullptr) const;

  // Traces every tile in order on the calling thread, as render() does
  // without a prepass, and reports every ray to `observer` in spawn order
  // (core/ray_record.hpp). `image`, if not null, gets the render.
  RayCounts observe(RayObserver<M>& observer, Image* image = nullptr) const;

  // Traces pixel (x, y) alone, as render() does without a prepass, and
  // reports its rays to `observer` in spawn order (a viewer's ray path).
  Color observe_pixel(int x, int y, RayObserver<M>& observer) const;

  // The primary ray through pixel (x, y): made in camera space and moved by
  // the camera's transformation, both in the model.
  Line primary_ray(int x, int y) const {
    F px = F((2 * (x + 0.5) / s_.width - 1) * tan_x_);
    F py = F((1 - 2 * (y + 0.5) / s_.height) * tan_y_);
    Line l = M::line(M::point(F(0), F(0), F(0)), M::point(px, py, F(-1)));
    return M::apply(world_.camera, l);
  }

 private:
  enum class Pass { Direct, Record, Replay };
  struct Ctx {
    RayCounts& counts;
    std::vector<uint32_t>* record;        // Record: appended
    const std::vector<uint32_t>* replay;  // Replay: read in order
    std::size_t next;
    RayObserver<M>* observer;  // observe() only: every ray is reported to it
  };

  static double thread_cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
  }

  template <class Fn>
  RayCounts for_tiles(int threads, const std::function<void(int)>& on_tile, double* cpu_seconds, Fn&& fn) const {
    threads = worker_count(threads, int(tiles_.size()));
    std::atomic<int> next{0}, done{0};
    std::atomic<bool> stop{false};
    std::vector<RayCounts> counts(threads);
    std::vector<double> cpu(threads, 0.0);
    run_workers(threads, stop, [&](int w) {
      const double start = thread_cpu_seconds();
      for (int i; !stop && (i = next.fetch_add(1)) < int(tiles_.size());) {
        fn(tiles_[i], counts[w]);
        int d = done.fetch_add(1) + 1;
        if (on_tile) on_tile(d);
      }
      cpu[w] = thread_cpu_seconds() - start;
    });
    RayCounts total;
    for (const auto& c : counts) total += c;
    if (cpu_seconds) {
      *cpu_seconds = 0;
      for (double c : cpu) *cpu_seconds += c;
    }
    return total;
  }

  template <Pass P>
  bool run_tile(const Tile& tile, Image* image, const std::atomic<bool>* cancel, Ctx& ctx) const {
    for (int y = tile.y0; y < tile.y1; ++y) {
      if (cancel && cancel->load(std::memory_order_relaxed)) return false;
      for (int x = tile.x0; x < tile.x1; ++x) {
        ++ctx.counts.primary;
        Color c = trace<P>(primary_ray(x, y), 0, 1.f, kNoFace, ctx, RayKind::Primary);
        if (image) {
          float* px = image->at(x, y);
          px[0] = c.r, px[1] = c.g, px[2] = c.b;
        }
      }
    }
    return true;
  }

  template <Pass P>
  bool find(const Line& ray, uint32_t skip, TriangleHit<M>& hit, uint32_t& face, Ctx& ctx, RayKind kind,
            int depth) const {
    if constexpr (P == Pass::Replay) {
      face = (*ctx.replay)[ctx.next++];
      if (face == kNoFace) return false;
      const auto& tri = world_.meshes[face_mesh(face)].tris[face_index(face)];
      return M::intersect(ray, tri, eps_, std::numeric_limits<F>::infinity(), hit);
    } else {
      bool found = world_.nearest(ray, eps_, skip, hit, face);
      if constexpr (P == Pass::Record) ctx.record->push_back(found ? face : kNoFace);
      if (ctx.observer)
        ctx.observer->ray(kind, depth, ray, eps_, std::numeric_limits<F>::infinity(), skip, found ? face : kNoFace,
                          found ? hit.t : std::numeric_limits<F>::infinity());
      return found;
    }
  }

  template <Pass P>
  bool shadowed(const Line& ray, F tmax, uint32_t skip, Ctx& ctx, int depth) const {
    if constexpr (P == Pass::Replay) {
      return (*ctx.replay)[ctx.next++] != kNoFace;
    } else {
      uint32_t face = kNoFace;
      bool hit = world_.occluded(ray, eps_, tmax, skip, face);
      if constexpr (P == Pass::Record) ctx.record->push_back(hit ? face : kNoFace);
      if (ctx.observer)
        ctx.observer->ray(RayKind::Shadow, depth, ray, eps_, tmax, skip, hit ? face : kNoFace,
                          std::numeric_limits<F>::infinity());
      return hit;
    }
  }

  // `weight`: the product of the reflectivities and transparencies along the
  // ray's path, the most it can add to the pixel; rays under
  // limits::kMinRayWeight are not traced (the ray-weight cutoff).
  template <Pass P>
  Color trace(const Line& ray, int depth, float weight, uint32_t from, Ctx& ctx, RayKind kind) const {
    TriangleHit<M> hit;
    uint32_t face = kNoFace;
    if (!find<P>(ray, from, hit, face, ctx, kind, depth)) return background_;
    const auto& md = world_.meshes[face_mesh(face)];
    uint32_t f = face_index(face);
    const MaterialDesc& mat = scene_.desc.materials[md.material];
    // Features a build leaves out (core/features.hpp) are constant false here:
    // their branches, and the model functions only they call, are not compiled.
    const Texture* tex = built(Feature::Texture) ? scene_.textures[md.material].get() : nullptr;
    const Texture* bump = built(Feature::Bump) ? scene_.bumps[md.material].get() : nullptr;

    // Which side the ray comes from, by the face's own plane.
    const Plane& pg = M::plane_of(md.tris[f]);
    bool front = M::cos_angle(ray, pg) < 0;

    // Shading normal: the corner normals blended by the barycentric weights,
    // perturbed by the bump map's slope along the face's u and v gradients.
    F b1 = hit.b1, b2 = hit.b2, b0 = F(1) - b1 - b2;
    auto n = M::blend(md.normals[3 * f], md.normals[3 * f + 1], md.normals[3 * f + 2], b0, b1, b2);
    const auto& uv = md.uvs[f];
    double u = b0 * uv[0][0] + b1 * uv[1][0] + b2 * uv[2][0];
    double v = b0 * uv[0][1] + b1 * uv[1][1] + b2 * uv[2][1];
    Color surface(1, 1, 1);
    if constexpr (built(Feature::Texture))
      if (tex) surface = Color(tex->sample(u * mat.texture_scale[0], v * mat.texture_scale[1]));
    if constexpr (built(Feature::Bump))
      if (bump) {
        Vec2d g = bump->gradient(u * mat.texture_scale[0], v * mat.texture_scale[1]);
        double height = world_.frame.length(mat.bump_strength);  // in the model's frame
        F hu = F(g[0] * mat.texture_scale[0] * height), hv = F(g[1] * mat.texture_scale[1] * height);
        n = M::blend(n, md.grad_u[f], md.grad_v[f], F(1), -hu, -hv);
      }
    Plane ps = M::plane(hit.point, n);
    float side = front ? 1.f : -1.f;

    Color kd(mat.diffuse), ks(mat.specular);
    Color result = ambient_ * Color(mat.ambient) * surface;
    bool need_reflection = built(Feature::Reflection) && (mat.reflectivity > 0 || mat.transparency > 0);
    bool specular = built(Feature::Specular) && (mat.specular[0] > 0 || mat.specular[1] > 0 || mat.specular[2] > 0);
    Line reflected{};
    if constexpr (built(Feature::Reflection) || built(Feature::Specular))
      if (need_reflection || specular) reflected = M::reflect(ray, ps, hit.point);
    for (std::size_t i = 0; i < world_.lights.size(); ++i) {
      const Point& lp = world_.lights[i];
      // Only lights on the side the ray came from can light this side.
      if ((M::signed_distance(lp, pg) > 0) != front) continue;
      Line shadow = M::line(hit.point, lp);
      F dist = M::distance(hit.point, lp);
      ++ctx.counts.shadow;
      if (shadowed<P>(shadow, dist - eps_, face, ctx, depth)) continue;
      float cd = float(M::cos_angle(shadow, ps)) * side;
      if (cd > 0) result += (cd * light_colors_[i]) * kd * surface;
      if constexpr (built(Feature::Specular))
        if (specular) {
          float cs = float(M::cos_angle(reflected, shadow));
          if (cs > 0) result += std::pow(cs, float(mat.shininess)) * light_colors_[i] * ks;
        }
    }
    if constexpr (built(Feature::Reflection))
      if (depth < s_.max_depth) {
        float kr = float(mat.reflectivity), kt = float(mat.transparency);
        if constexpr (built(Feature::Refraction))
          if (kt > 0) {
            F eta = front ? F(1 / mat.ior) : F(mat.ior);
            Line refracted;
            if (M::refract(ray, ps, hit.point, eta, refracted)) {
              if (weight * kt >= kMinWeight) {
                ++ctx.counts.refracted;
                result += kt * trace<P>(refracted, depth + 1, weight * kt, face, ctx, RayKind::Refracted);
              }
            } else {
              kr += kt;  // total internal reflection: the transmitted part is reflected
            }
          }
        if (kr > 0 && weight * kr >= kMinWeight) {
          ++ctx.counts.reflected;
          result += kr * trace<P>(reflected, depth + 1, weight * kr, face, ctx, RayKind::Reflected);
        }
      }
    return result;
  }

  static constexpr float kMinWeight = float(limits::kMinRayWeight);
  const LoadedScene& scene_;
  World<M> world_;
  RenderSettings s_;
  F eps_;
  double tan_x_, tan_y_;
  Color ambient_, background_;
  std::vector<Color> light_colors_;
  std::vector<Tile> tiles_;
  std::vector<std::vector<uint32_t>> records_;  // per tile, for the prepass
  bool replay_ = false;
};

template <Model M>
Renderer<M>::Renderer(const LoadedScene& scene, RenderSettings s)
    : scene_(scene), world_(scene, s.local_frame, s.build_threads), s_(s) {
  if (std::string problem = limits::image_size_problem(s.width, s.height); !problem.empty())
    throw std::invalid_argument(problem);
  if (s.max_depth < 0 || s.max_depth > limits::kMaxDepth || s.tile_size < 1)
    throw std::invalid_argument("depth must be in 0.." + std::to_string(limits::kMaxDepth));
  const SceneDesc& d = scene.desc;
  eps_ = F(world_.radius * (sizeof(F) >= 8 ? 1e-7 : 1e-4));
  double aspect = double(s.width) / s.height;
  tan_y_ = std::tan(d.camera.fov_degrees * std::numbers::pi / 360);
  tan_x_ = tan_y_ * aspect;
  ambient_ = Color(d.ambient);
  background_ = Color(d.background);
  for (const LightDesc& l : d.lights) light_colors_.push_back(Color(l.color));
  for (int y = 0; y < s.height; y += s.tile_size)
    for (int x = 0; x < s.width; x += s.tile_size)
      tiles_.push_back(
          {x, y, std::min(x + s.tile_size, s.width), std::min(y + s.tile_size, s.height), int(tiles_.size())});
  records_.resize(tiles_.size());
}

template <Model M>
bool Renderer<M>::render_tile(const Tile& tile, Image& image, const std::atomic<bool>* cancel,
                              RayCounts& counts) const {
  if (has_prepass()) {
    Ctx ctx{counts, nullptr, &records_[tile.index], 0, nullptr};
    return run_tile<Pass::Replay>(tile, &image, cancel, ctx);
  }
  Ctx ctx{counts, nullptr, nullptr, 0, nullptr};
  return run_tile<Pass::Direct>(tile, &image, cancel, ctx);
}

template <Model M>
bool Renderer<M>::prepass_tile(const Tile& tile, const std::atomic<bool>* cancel, RayCounts& counts) {
  std::vector<uint32_t>& rec = records_[tile.index];
  rec.clear();
  Ctx ctx{counts, &rec, nullptr, 0, nullptr};
  return run_tile<Pass::Record>(tile, nullptr, cancel, ctx);
}

template <Model M>
RayCounts Renderer<M>::prepass(int threads, const std::function<void(int)>& on_tile) {
  replay_ = false;
  RayCounts c = for_tiles(threads, on_tile, nullptr,
                          [&](const Tile& t, RayCounts& tile_counts) { prepass_tile(t, nullptr, tile_counts); });
  replay_ = true;
  return c;
}

template <Model M>
RayCounts Renderer<M>::render(Image& image, int threads, const std::function<void(int)>& on_tile,
                              double* cpu_seconds) const {
  image = make_image(s_.width, s_.height);
  return for_tiles(threads, on_tile, cpu_seconds,
                   [&](const Tile& t, RayCounts& c) { render_tile(t, image, nullptr, c); });
}

template <Model M>
RayCounts Renderer<M>::observe(RayObserver<M>& observer, Image* image) const {
  if (image) *image = make_image(s_.width, s_.height);
  RayCounts counts;
  for (const Tile& t : tiles_) {
    Ctx ctx{counts, nullptr, nullptr, 0, &observer};
    run_tile<Pass::Direct>(t, image, nullptr, ctx);
  }
  return counts;
}

template <Model M>
Color Renderer<M>::observe_pixel(int x, int y, RayObserver<M>& observer) const {
  RayCounts counts;
  Ctx ctx{counts, nullptr, nullptr, 0, &observer};
  return trace<Pass::Direct>(primary_ray(x, y), 0, 1.f, kNoFace, ctx, RayKind::Primary);
}

}  // namespace rt
