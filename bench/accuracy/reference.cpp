#include "reference.hpp"

#include "core/ray_record.hpp"
#include "model_config.hpp"

namespace rt::accuracy {

namespace {

// Every ray the reference render traces, as RayInputs (core/ray_record.hpp).
class Collector final : public RayObserver<Reference> {
 public:
  explicit Collector(Real radius) : radius_(radius) {}
  void ray(RayKind kind, int, const Reference::Line& l, Real, Real tmax, uint32_t skip, uint32_t, Real) override {
    RayInput r;
    // b is one scene radius away rather than one unit, so that rounding a
    // and b to double (or float) disturbs the direction no more than the
    // scene's own coordinates are disturbed.
    Reference::Vec b = Reference::madd(l.q, radius_, l.u);
    r.a = {double(l.q.x), double(l.q.y), double(l.q.z)};
    r.b = {double(b.x), double(b.y), double(b.z)};
    r.tmax = double(tmax);
    r.skip = skip;
    r.kind = uint8_t(kind);
    rays.push_back(r);
  }
  std::vector<RayInput> rays;

 private:
  Real radius_;
};

}  // namespace

std::unique_ptr<Config> make_reference() {
  return std::make_unique<ModelConfig<Reference>>(
      rt::Config{rt::baseline_model().name, std::nullopt, rt::Precision::long_double});
}

std::vector<std::size_t> even_sample(std::size_t n, std::size_t k) {
  std::vector<std::size_t> idx;
  if (k >= n) k = n;
  idx.reserve(k);
  for (std::size_t i = 0; i < k; ++i) idx.push_back(std::size_t((unsigned __int128)i * n / k));
  return idx;
}

Recording record_reference(const LoadedScene& scene, const RenderSettings& rs, std::size_t max_rays) {
  Renderer<Reference> renderer(scene, rs);
  Recording rec;
  rec.scene_radius = renderer.world().radius;
  Collector collector(Real(rec.scene_radius));
  renderer.observe(collector, &rec.image);
  rec.traced = collector.rays.size();
  for (std::size_t i : even_sample(collector.rays.size(), max_rays)) rec.rays.push_back(collector.rays[i]);
  return rec;
}

}  // namespace rt::accuracy
