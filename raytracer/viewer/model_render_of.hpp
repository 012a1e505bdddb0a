#pragma once
// ModelRender for one model type: Renderer<M> and the ray-path observer.
#include <limits>

#include "viewer/model_render.hpp"

namespace rt::viewer {

template <Model M>
class ModelRenderOf final : public ModelRender {
 public:
  ModelRenderOf(std::shared_ptr<const LoadedScene> scene, RenderSettings s, std::string config)
      : scene_(std::move(scene)), renderer_(*scene_, s), config_(std::move(config)) {
    renderer_.use_prepass(true);
  }
  const std::vector<Tile>& tiles() const override { return renderer_.tiles(); }
  bool trace_tile(const Tile& tile, const std::atomic<bool>* cancel, RayCounts& counts) override {
    return renderer_.prepass_tile(tile, cancel, counts);
  }
  bool replay_tile(const Tile& tile, Image& image, const std::atomic<bool>* cancel, RayCounts& counts) override {
    return renderer_.render_tile(tile, image, cancel, counts);
  }
  RayPath ray_path(int x, int y) const override {
    Observer o(renderer_.world());
    RayPath path;
    path.config = config_;
    Color c = renderer_.observe_pixel(x, y, o);
    path.color = {c.r, c.g, c.b};
    path.steps = std::move(o.steps);
    return path;
  }

 private:
  using F = typename M::Scalar;
  struct Observer final : RayObserver<M> {
    explicit Observer(const World<M>& w) : world(w) {}
    void ray(RayKind kind, int depth, const typename M::Line& line, F tmin, F, uint32_t, uint32_t face, F t) override {
      RayStep s;
      s.kind = kind;
      s.depth = depth;
      s.face = face;
      if (kind != RayKind::Shadow && face != kNoFace) {
        // The hit point as the renderer computed it: the same intersection
        // on the same line (the replay of the prepass does exactly this).
        TriangleHit<M> hit;
        const auto& tri = world.meshes[face_mesh(face)].tris[face_index(face)];
        s.hit = M::intersect(line, tri, tmin, std::numeric_limits<F>::infinity(), hit);
        s.t = double(t) * world.frame.unit;  // the world computes in its local frame (core/scene.hpp)
        if (s.hit) {
          auto p = M::coordinates(hit.point);
          for (int i = 0; i < 3; ++i) s.point[i] = world.frame.origin[i] + world.frame.unit * p[i];
        }
      }
      steps.push_back(s);
    }
    const World<M>& world;
    std::vector<RayStep> steps;
  };

  std::shared_ptr<const LoadedScene> scene_;
  Renderer<M> renderer_;
  std::string config_;
};

}  // namespace rt::viewer
