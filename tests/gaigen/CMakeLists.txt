# Tests of the generator: the generated algebras against an independent
# brute-force reference, algebraic identities, and bad specs.
add_subdirectory(reference)

add_executable(gaigen_tests
  generated_e3ga_test.cpp generated_h3ga_test.cpp generated_c3ga_test.cpp
  identities_test.cpp bad_spec_test.cpp rational_test.cpp)
target_link_libraries(gaigen_tests PRIVATE e3ga h3ga c3ga gaigen_reference gaigen_core GTest::gtest_main)
target_compile_definitions(gaigen_tests PRIVATE
  GAIGEN_EXE="$<TARGET_FILE:gaigen>"
  BAD_SPEC_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad"
  TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(gaigen_tests gaigen)
gtest_discover_tests(gaigen_tests DISCOVERY_TIMEOUT 60)
