// The viewer's engines: one per configuration of the registry (rt_configs.inc),
// each made by its configuration's library (raytracer/app/viewer_entry.cpp.in).
#include "app/config.hpp"
#include "viewer/model_render.hpp"

namespace rt::viewer {
#define RT_CONFIG(id, model, impl, precision) \
  std::unique_ptr<ModelRender> make_##id(std::shared_ptr<const LoadedScene>, RenderSettings);
#include "rt_configs.inc"
#undef RT_CONFIG

std::span<const EngineEntry> engines() {
  static const EngineEntry table[] = {
#define RT_CONFIG(id, model, impl, precision) {Config{model, impl, precision}, &make_##id},
#include "rt_configs.inc"
#undef RT_CONFIG
  };
  return table;
}
}  // namespace rt::viewer
