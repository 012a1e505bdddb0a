# Tests of the 4D LA model (against 3D LA) and of the image-diff tool.

# rt_image_compare and build/bin/imgdiff.
add_executable(image_compare_tests test_image_compare.cpp)
target_link_libraries(image_compare_tests PRIVATE rt_image_compare GTest::gtest_main)
target_compile_definitions(image_compare_tests PRIVATE IMGDIFF="$<TARGET_FILE:imgdiff>")
add_dependencies(image_compare_tests imgdiff)
gtest_discover_tests(image_compare_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS tools)
