// bench_models: the paper's computations for every configuration of the
// registry (rt_configs.inc), in one process; each registered by its own
// generated source (models_bench_entry.cpp.in).
#include <benchmark/benchmark.h>

namespace rt::bench {
#define RT_CONFIG(id, model, impl, precision) void register_##id();
#include "rt_configs.inc"
#undef RT_CONFIG
}  // namespace rt::bench

int main(int argc, char** argv) {
#define RT_CONFIG(id, model, impl, precision) rt::bench::register_##id();
#include "rt_configs.inc"
#undef RT_CONFIG
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
