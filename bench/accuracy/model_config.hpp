#pragma once
// Config for one model type M, using only the Model concept
// (core/model.hpp) and the core's World/Renderer, so that what is measured
// is each model's own computation:
//   line     M::line(M::point(a), M::point(b))
//   hit      World<M>::nearest (the model's bounding spheres, BSP, triangle test)
//   reflect  M::reflect(line, plane_of(face), hit point)
//   refract  M::refract(..., eta), eta = 1/ior entering (by the model's own
//            cos_angle), ior leaving; ior is the material's if it is
//            transparent, else 1.5, so that every hit gives a sample
// Read back: points by M::coordinates; a line's unit direction u by
// M::cos_angle(line, axis_i) = u . e_i against the model's own lines
// through the origin along the axes (the concept's only way out for a
// direction; in every model it is the inner product of the two direction
// parts, which against a unit axis is a single coordinate, no rounding).
#include <chrono>
#include <limits>
#include <optional>
#include <type_traits>

#include "config.hpp"
#include "core/model.hpp"
#include "core/render.hpp"
#include "models/la3d.hpp"

namespace rt::accuracy {

template <Model M>
class ModelConfig final : public Config {
 public:
  using F = typename M::Scalar;
  explicit ModelConfig(rt::Config info) : info_(info) {}

  const rt::Config& info() const override { return info_; }
  void build(const LoadedScene& scene, const RenderSettings& rs) override {
    scene_ = &scene;
    renderer_.reset();
    renderer_.emplace(scene, rs);
  }
  void release() override { renderer_.reset(); }

  double render(Image& image) const override {
    auto t0 = std::chrono::steady_clock::now();
    renderer_->render(image, 1);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  void trace(const std::vector<RayInput>& rays, std::vector<RayAnswer>& out) const override {
    const World<M>& world = renderer_->world();
    F eps = F(world.radius * (sizeof(F) >= 8 ? 1e-7 : 1e-4));  // the renderer's, core/render.hpp
    auto o = M::point(F(0), F(0), F(0));
    const typename M::Line axes[3] = {M::line(o, M::point(F(1), F(0), F(0))), M::line(o, M::point(F(0), F(1), F(0))),
                                      M::line(o, M::point(F(0), F(0), F(1)))};
    auto direction = [&](const typename M::Line& l) {
      return Vec3L{Real(M::cos_angle(l, axes[0])), Real(M::cos_angle(l, axes[1])), Real(M::cos_angle(l, axes[2]))};
    };
    out.assign(rays.size(), RayAnswer{});
    for (std::size_t i = 0; i < rays.size(); ++i) {
      const RayInput& r = rays[i];
      auto line = M::line(M::point(F(r.a[0]), F(r.a[1]), F(r.a[2])), M::point(F(r.b[0]), F(r.b[1]), F(r.b[2])));
      TriangleHit<M> hit;
      uint32_t face = kNoFace;
      if (!world.nearest(line, eps, F(r.tmax), r.skip, hit, face)) continue;
      RayAnswer& ans = out[i];
      ans.face = face;
      const auto& md = world.meshes[face_mesh(face)];
      const typename M::Plane& plane = M::plane_of(md.tris[face_index(face)]);
      ans.point = point_of(hit.point);
      ans.reflected = direction(M::reflect(line, plane, hit.point));
      const MaterialDesc& mat = scene_->desc.materials[md.material];
      double ior = mat.transparency > 0 ? mat.ior : 1.5;
      bool front = M::cos_angle(line, plane) < 0;
      typename M::Line refracted;
      if (M::refract(line, plane, hit.point, front ? F(1 / ior) : F(ior), refracted)) {
        ans.refracts = true;
        ans.refracted = direction(refracted);
      }
    }
  }

  const LocalFrame& frame() const override { return renderer_->world().frame; }

  SphereAnswer sphere(const RayInput& r, const std::array<double, 3>& c, double radius) const override {
    auto line = M::line(M::point(F(r.a[0]), F(r.a[1]), F(r.a[2])), M::point(F(r.b[0]), F(r.b[1]), F(r.b[2])));
    F t0{}, t1{};
    SphereAnswer a;
    a.hit = M::intersect(line, M::sphere(M::point(F(c[0]), F(c[1]), F(c[2])), F(radius)), t0, t1);
    if (a.hit) a.t0 = double(t0), a.t1 = double(t1);
    return a;
  }

  std::array<Vec3L, 4> chain(const std::vector<Motion>& cycle, std::size_t steps, bool renormalize) const override {
    std::vector<typename M::Transform> ops;
    for (const Motion& m : cycle) ops.push_back(M::transform(m));
    typename M::Transform T = M::transform(Motion{});
    for (std::size_t i = 0; i < steps; ++i) {
      T = M::compose(T, ops[i % ops.size()]);
      if (renormalize) T = M::renormalize(T);
    }
    return {point_of(M::apply(T, M::point(F(0), F(0), F(0)))), point_of(M::apply(T, M::point(F(1), F(0), F(0)))),
            point_of(M::apply(T, M::point(F(0), F(1), F(0)))), point_of(M::apply(T, M::point(F(0), F(0), F(1))))};
  }

 private:
  // M::coordinates gives doubles, which would round the long double
  // reference's points to double precision; the reference is LA3D, whose
  // points are plain fields, so it is read directly.
  static Vec3L point_of(const typename M::Point& q) {
    if constexpr (std::is_base_of_v<LA3D<Real>, M>) {
      return {q.x, q.y, q.z};
    } else {
      auto c = M::coordinates(q);
      return {Real(c[0]), Real(c[1]), Real(c[2])};
    }
  }

  rt::Config info_;
  const LoadedScene* scene_ = nullptr;
  std::optional<Renderer<M>> renderer_;
};

}  // namespace rt::accuracy
