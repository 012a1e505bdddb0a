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
# format, loading), built with FEATURES (all, none or a list), and NAME_app:
# the command line of the programs on it. The features' compile definition is
# PUBLIC, so that the models linking it instantiate the core with the same
# features.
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
  add_library(${name} STATIC ${src}/core/scene_parser.cpp ${src}/core/scene_load.cpp ${src}/core/scene_frame.cpp
              ${src}/core/bsp_build.cpp ${src}/core/features.cpp ${src}/core/workers.cpp)
  target_include_directories(${name} PUBLIC ${src})
  target_link_libraries(${name} PUBLIC rt_assets Threads::Threads nlohmann_json::nlohmann_json)
  list(JOIN RT_ALL_FEATURES "," known)
  target_compile_definitions(${name} PRIVATE RT_TEXTURE_DIR="${texture_dir}" RT_FEATURES_KNOWN="${known}")
  if(NOT features STREQUAL "all")
    list(JOIN features "," built)
    target_compile_definitions(${name} PUBLIC RT_FEATURES_BUILT="${built}")
  endif()
  target_compile_features(${name} PUBLIC cxx_std_20)
  add_library(${name}_app STATIC ${src}/app/options.cpp)
  target_link_libraries(${name}_app PUBLIC ${name} rt_config PRIVATE five_models_command)
  target_compile_definitions(${name}_app PRIVATE GAIGEN_PROFILED=$<BOOL:${GAIGEN_PROFILE}>)
endfunction()
rt_core_library(rt_core "${RT_FEATURES}")
if(NOT RT_FEATURES STREQUAL "all")
  message(STATUS "Ray tracer features: ${RT_FEATURES} (a per-scene build: tests/ is left out)")
endif()

# Extra compile options of each configuration's instantiation (its rtm_
# library) and of the model tests (tests/models): empty, the build type's;
# scripts/sanitize.sh: -O0, where these hold most of the sanitized build's
# compile time (one model's render test 10 s against 89 s at -O1).
set(RT_MODELS_COMPILE_OPTIONS "" CACHE STRING "Extra compile options of the configurations' instantiations and the model tests")

# rt_add_model(MODEL <name> [IMPL <impl>] PRECISION double|float TYPE <C++ type>
#              HEADER <header> [LIBRARIES <targets>...]
#              [CORE <core library> EXE <executable> UNLISTED])
# Adds one configuration of the ray tracer: a static library rtm_<id> with the
# instantiation run_model<TYPE>, the executable rt-<model>[-<impl>]-<precision>
# that contains only it, and an entry in `raytrace`'s registry. IMPL is
# "specialized" or "generic" for a model on a generated algebra, omitted for the others.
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
  rt_config_name(RT_NAME ${A_MODEL} "${A_IMPL}" ${A_PRECISION})
  set(exe rt-${RT_NAME})
  if(A_IMPL)
    set(RT_IMPL_EXPR rt::Impl::${A_IMPL})
  else()
    set(RT_IMPL_EXPR std::nullopt)
  endif()
  if(A_PRECISION STREQUAL "double")
    set(RT_PRECISION_EXPR rt::Precision::f64)
  else()
    set(RT_PRECISION_EXPR rt::Precision::f32)
  endif()
  if(A_EXE)
    set(exe ${A_EXE})
  endif()
  if(NOT A_CORE)
    set(A_CORE rt_core)
  endif()
  string(MAKE_C_IDENTIFIER "m${exe}" RT_ID)
  set(RT_MODEL ${A_MODEL})
  set(RT_TYPE ${A_TYPE})
  set(RT_HEADER ${A_HEADER})
  string(REPLACE "-" " " RT_LABEL "${RT_NAME}")
  set(gen ${CMAKE_BINARY_DIR}/raytracer/generated)
  configure_file(${RT_SOURCE_DIR}/app/model_entry.cpp.in ${gen}/${RT_ID}_entry.cpp @ONLY)
  configure_file(${RT_SOURCE_DIR}/app/model_main.cpp.in ${gen}/${RT_ID}_main.cpp @ONLY)
  set(sources ${gen}/${RT_ID}_entry.cpp)
  if(NOT A_UNLISTED)
    # A listed configuration's library also holds its viewer engine (rtview).
    configure_file(${RT_SOURCE_DIR}/app/viewer_entry.cpp.in ${gen}/${RT_ID}_viewer.cpp @ONLY)
    list(APPEND sources ${gen}/${RT_ID}_viewer.cpp)
  endif()
  add_library(rtm_${RT_ID} STATIC ${sources})
  target_link_libraries(rtm_${RT_ID} PUBLIC ${A_CORE}_app ${A_LIBRARIES})
  target_compile_options(rtm_${RT_ID} PRIVATE ${RT_MODELS_COMPILE_OPTIONS})
  add_executable(${exe} ${gen}/${RT_ID}_main.cpp)
  target_link_libraries(${exe} PRIVATE rtm_${RT_ID})
  add_dependencies(${exe} rt_textures)
  if(A_UNLISTED)
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY RT_MODEL_IDS ${RT_ID})
  set_property(GLOBAL APPEND PROPERTY RT_MODEL_LIBRARIES ${A_LIBRARIES})
  foreach(field MODEL TYPE HEADER IMPL_EXPR PRECISION_EXPR NAME LABEL)
    set_property(GLOBAL PROPERTY RT_CONFIG_${RT_ID}_${field} "${RT_${field}}")
  endforeach()
endfunction()

