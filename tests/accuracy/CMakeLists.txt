# Tests: the accuracy tool (bench/accuracy) on the small test scene, through
# its library (properties of the measurement) and its command line.
add_executable(accuracy_tests test_accuracy.cpp)
target_link_libraries(accuracy_tests PRIVATE rt_accuracy GTest::gtest_main)
target_compile_definitions(accuracy_tests PRIVATE
  RT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/raytracer/data"
  RT_ACCURACY_EXE="$<TARGET_FILE:accuracy>")
add_dependencies(accuracy_tests accuracy rt_textures)
# One process: the properties share one measurement of every configuration.
add_test(NAME accuracy_tests COMMAND accuracy_tests)
set_tests_properties(accuracy_tests PROPERTIES LABELS accuracy)
