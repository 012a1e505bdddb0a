# The profile-guided loop on the ray tracer's models on a generated algebra (docs/profile-format.md):
# each test generates a model's algebra from its thin spec, builds the model's
# executable against it at test time, renders two scenes profiled, regenerates
# from both profiles and renders again. The link line is the one the trees'
# own executables use (rt_core, rt_assets and their libraries).
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/link.rsp CONTENT
  "$<TARGET_FILE:rt_core_app> $<TARGET_FILE:rt_config> $<TARGET_FILE:rt_core> $<TARGET_FILE:five_models_command> $<TARGET_FILE:rt_assets> $<TARGET_FILE:tinyobjloader::tinyobjloader> $<TARGET_FILE:assimp::assimp> $<TARGET_FILE:PNG::PNG> $<TARGET_FILE:ZLIB::ZLIB> -pthread\n")
# The models on a generated algebra, "model=algebra,...", from the registry.
set(pgo_models "")
get_property(models GLOBAL PROPERTY RT_MODELS)
foreach(m IN LISTS models)
  rt_model_get(a ${m} ALGEBRA)
  if(a)
    list(APPEND pgo_models "${m}=${a}")
  endif()
endforeach()
list(JOIN pgo_models "," pgo_models)
add_executable(pgo_tests thin_loop_test.cpp)
target_include_directories(pgo_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/gaigen)
target_link_libraries(pgo_tests PRIVATE rt_image_compare GTest::gtest_main)
target_compile_definitions(pgo_tests PRIVATE
  GAIGEN_EXE="$<TARGET_FILE:gaigen>"
  CXX_COMPILER="${CMAKE_CXX_COMPILER}"
  RT_SOURCE_DIR="${RT_SOURCE_DIR}"
  RT_ENTRY_DIR="${CMAKE_BINARY_DIR}/raytracer/generated"
  RT_LINK_FILE="${CMAKE_CURRENT_BINARY_DIR}/link.rsp"
  RT_BASELINE_EXE="$<TARGET_FILE:rt-3dla-double>"
  RT_GA_MODELS="${pgo_models}"
  SPEC_DIR="${PROJECT_SOURCE_DIR}/algebras"
  SCENE_DIR="${PROJECT_SOURCE_DIR}/scenes"
  RT_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/raytracer/data"
  TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
add_dependencies(pgo_tests gaigen rt_core rt_core_app rt_config five_models_command rt_assets rt-3dla-double rt_textures)
gtest_discover_tests(pgo_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS pgo TIMEOUT 900)
