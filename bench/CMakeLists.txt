# Google Benchmark microbenchmarks and report drivers.
add_executable(bench_products products_bench.cpp)
target_link_libraries(bench_products PRIVATE c3ga benchmark::benchmark)

# figure4: the paper's Figure 4 table, from the per-configuration executables.
add_executable(figure4 figure4.cpp)
target_link_libraries(figure4 PRIVATE rt_image_compare nlohmann_json::nlohmann_json)
