# Tests of the 4D LA model (against 3D LA) and of the image-diff tool.

# rt_image_compare and build/bin/imgdiff.
add_executable(image_compare_tests test_image_compare.cpp)
target_link_libraries(image_compare_tests PRIVATE rt_image_compare GTest::gtest_main)
target_compile_definitions(image_compare_tests PRIVATE IMGDIFF="$<TARGET_FILE:imgdiff>")
add_dependencies(image_compare_tests imgdiff)
gtest_discover_tests(image_compare_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS tools)

# The 4D LA model against 3D LA: computations, degenerate cases, renders.
add_executable(la4d_tests test_la4d.cpp test_render_la4d.cpp)
rt_config_libraries(rt_libraries 4dla 3dla)  # the renders' World and Renderer, compiled once
target_link_libraries(la4d_tests PRIVATE rt_core rt_image_compare ${rt_libraries} GTest::gtest_main)
target_compile_definitions(la4d_tests PRIVATE RT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/raytracer/data")
add_dependencies(la4d_tests rt_textures)
gtest_discover_tests(la4d_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS la4d)