# rt_config_sources(VAR TEMPLATE): TEMPLATE, a C++ file in which @RT_ID@ (the
# configuration's C identifier), @RT_TYPE@, @RT_HEADER@, @RT_MODEL@,
# @RT_IMPL_EXPR@, @RT_PRECISION_EXPR@ (its rt::Config's fields), @RT_NAME@
# ("MODEL-specialized-double") and @RT_LABEL@ (the same with spaces) stand for
# one configuration, configured once per configuration into the
# caller's binary directory; VAR gets the files. A table over every
# configuration includes rt_configs.inc instead (see app/config.cpp).
function(rt_config_sources var template)
  get_property(ids GLOBAL PROPERTY RT_MODEL_IDS)
  get_filename_component(stem ${template} NAME_WE)
  set(out "")
  foreach(RT_ID IN LISTS ids)
    foreach(field MODEL TYPE HEADER IMPL_EXPR PRECISION_EXPR NAME LABEL)
      get_property(RT_${field} GLOBAL PROPERTY RT_CONFIG_${RT_ID}_${field})
    endforeach()
    configure_file(${template} ${CMAKE_CURRENT_BINARY_DIR}/generated/${stem}_${RT_ID}.cpp @ONLY)
    list(APPEND out ${CMAKE_CURRENT_BINARY_DIR}/generated/${stem}_${RT_ID}.cpp)
  endforeach()
  set(${var} ${out} PARENT_SCOPE)
endfunction()

# rt_config_libraries(VAR [MODELS...]): the libraries of every listed
# configuration (of MODELS only, if given): rtm_<id>, which holds the one
# compiled World and Renderer of the configuration and links its generated
# algebra. A file that includes instances/MODEL.hpp and links these does not
# compile the model's World and Renderer again.
function(rt_config_libraries var)
  get_property(ids GLOBAL PROPERTY RT_MODEL_IDS)
  set(libraries "")
  foreach(id IN LISTS ids)
    get_property(model GLOBAL PROPERTY RT_CONFIG_${id}_MODEL)
    if(ARGN AND NOT model IN_LIST ARGN)
      continue()
    endif()
    list(APPEND libraries rtm_${id})
  endforeach()
  set(${var} ${libraries} PARENT_SCOPE)
endfunction()

# The models' configurations (models/CMakeLists.txt, from the registry).
add_subdirectory(models)

# The registry as C++ data (app/config.cpp): rt_models.inc has one
# RT_MODEL(name, header, type, algebra, paper_row, baseline) per model,
# rt_configs.inc one RT_CONFIG(id, model, impl, precision) per configuration.
set(rt_gen ${CMAKE_BINARY_DIR}/raytracer/generated)
get_property(rt_models GLOBAL PROPERTY RT_MODELS)
set(rt_models_inc "")
foreach(model IN LISTS rt_models)
  foreach(field HEADER TYPE ALGEBRA PAPER BASELINE)
    rt_model_get(${field} ${model} ${field})
  endforeach()
  if(BASELINE)
    set(BASELINE true)
  else()
    set(BASELINE false)
  endif()
  string(APPEND rt_models_inc "RT_MODEL(\"${model}\", \"${HEADER}\", \"${TYPE}\", \"${ALGEBRA}\", \"${PAPER}\", ${BASELINE})\n")
endforeach()
get_property(rt_ids GLOBAL PROPERTY RT_MODEL_IDS)
set(rt_configs_inc "")
foreach(id IN LISTS rt_ids)
  foreach(field MODEL IMPL_EXPR PRECISION_EXPR)
    get_property(${field} GLOBAL PROPERTY RT_CONFIG_${id}_${field})
  endforeach()
  string(APPEND rt_configs_inc "RT_CONFIG(${id}, \"${MODEL}\", ${IMPL_EXPR}, ${PRECISION_EXPR})\n")
endforeach()
# instances/MODEL.hpp, one per model: its listed configurations' World and
# Renderer declared as compiled elsewhere (explicit instantiation
# declarations); each is compiled once, in its rtm_ library (app/model_entry.cpp.in).
foreach(model IN LISTS rt_models)
  rt_model_get(header ${model} HEADER)
  set(decls "")
  foreach(id IN LISTS rt_ids)
    get_property(m GLOBAL PROPERTY RT_CONFIG_${id}_MODEL)
    get_property(type GLOBAL PROPERTY RT_CONFIG_${id}_TYPE)
    if(m STREQUAL model)
      string(APPEND decls "extern template struct rt::World<${type}>;\nextern template class rt::Renderer<${type}>;\n")
    endif()
  endforeach()
  file(CONFIGURE OUTPUT ${rt_gen}/instances/${model}.hpp CONTENT
       "#pragma once\n// Generated by raytracer/CMakeLists.txt: the World and Renderer of each listed\n// configuration of ${model}, compiled once in its rtm_ library (rt_config_libraries).\n#include \"${header}\"\n#include \"core/render.hpp\"\n\n${decls}" @ONLY)
endforeach()
file(CONFIGURE OUTPUT ${rt_gen}/rt_models.inc CONTENT "${rt_models_inc}" @ONLY)
file(CONFIGURE OUTPUT ${rt_gen}/rt_configs.inc CONTENT "${rt_configs_inc}" @ONLY)
add_library(rt_config STATIC app/config.cpp)
target_include_directories(rt_config PUBLIC ${RT_SOURCE_DIR} ${rt_gen})
target_compile_features(rt_config PUBLIC cxx_std_20)

# raytrace: every configuration, chosen by --model/--impl/--precision.
add_executable(raytrace app/raytrace_main.cpp)
foreach(id IN LISTS rt_ids)
  target_link_libraries(raytrace PRIVATE rtm_${id})
endforeach()
add_dependencies(raytrace rt_textures)

# Tools beside the ray tracer (imgdiff).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tools/CMakeLists.txt)
  add_subdirectory(tools)
endif()
