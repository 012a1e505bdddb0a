// Every configuration of the registry (rt_configs.inc), each replay made by
// its own generated source (replay_entry.cpp.in).
#include "replay.hpp"

namespace rt::embree_bench {
#define RT_CONFIG(id, model, impl, precision) std::unique_ptr<ModelReplay> make_##id(const LoadedScene& scene);
#include "rt_configs.inc"
#undef RT_CONFIG

std::span<const ModelConfig> model_configs() {
  static const ModelConfig table[] = {
#define RT_CONFIG(id, model, impl, precision) {Config{model, impl, precision}, &make_##id},
#include "rt_configs.inc"
#undef RT_CONFIG
  };
  return table;
}
}  // namespace rt::embree_bench
