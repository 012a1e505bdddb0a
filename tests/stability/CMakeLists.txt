# Tests: the invariants of the stability suite (bench/stability)
# for every configuration: the stiff cases' invariants, no NaN or Inf far
# away or at extreme scales, and one image at scales 1e-6, 1 and 1e6.
add_executable(stability_tests test_stability.cpp)
target_link_libraries(stability_tests PRIVATE rt_stability GTest::gtest_main)
target_compile_definitions(stability_tests PRIVATE RT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/raytracer/data")
add_dependencies(stability_tests rt_textures)
gtest_discover_tests(stability_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS stability)
