# The outside reference: Embree 3 (Debian's libembree-dev) against every model
# configuration's BSP traversal, on the rays of a recorded render
# (docs/results/embree.md).
find_package(embree 3 REQUIRED)

# Ray files, recording through the renderer's observer, Embree scenes, agreement.
add_library(rt_embree STATIC ray_file.cpp embree_scene.cpp compare.cpp traversal_stats.cpp)
target_include_directories(rt_embree PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rt_embree PUBLIC rt_core embree)

# record_rays: the rays of a render, from 3dla double.
add_executable(record_rays record_rays.cpp)
target_link_libraries(record_rays PRIVATE rt_embree five_models_command)
add_dependencies(record_rays rt_textures)

# embree_compare: one small generated source per configuration
# (replay_entry.cpp.in); configs.cpp lists them.
rt_config_sources(sources ${CMAKE_CURRENT_SOURCE_DIR}/replay_entry.cpp.in)
rt_config_libraries(rt_libraries)
# The replays, shared by embree_compare and bench/scaling.
add_library(rt_replays STATIC configs.cpp ${sources})
target_link_libraries(rt_replays PUBLIC rt_embree rt_config ${rt_libraries})
add_executable(embree_compare embree_compare.cpp)
target_link_libraries(embree_compare PRIVATE rt_replays five_models_command)
add_dependencies(embree_compare rt_textures)
