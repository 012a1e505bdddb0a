// raytrace: every configuration of the registry, chosen by --model, --impl and
// --precision (each configuration's run is in its rtm_ library).
#include "app/options.hpp"

namespace rt::app {
#define RT_CONFIG(id, model, impl, precision) int id##_run(const Options& o);
#include "rt_configs.inc"
#undef RT_CONFIG
}  // namespace rt::app

int main(int argc, char** argv) {
  using namespace rt::app;
  static const ModelEntry entries[] = {
#define RT_CONFIG(id, model, impl, precision) {rt::Config{model, impl, precision}, &id##_run},
#include "rt_configs.inc"
#undef RT_CONFIG
  };
  return main_with(argc, argv, entries);
}
