# Google Benchmark microbenchmarks and report drivers.
# bench_products: c3ga's products, and a PGA section on the spec a klein or
# ganja.js user writes (tests/gaigen/specs/pgau.gaspec), generated here at
# the build type's optimization.
gaigen_add_algebra(TARGET pgau_bench SPEC ${PROJECT_SOURCE_DIR}/tests/gaigen/specs/pgau.gaspec FLOATS double)
add_executable(bench_products products_bench.cpp products_pga.cpp)
target_link_libraries(bench_products PRIVATE c3ga pgau_bench benchmark::benchmark)

# gnuplot draws the plots at run time (Debian package gnuplot-nox, in deps.sh; bench/gnuplot.hpp).
find_program(GNUPLOT_EXECUTABLE gnuplot)

# figure4: the paper's Figure 4 table, from the per-configuration executables
# of every configuration of the registry.
add_executable(figure4 figure4.cpp)
target_link_libraries(figure4 PRIVATE rt_config rt_image_compare nlohmann_json::nlohmann_json five_models_command)
target_compile_definitions(figure4 PRIVATE RT_GNUPLOT="${GNUPLOT_EXECUTABLE}")

# bench_models: the paper's computations for every configuration of the
# registry, in one process; one generated source per configuration.
rt_config_sources(model_sources ${CMAKE_CURRENT_SOURCE_DIR}/models_bench_entry.cpp.in)
rt_config_libraries(rt_libraries)
add_executable(bench_models models_bench_main.cpp ${model_sources})
target_include_directories(bench_models PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bench_models PRIVATE rt_core rt_config benchmark::benchmark ${rt_libraries})
add_subdirectory(embree)
add_subdirectory(accuracy)
add_subdirectory(scaling)
add_subdirectory(stability)
# bench_klein (bench/klein/): only with -DKLEIN_DIR=<a checkout of jeremyong/klein>.
set(KLEIN_DIR "" CACHE PATH "A checkout of jeremyong/klein: builds bench/klein/ (scripts/klein.sh)")
if(KLEIN_DIR)
  add_subdirectory(klein)
endif()
