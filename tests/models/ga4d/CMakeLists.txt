# Tests of the 4D GA model (raytracer/models/ga4d.hpp) against 3D LA: every
# computation on seeded random inputs, the degenerate cases, renders of
# tests/raytracer/data/small.scene, and no generic fallback in the
# specialized implementation.
add_executable(ga4d_tests test_ga4d_geometry.cpp test_ga4d_motions.cpp test_ga4d_render.cpp)
rt_config_libraries(rt_libraries 4dga 3dla)  # the renders' World and Renderer, compiled once
target_link_libraries(ga4d_tests PRIVATE rt_core rt_image_compare h3ga ${rt_libraries} GTest::gtest_main)
target_compile_definitions(ga4d_tests PRIVATE RT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/raytracer/data")
add_dependencies(ga4d_tests rt_textures)
gtest_discover_tests(ga4d_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS models)
