# bench_klein: our PGA against klein (jeremyong/klein, header-only C++ with
# SSE), built only with -DKLEIN_DIR=<a klein checkout> (bench/CMakeLists.txt);
# scripts/klein.sh builds, checks, times and counts it into
# docs/results/klein.md. Four builds of the same source, both sides with
# the same flags: the tree's with -msse3 (klein's own target's minimum;
# -fno-tree-slp-vectorize where cmake/compiler_checks.cmake found GCC's
# float-rounding defect), the same with the SLP vectorizer on, that with
# SSE4.1 (klein's klein_sse42 target: -msse4.1 and KLEIN_SSE_4_1), and x86-64-v3
# (-march=x86-64-v3: AVX2 and FMA, the three-operand AVX encodings; not
# native, whose AVX-512 valgrind 3.19 cannot run).
if(NOT EXISTS ${KLEIN_DIR}/public/klein/klein.hpp)
  message(FATAL_ERROR "KLEIN_DIR=${KLEIN_DIR}: no public/klein/klein.hpp there (a checkout of jeremyong/klein)")
endif()
gaigen_add_algebra(TARGET pga_klein_bench SPEC ${CMAKE_CURRENT_SOURCE_DIR}/pga_klein.gaspec FLOATS float)
set(variants "bench_klein\;-msse3" "bench_klein_slp\;-msse3 -ftree-slp-vectorize"
             "bench_klein_sse41\;-msse4.1 -DKLEIN_SSE_4_1 -ftree-slp-vectorize"
             "bench_klein_avx2\;-march=x86-64-v3 -DKLEIN_SSE_4_1 -ftree-slp-vectorize")
foreach(variant IN LISTS variants)
  list(GET variant 0 name)
  list(GET variant 1 flags)
  add_executable(${name} bench_klein.cpp)
  target_include_directories(${name} SYSTEM PRIVATE ${KLEIN_DIR}/public)
  target_link_libraries(${name} PRIVATE pga_klein_bench benchmark::benchmark)
  separate_arguments(flags)
  target_compile_options(${name} PRIVATE ${flags})
endforeach()
