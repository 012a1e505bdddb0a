# ga-benchmark's operations on gaigen (bench/ga-benchmark): the specs that
# bench/ga-benchmark/write_specs.py writes for the suite's models generate and
# compile (-Wshadow -Werror), and every operation's expression, on random
# blades, equals the brute-force reference: in the generic implementation for
# every model, in the specialized one for the models of SPECIALIZED (the
# others' specialized instances take minutes to compile; the benchmark itself
# compiles them, scripts/ga-benchmark.sh). The inverse kinematics, in its own
# algebra specialized from bench/ga-benchmark/ik-profiles/, gives the suite's
# values with no fallback. No network, nothing of the suite.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(gabm_dir ${PROJECT_SOURCE_DIR}/bench/ga-benchmark)
set(gabm_models c2ga c3ga e2ga e3ga e4ga e5ga h2ga h3ga h4ga m2ga m3ga)
set(gabm_specialized e3ga)
execute_process(COMMAND ${Python3_EXECUTABLE} ${gabm_dir}/write_specs.py ${CMAKE_CURRENT_BINARY_DIR}/specs
                RESULT_VARIABLE written OUTPUT_QUIET)
if(NOT written EQUAL 0)
  message(FATAL_ERROR "bench/ga-benchmark/write_specs.py failed")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${gabm_dir}/write_specs.py)

# Two translation units of about equal compile time, at -O0 (parsing and
# instantiating the checks is the time; the code they run needs no speed).
set(gabm_units "c3ga e2ga e4ga m2ga h3ga h4ga" "c2ga e3ga e5ga h2ga m3ga")
set(targets)
foreach(model IN LISTS gabm_models)
  gaigen_add_algebra(TARGET gabm_${model} SPEC ${CMAKE_CURRENT_BINARY_DIR}/specs/gabm_${model}.gaspec)
  target_compile_options(gabm_${model} PRIVATE -Wshadow -Werror -O0)
  list(APPEND targets gabm_${model})
endforeach()
file(GLOB ik_profiles ${gabm_dir}/ik-profiles/*.profile)
gaigen_add_algebra(TARGET gabm_c3ga_ik SPEC ${CMAKE_CURRENT_BINARY_DIR}/specs/gabm_c3ga_ik.gaspec PROFILE ${ik_profiles})
target_compile_options(gabm_c3ga_ik PRIVATE -Wshadow -Werror -O0)
list(APPEND targets gabm_c3ga_ik)
set(sources)
set(unit 0)
foreach(models IN LISTS gabm_units)
  separate_arguments(models)
  set(INCLUDES)
  set(TESTS)
  foreach(model IN LISTS models)
    string(SUBSTRING ${model} 0 1 kind)
    string(SUBSTRING ${model} 1 1 d)
    set(impls generic_only)
    if(model IN_LIST gabm_specialized)
      set(impls both)
    endif()
    string(APPEND INCLUDES "#include \"gabm_${model}.hpp\"\n")
    string(APPEND TESTS "TEST(ga_benchmark_operations, ${model}) {\n"
           "  gabm_check::check_model<gabm_${model}::impl<double>, gabm_${model}::dimension, gabm_check::${impls}>(gabm_check::metric('${kind}', ${d}));\n}\n")
    if(model STREQUAL "c3ga")  # the suite's inverse kinematics is in conformal D3 only, in its own algebra
      string(APPEND INCLUDES "#include \"gabm_c3ga_ik.hpp\"\n")
      string(APPEND TESTS "TEST(ga_benchmark_inverse_kinematics, c3ga) {\n"
             "  gabm_check::check_inverse_kinematics<gabm_c3ga_ik::impl<double>::generic>();\n"
             "  gabm_check::check_inverse_kinematics<gabm_c3ga_ik::impl<double>::specialized>();\n"
             "  EXPECT_EQ(gabm_c3ga_ik::fallback_total(), 0u);  // every step specialized\n}\n")
    endif()
  endforeach()
  string(REPLACE ";" " " MODELS "${models}")
  configure_file(models_test.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/models_test_${unit}.cpp @ONLY)
  list(APPEND sources ${CMAKE_CURRENT_BINARY_DIR}/models_test_${unit}.cpp)
  math(EXPR unit "${unit} + 1")
endforeach()

add_executable(ga_benchmark_tests ${sources})
target_include_directories(ga_benchmark_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${gabm_dir}/common
                                                      ${PROJECT_SOURCE_DIR}/tests/gaigen)
target_link_libraries(ga_benchmark_tests PRIVATE ${targets} gaigen_reference GTest::gtest_main)
target_compile_options(ga_benchmark_tests PRIVATE -O0)
gtest_discover_tests(ga_benchmark_tests DISCOVERY_TIMEOUT 60)
