# Tests: the Embree comparison (bench/embree): recording, ray files, replay
# through 3dla's traversal and through Embree 3, on the small test scene.
add_executable(embree_tests test_embree.cpp)
rt_config_libraries(rt_libraries 3dla)  # the replays' World and Renderer, compiled once
target_link_libraries(embree_tests PRIVATE rt_embree ${rt_libraries} GTest::gtest_main)
target_compile_definitions(embree_tests PRIVATE RT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/raytracer/data")
add_dependencies(embree_tests rt_textures)
gtest_discover_tests(embree_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS embree)
