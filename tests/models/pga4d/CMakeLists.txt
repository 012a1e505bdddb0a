# Tests of the 3D projective GA model (raytracer/models/pga4d.hpp) against 3D LA: every
# computation on seeded random inputs, the degenerate cases, renders of
# tests/raytracer/data/small.scene, and no generic fallback in the
# specialized implementation.
add_executable(pga4d_tests test_pga4d_geometry.cpp test_pga4d_motions.cpp test_pga4d_render.cpp)
rt_config_libraries(rt_libraries 4dpga 3dla)  # the renders' World and Renderer, compiled once
target_link_libraries(pga4d_tests PRIVATE rt_core rt_image_compare p3ga ${rt_libraries} GTest::gtest_main)
target_compile_definitions(pga4d_tests PRIVATE RT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/raytracer/data")
add_dependencies(pga4d_tests rt_textures)
gtest_discover_tests(pga4d_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS models)
