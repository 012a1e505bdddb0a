# The ray tracer: assets (meshes, PNG, textures), the shared core, the models, the apps.
add_subdirectory(assets)

set(RT_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR} CACHE INTERNAL "raytracer/ source dir")
if(NOT DEFINED RT_TEXTURE_DIR)
  set(RT_TEXTURE_DIR ${CMAKE_BINARY_DIR}/scenes/textures)
endif()

# The features of the core (core/features.hpp): all, or what one scene needs,
# as `raytrace --print-features SCENE` prints it (scripts/scene-build.sh).
set(RT_ALL_FEATURES box sphere lathe teapot obj specular reflection refraction texture bump CACHE INTERNAL
    "every feature of core/features.hpp, in its order")
set(RT_FEATURES all CACHE STRING
    "Ray tracer features: all, or a list of ${RT_ALL_FEATURES} (raytrace --print-features SCENE)")

# rt_core_library(NAME FEATURES): the model-neutral part of the core (scene
# format, loading) and the command line, built with FEATURES (all, none or a
# list). Its compile definition is PUBLIC, so that the models linking it
# instantiate the core with the same features.
function(rt_core_library name features)
  if(NOT features STREQUAL "all")
    foreach(f IN LISTS features)
      if(NOT f IN_LIST RT_ALL_FEATURES AND NOT f STREQUAL "none")
        message(FATAL_ERROR "RT_FEATURES: unknown feature '${f}' (expected all, none, or a list of ${RT_ALL_FEATURES})")
      endif()
    endforeach()
    if("refraction" IN_LIST features AND NOT "reflection" IN_LIST features)
      message(FATAL_ERROR "RT_FEATURES: refraction needs reflection (total internal reflection)")
    endif()
  endif()
  set(src ${RT_SOURCE_DIR})
  get_target_property(texture_dir rt_assets RT_TEXTURE_DIR)
  add_library(${name} STATIC ${src}/core/scene_parser.cpp ${src}/core/scene_load.cpp ${src}/core/scene_frame.cpp ${src}/core/features.cpp ${src}/core/workers.cpp ${src}/app/options.cpp)
  target_include_directories(${name} PUBLIC ${src})
  target_link_libraries(${name} PUBLIC rt_assets Threads::Threads nlohmann_json::nlohmann_json PRIVATE five_models_command)
  list(JOIN RT_ALL_FEATURES "," known)
  target_compile_definitions(${name} PRIVATE RT_TEXTURE_DIR="${texture_dir}" GAIGEN_PROFILED=$<BOOL:${GAIGEN_PROFILE}>
                                             RT_FEATURES_KNOWN="${known}")
  if(NOT features STREQUAL "all")
    list(JOIN features "," built)
    target_compile_definitions(${name} PUBLIC RT_FEATURES_BUILT="${built}")
  endif()
  target_compile_features(${name} PUBLIC cxx_std_20)
endfunction()
rt_core_library(rt_core "${RT_FEATURES}")
if(NOT RT_FEATURES STREQUAL "all")
  message(STATUS "Ray tracer features: ${RT_FEATURES} (a per-scene build: tests/ is left out)")
endif()

# Extra compile options of each configuration's instantiation (its rtm_
# library) and of the model tests (tests/models): empty, the build type's;
# scripts/sanitize.sh: -O0, where these hold most of the sanitized build's
# compile time (the ga4d render test 10 s against 89 s at -O1).
set(RT_MODELS_COMPILE_OPTIONS "" CACHE STRING "Extra compile options of the configurations' instantiations and the model tests")

