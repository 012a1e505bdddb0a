# Tests of the generator: the generated algebras against an independent
# brute-force reference, algebraic identities, and bad specs.
add_subdirectory(reference)

# A test-only algebra with a non-diagonal metric and every function kind.
gaigen_algebra(skew4 ${CMAKE_CURRENT_SOURCE_DIR}/specs/skew4.gaspec)
# Non-diagonal metrics whose products run in the orthogonal basis (congruence).
foreach(name dense6 cl33 degenerate5)
  gaigen_algebra(${name} ${CMAKE_CURRENT_SOURCE_DIR}/specs/${name}.gaspec)
endforeach()

add_executable(gaigen_tests
  generated_e3ga_test.cpp generated_h3ga_test.cpp generated_c3ga_test.cpp generated_skew4_test.cpp
  generated_dense6_test.cpp generated_cl33_test.cpp generated_degenerate5_test.cpp
  identities_test.cpp bad_spec_test.cpp rational_test.cpp)
target_link_libraries(gaigen_tests PRIVATE e3ga h3ga c3ga skew4 dense6 cl33 degenerate5 gaigen_reference gaigen_core GTest::gtest_main)
target_compile_definitions(gaigen_tests PRIVATE
  GAIGEN_EXE="$<TARGET_FILE:gaigen>"
  BAD_SPEC_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad"
  TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(gaigen_tests gaigen)
gtest_discover_tests(gaigen_tests DISCOVERY_TIMEOUT 60)
