# Google Benchmark microbenchmarks and report drivers.
add_executable(bench_products products_bench.cpp)
target_link_libraries(bench_products PRIVATE c3ga benchmark::benchmark)