# rt_add_model(MODEL <name> [IMPL <impl>] PRECISION double|float TYPE <C++ type>
#              HEADER <header> [LIBRARIES <targets>...]
#              [CORE <core library> EXE <executable> UNLISTED])
# Adds one configuration of the ray tracer: a static library rtm_<id> with the
# instantiation run_model<TYPE>, the executable rt-<model>[-<impl>]-<precision>
# that contains only it, and an entry in `raytrace`'s registry. IMPL is
# "specialized" or "generic" for the GA models and omitted for 3dla and 4dla.
# CORE (default rt_core, see rt_core_library), EXE and UNLISTED (in neither
# raytrace nor bench/) make an extra executable, such as the tests' one with
# fewer features.
function(rt_add_model)
  cmake_parse_arguments(A "UNLISTED" "MODEL;IMPL;PRECISION;TYPE;HEADER;CORE;EXE" "LIBRARIES" ${ARGN})
  foreach(req MODEL PRECISION TYPE HEADER)
    if(NOT A_${req})
      message(FATAL_ERROR "rt_add_model: ${req} is required")
    endif()
  endforeach()
  if(A_IMPL)
    set(exe rt-${A_MODEL}-${A_IMPL}-${A_PRECISION})
    set(RT_IMPL ${A_IMPL})
  else()
    set(exe rt-${A_MODEL}-${A_PRECISION})
    set(RT_IMPL none)
  endif()
  if(A_EXE)
    set(exe ${A_EXE})
  endif()
  if(NOT A_CORE)
    set(A_CORE rt_core)
  endif()
  string(MAKE_C_IDENTIFIER "m${exe}" RT_ID)
  set(RT_MODEL ${A_MODEL})
  set(RT_PRECISION ${A_PRECISION})
  set(RT_TYPE ${A_TYPE})
  set(RT_HEADER ${A_HEADER})
  set(gen ${CMAKE_BINARY_DIR}/raytracer/generated)
  # A listed configuration's entry also holds its viewer engine (rtview).
  set(RT_VIEWER_INCLUDE "")
  set(RT_VIEWER_FACTORY "")
  if(NOT A_UNLISTED)
    set(RT_VIEWER_INCLUDE "#include \"viewer/model_render_of.hpp\"\n")
    set(RT_VIEWER_FACTORY "
namespace rt::viewer {
std::unique_ptr<ModelRender> make_${RT_ID}(std::shared_ptr<const LoadedScene> scene, RenderSettings s) {
  return std::make_unique<ModelRenderOf<${A_TYPE}>>(std::move(scene), s, \"${exe}\");
}
}  // namespace rt::viewer
")
  endif()
  configure_file(${RT_SOURCE_DIR}/app/model_entry.cpp.in ${gen}/${RT_ID}_entry.cpp @ONLY)
  configure_file(${RT_SOURCE_DIR}/app/model_main.cpp.in ${gen}/${RT_ID}_main.cpp @ONLY)
  add_library(rtm_${RT_ID} STATIC ${gen}/${RT_ID}_entry.cpp)
  target_link_libraries(rtm_${RT_ID} PUBLIC ${A_CORE} ${A_LIBRARIES})
  target_compile_options(rtm_${RT_ID} PRIVATE ${RT_MODELS_COMPILE_OPTIONS})
  add_executable(${exe} ${gen}/${RT_ID}_main.cpp)
  target_link_libraries(${exe} PRIVATE rtm_${RT_ID})
  add_dependencies(${exe} rt_textures)
  if(A_UNLISTED)
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY RT_MODEL_IDS ${RT_ID})
  # For the drivers in bench/ (read back with rt_model_configs below).
  set_property(GLOBAL APPEND PROPERTY RT_MODEL_CONFIGS "${exe}|${A_TYPE}|${A_HEADER}|${A_MODEL}|${RT_IMPL}|${A_PRECISION}")
  set_property(GLOBAL APPEND PROPERTY RT_MODEL_LIBRARIES ${A_LIBRARIES})
  set_property(GLOBAL APPEND PROPERTY RT_MODEL_ENTRIES "{\"${A_MODEL}\", \"${RT_IMPL}\", \"${A_PRECISION}\", &${RT_ID}_run}")
endfunction()

# rt_model_configs(CONFIGS LIBRARIES): every configuration rt_add_model
# registered, and the libraries they need. rt_config_fields(config) sets, in the
# caller's scope, rt_exe, rt_type, rt_header, rt_model, rt_impl ("none" for the
# LA models), rt_precision and rt_id (rt_exe as a C identifier) from one of them.
macro(rt_model_configs configs libraries)
  get_property(${configs} GLOBAL PROPERTY RT_MODEL_CONFIGS)
  get_property(${libraries} GLOBAL PROPERTY RT_MODEL_LIBRARIES)
  list(REMOVE_DUPLICATES ${libraries})
endmacro()
macro(rt_config_fields config)
  string(REPLACE "|" ";" rt_parts "${config}")
  list(GET rt_parts 0 rt_exe)
  list(GET rt_parts 1 rt_type)
  list(GET rt_parts 2 rt_header)
  list(GET rt_parts 3 rt_model)
  list(GET rt_parts 4 rt_impl)
  list(GET rt_parts 5 rt_precision)
  string(MAKE_C_IDENTIFIER "${rt_exe}" rt_id)
endmacro()

# The models: each line of raytracer/models/CMakeLists.txt is one configuration.
add_subdirectory(models)

# raytrace: every configuration built above, chosen by --model/--impl/--precision.
get_property(rt_ids GLOBAL PROPERTY RT_MODEL_IDS)
get_property(rt_entries GLOBAL PROPERTY RT_MODEL_ENTRIES)
set(rt_decls "")
foreach(id IN LISTS rt_ids)
  string(APPEND rt_decls "int ${id}_run(const Options& o);\n")
endforeach()
list(JOIN rt_entries ",\n    " rt_entry_list)
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/raytracer/generated/raytrace_main.cpp CONTENT
"// Generated by raytracer/CMakeLists.txt: raytrace with every built model.
#include \"app/options.hpp\"

namespace rt::app {
${rt_decls}}  // namespace rt::app

int main(int argc, char** argv) {
  using namespace rt::app;
  static const ModelEntry entries[] = {
    ${rt_entry_list}};
  return main_with(argc, argv, entries);
}
" @ONLY)
add_executable(raytrace ${CMAKE_BINARY_DIR}/raytracer/generated/raytrace_main.cpp)
foreach(id IN LISTS rt_ids)
  target_link_libraries(raytrace PRIVATE rtm_${id})
endforeach()
add_dependencies(raytrace rt_textures)

# Tools beside the ray tracer (imgdiff).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
