# Tests of the 5D conformal GA model (paper section 4.5) against 3D LA: every
# geometric computation on seeded random inputs, the degenerate cases, whole
# renders of tests/raytracer/data/small.scene, and no generic fallback in the
# specialized implementation.
add_executable(ga5d_tests test_ga5d_geometry.cpp test_ga5d_render.cpp)
rt_config_libraries(rt_libraries 5dga 3dla)  # the renders' World and Renderer, compiled once
target_link_libraries(ga5d_tests PRIVATE rt_core rt_image_compare c3ga ${rt_libraries} GTest::gtest_main)
target_compile_definitions(ga5d_tests PRIVATE RT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/raytracer/data")
add_dependencies(ga5d_tests rt_textures)
gtest_discover_tests(ga5d_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS models)
