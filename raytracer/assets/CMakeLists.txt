# Meshes, PNG images and procedural textures (model-neutral).
# Tests: tests/assets. Headers are included as "assets/<name>.hpp".
add_library(rt_assets
  mesh.cpp
  primitives.cpp
  bezier_patches.cpp
  detail/revolve.cpp
  obj_loader.cpp
  obj_check.cpp
  mesh_file.cpp
  input_file.cpp
  image.cpp
  atomic_file.cpp
  texture.cpp
  procedural.cpp
)
target_include_directories(rt_assets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rt_assets PUBLIC PNG::PNG PRIVATE tinyobjloader::tinyobjloader assimp::assimp)
target_compile_features(rt_assets PUBLIC cxx_std_20)

add_executable(make_textures make_textures.cpp)
target_link_libraries(make_textures PRIVATE rt_assets five_models_command)

# The textures are generated at build time, never stored in git.
set(RT_TEXTURE_DIR ${CMAKE_BINARY_DIR}/scenes/textures)
set(rt_texture_files
  ${RT_TEXTURE_DIR}/wood.png
  ${RT_TEXTURE_DIR}/wood_bump.png
  ${RT_TEXTURE_DIR}/teapot.png
  ${RT_TEXTURE_DIR}/teapot_bump.png
)
add_custom_command(
  OUTPUT ${rt_texture_files}
  COMMAND make_textures --out ${RT_TEXTURE_DIR}
  DEPENDS make_textures
  COMMENT "Generating procedural textures in ${RT_TEXTURE_DIR}"
  VERBATIM
)
add_custom_target(rt_textures ALL DEPENDS ${rt_texture_files})

# For the core (default texture directory) and the tests (data files).
set(RT_TEXTURE_DIR ${RT_TEXTURE_DIR} PARENT_SCOPE)
set(RT_SCENE_DATA_DIR ${PROJECT_SOURCE_DIR}/scenes/data PARENT_SCOPE)
set_target_properties(rt_assets PROPERTIES
  RT_TEXTURE_DIR ${RT_TEXTURE_DIR}
  RT_SCENE_DATA_DIR ${PROJECT_SOURCE_DIR}/scenes/data)
