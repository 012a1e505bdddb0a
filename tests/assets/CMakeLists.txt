# Tests of raytracer/assets: meshes, the teapot, OBJ, PNG, textures.
add_executable(assets_tests
  test_image.cpp
  test_primitives.cpp
  test_teapot.cpp
  test_obj_loader.cpp
  test_texture.cpp
  test_procedural.cpp
)
target_link_libraries(assets_tests PRIVATE rt_assets GTest::gtest_main)
target_compile_definitions(assets_tests PRIVATE
  RT_TEST_SCENE_DATA_DIR="${PROJECT_SOURCE_DIR}/scenes/data")
gtest_discover_tests(assets_tests TEST_PREFIX "assets." DISCOVERY_TIMEOUT 30)
