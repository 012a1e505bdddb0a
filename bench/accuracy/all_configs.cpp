// Every configuration of the registry (rt_configs.inc), each made by its own
// generated source (config_entry.cpp.in).
#include "config.hpp"

namespace rt::accuracy {
#define RT_CONFIG(id, model, impl, precision) std::unique_ptr<Config> make_##id();
#include "rt_configs.inc"
#undef RT_CONFIG

std::vector<std::unique_ptr<Config>> make_all_configs() {
  std::vector<std::unique_ptr<Config>> all;
#define RT_CONFIG(id, model, impl, precision) all.push_back(make_##id());
#include "rt_configs.inc"
#undef RT_CONFIG
  return all;
}
}  // namespace rt::accuracy
