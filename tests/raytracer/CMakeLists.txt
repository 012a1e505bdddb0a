# Tests: raytracer (core, 3D LA model, scene format, command line).
add_executable(raytracer_tests test_la3d.cpp test_bsp.cpp test_parser.cpp test_render.cpp test_workers.cpp)
rt_config_libraries(rt_libraries 3dla)  # the renders' World and Renderer, compiled once
target_link_libraries(raytracer_tests PRIVATE rt_core ${rt_libraries} GTest::gtest_main)
get_target_property(rt_scene_data rt_assets RT_SCENE_DATA_DIR)
target_compile_definitions(raytracer_tests PRIVATE
  RT_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  RT_SCENE_DATA_DIR="${rt_scene_data}")
add_dependencies(raytracer_tests rt_textures)
gtest_discover_tests(raytracer_tests DISCOVERY_TIMEOUT 30 PROPERTIES LABELS raytracer)

# The command line on good input: exit codes, statistics (bad input: the table below).
set(rt_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(rt_out ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${rt_out})
function(rt_cli_test name rc match)
  set(out ${rt_out}/${name}.png)
  list(TRANSFORM ARGN REPLACE "@OUT@" "${out}")
  list(TRANSFORM ARGN REPLACE "@DATA@" "${rt_data}")
  list(GET ARGN 0 exe)
  list(REMOVE_AT ARGN 0)
  list(JOIN ARGN "|" args)
  set(json_arg "")
  if(name STREQUAL "ok_stats_json")
    set(json_arg -DJSON=${rt_out}/ok.json)
  endif()
  add_test(NAME raytrace_cli.${name}
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${exe}> "-DARGS=${args}" -DRC=${rc} "-DMATCH=${match}"
            -DOUT=${out} ${json_arg} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
  set_tests_properties(raytrace_cli.${name} PROPERTIES LABELS raytracer)
endfunction()
set(small --scene @DATA@/small.scene --out @OUT@ --quiet)
rt_cli_test(ok_stats_json 0 "triangles +[0-9]+" raytrace ${small} --model 3dla --stats-json ${rt_out}/ok.json --prepass)
rt_cli_test(ok_single_model 0 "model +3dla +impl none +precision float" rt-3dla-float ${small} --precision float)
# A model on a generated algebra (the registry's last): its implementations.
get_property(rt_models GLOBAL PROPERTY RT_MODELS)
foreach(m IN LISTS rt_models)
  rt_model_get(a ${m} ALGEBRA)
  if(a)
    set(rt_ga ${m})
  endif()
endforeach()
rt_cli_test(single_model_defaults 0 "model +${rt_ga} +impl generic +precision float" rt-${rt_ga}-generic-float ${small})
rt_cli_test(ok_ga_model_generic 0 "model +${rt_ga} +impl generic +precision double" raytrace ${small} --model ${rt_ga}
            --impl generic)

# A per-scene build in miniature (docs/raytracer.md, "Per-scene builds"): the
# core with the features of scenes/spheres.scene and one model on it, built in
# this tree (a second core library and one 3dla configuration, no second tree).
set(rt_spheres_features sphere specular reflection)
rt_core_library(rt_core_spheres "${rt_spheres_features}")
rt_add_model(MODEL 3dla PRECISION double TYPE rt::LA3D<double> HEADER models/la3d.hpp
             CORE rt_core_spheres EXE rt-3dla-double-spheres UNLISTED)
# The features derived from a scene, and the reduced build's image against the full one's.
function(rt_features_test name)
  add_test(NAME raytrace_features.${name}
           COMMAND ${CMAKE_COMMAND} ${ARGN} -DOUT=${rt_out}/features_${name} -P ${CMAKE_CURRENT_SOURCE_DIR}/features_check.cmake)
  set_tests_properties(raytrace_features.${name} PROPERTIES LABELS raytracer)
endfunction()
list(JOIN rt_spheres_features "," rt_spheres_expected)  # "," for ";" (features_check.cmake)
rt_features_test(print_spheres -DEXE=$<TARGET_FILE:raytrace> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/spheres.scene
                 -DEXPECTED=${rt_spheres_expected})
rt_features_test(print_paper -DEXE=$<TARGET_FILE:rt-3dla-double-spheres> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/paper.scene
                 -DEXPECTED=box,sphere,lathe,teapot,specular,reflection,refraction,texture,bump)
rt_features_test(reduced_same_image -DEXE=$<TARGET_FILE:rt-3dla-double-spheres> -DFULL=$<TARGET_FILE:rt-3dla-double>
                 -DIMGDIFF=$<TARGET_FILE:imgdiff> -DSCENE=${PROJECT_SOURCE_DIR}/scenes/spheres.scene)

# Every bad input, one row each: bad_inputs.table, run by test_bad_inputs.cpp.
add_executable(raytracer_bad_inputs test_bad_inputs.cpp)
target_link_libraries(raytracer_bad_inputs PRIVATE rt_config GTest::gtest_main PNG::PNG)
target_compile_features(raytracer_bad_inputs PRIVATE cxx_std_20)
target_compile_definitions(raytracer_bad_inputs PRIVATE
  RT_BAD_INPUT_TABLE="${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs.table"
  RT_TEST_DATA_DIR="${rt_data}"
  RT_BIN_DIR="$<TARGET_FILE_DIR:raytrace>")
# Every executable a row of the table runs.
get_property(rt_config_ids GLOBAL PROPERTY RT_MODEL_IDS)
set(rt_config_exes "")
foreach(id IN LISTS rt_config_ids)
  get_property(name GLOBAL PROPERTY RT_CONFIG_${id}_NAME)
  list(APPEND rt_config_exes rt-${name})
endforeach()
add_dependencies(raytracer_bad_inputs raytrace rt-3dla-double-spheres ${rt_config_exes} rt_textures)
gtest_discover_tests(raytracer_bad_inputs TEST_PREFIX "raytrace_bad_input." DISCOVERY_TIMEOUT 30
                     PROPERTIES LABELS raytracer TIMEOUT 120)

# Scenes in real-world coordinates (scenes/paper-*.scene): each renders the
# paper scene's image at the origin in every configuration (moved_check.cmake).
foreach(moved IN ITEMS utm ecef 5e9)
  add_test(NAME raytrace_moved.paper_${moved}
           COMMAND ${CMAKE_COMMAND} -DBIN=$<TARGET_FILE_DIR:raytrace> -DIMGDIFF=$<TARGET_FILE:imgdiff>
                   -DORIGIN=${PROJECT_SOURCE_DIR}/scenes/paper.scene -DMOVED=${PROJECT_SOURCE_DIR}/scenes/paper-${moved}.scene
                   -DSIZE=64x48 -DOUT=${rt_out}/moved_${moved} -P ${CMAKE_CURRENT_SOURCE_DIR}/moved_check.cmake)
  set_tests_properties(raytrace_moved.paper_${moved} PROPERTIES LABELS raytracer)
endforeach()

# Files nobody here wrote (ctest -L assimp_models, configured with
# -DRT_ASSIMP_MODELS=sample or all, when assimp-testmodels is installed): mesh
# files of that package, framed in a scene; each renders the same image in
# every double configuration or is refused with the same located message in
# all (assimp_models_check.cpp). sample: the smallest file of each format, in
# the double configurations and 3dla float (about a minute); all: every file
# in every configuration (hours). Off by default: the IFC house differs by one
# pixel in one generic double configuration (docs/results/assimp-testmodels.md).
set(rt_assimp_models /usr/share/assimp/models)
set(RT_ASSIMP_MODELS off CACHE STRING "assimp-testmodels files for ctest -L assimp_models: off, sample or all")
add_executable(assimp_models_check assimp_models_check.cpp)
target_link_libraries(assimp_models_check PRIVATE rt_assets assimp::assimp)
if(EXISTS ${rt_assimp_models} AND RT_ASSIMP_MODELS MATCHES "^(sample|all)$")
  set(rt_assimp_configs ".*-double|3dla-float")
  if(RT_ASSIMP_MODELS STREQUAL "all")
    set(rt_assimp_configs ".*")
  endif()
  add_test(NAME raytrace_assimp_models
           COMMAND assimp_models_check $<TARGET_FILE_DIR:raytrace> $<TARGET_FILE:imgdiff> ${rt_assimp_models}
                   ${rt_out}/assimp_models 24x18 ${RT_ASSIMP_MODELS} ${rt_assimp_configs})
  set_tests_properties(raytrace_assimp_models PROPERTIES LABELS assimp_models TIMEOUT 36000)
endif()
