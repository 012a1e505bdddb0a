# Tests of the generator: the generated algebras against an independent
# brute-force reference, algebraic identities, and bad specs.
add_subdirectory(reference)

# Test-only algebras, one of each kind (docs/spec-format.md): a skewed
# indefinite metric with every function kind (skew4), degenerate, null,
# Lorentzian, skewed split, zero and one-dimensional metrics, and dense
# metrics whose products run in the orthogonal basis (dense6, cl33,
# degenerate5). Their generated code must compile without any warning.
# GAIGEN_TESTS_COMPILE_OPTIONS is added to them and to gaigen_tests: -O1 by
# default, for time (dense6.cpp compiles in 25 s at -O1, 41 s at -O3; the
# checks need no speed, and -O1 keeps GCC's flow-based warnings, such as
# -Wmaybe-uninitialized, that -O0 turns off); scripts/sanitize.sh: -O0.
set(GAIGEN_TESTS_COMPILE_OPTIONS "-O1" CACHE STRING "Extra compile options of the test algebras and gaigen_tests")
set(test_algebras skew4 pga3 cga2 sta cl22 grassmann3 complex1 exactness dense6 cl33 degenerate5 pgau lanes)
foreach(name IN LISTS test_algebras)
  # both float types, for pgau too: the issue's PGA spec as a user writes it, with no float statement
  gaigen_add_algebra(TARGET ${name} SPEC specs/${name}.gaspec FLOATS double float)
  target_compile_options(${name} PRIVATE -Wshadow -Werror ${GAIGEN_TESTS_COMPILE_OPTIONS})
endforeach()
# lanes's generic source is pga3's in another namespace: -O0, for time (its
# lane code is in the header, which gaigen_tests compiles with the options above).
target_compile_options(lanes PRIVATE -O0)
# The 8D algebras, a random dense metric (rand8) and Cl(4,4) with off-diagonal
# entries (cl44): their megabytes of generated code compile at -O0 (under a
# minute rather than many at -O3); their checks need no speed.
# GAIGEN_TESTS_8D=OFF leaves them out (scripts/sanitize.sh, for time).
option(GAIGEN_TESTS_8D "Test the 8D algebras rand8 and cl44 (minutes of compilation)" ON)
set(algebras_8d)
set(tests_8d)
if(GAIGEN_TESTS_8D)
  set(algebras_8d rand8 cl44)
endif()
foreach(name IN LISTS algebras_8d)
  gaigen_add_algebra(TARGET ${name} SPEC specs/${name}.gaspec)
  target_compile_options(${name} PRIVATE -Wshadow -Werror -O0)
  set_source_files_properties(generated_${name}_test.cpp PROPERTIES COMPILE_OPTIONS -O0)
  list(APPEND tests_8d generated_${name}_test.cpp)
endforeach()

add_executable(gaigen_tests
  generated_e3ga_test.cpp generated_h3ga_test.cpp generated_c3ga_test.cpp generated_skew4_test.cpp
  generated_pga3_test.cpp generated_cga2_test.cpp generated_sta_test.cpp generated_cl22_test.cpp
  generated_grassmann3_test.cpp generated_complex1_test.cpp generated_lanes_test.cpp exactness_test.cpp
  generated_dense6_test.cpp generated_cl33_test.cpp generated_degenerate5_test.cpp ${tests_8d}
  inverse_test.cpp pga_join_meet_test.cpp versor_calculus_test.cpp identities_test.cpp bad_spec_test.cpp hostile_names_test.cpp output_test.cpp profile_test.cpp rational_test.cpp
  result_types_test.cpp runtime_test.cpp)
target_include_directories(gaigen_tests PRIVATE ${PROJECT_SOURCE_DIR}/gaigen/runtime)
target_link_libraries(gaigen_tests PRIVATE e3ga h3ga c3ga ${test_algebras} ${algebras_8d} gaigen_reference gaigen_core GTest::gtest_main)
target_compile_options(gaigen_tests PRIVATE ${GAIGEN_TESTS_COMPILE_OPTIONS})
target_compile_definitions(gaigen_tests PRIVATE
  GAIGEN_EXE="$<TARGET_FILE:gaigen>"
  CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  BAD_SPEC_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad"
  PGAU_SPEC="${CMAKE_CURRENT_SOURCE_DIR}/specs/pgau.gaspec"
  LANES_HEADER="${CMAKE_BINARY_DIR}/generated/lanes/lanes.hpp"
  TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(gaigen_tests gaigen)
gtest_discover_tests(gaigen_tests DISCOVERY_TIMEOUT 60)
