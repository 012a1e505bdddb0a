# rtview: the interactive viewer (docs/viewer.md).
# rtview_engines: the table of every configuration (engines.cpp, over
# rt_configs.inc); each configuration's make_<id>, which instantiates
# ModelRenderOf<TYPE>, is in its rtm_<id> library, beside run_model<TYPE>
# (raytracer/app/viewer_entry.cpp.in), so that it compiles once.
get_property(rtv_ids GLOBAL PROPERTY RT_MODEL_IDS)
list(TRANSFORM rtv_ids PREPEND rtm_ OUTPUT_VARIABLE rtv_models)
add_library(rtview_engines STATIC engines.cpp)
target_link_libraries(rtview_engines PUBLIC rt_core rt_config ${rtv_models})

# The viewer's logic, without FLTK (tested by tests/viewer).
add_library(rtview_session STATIC session.cpp ray_path.cpp)
target_link_libraries(rtview_session PUBLIC rtview_engines rt_image_compare)

# The window (FLTK) and the program.
add_library(rtview_window STATIC window.cpp)
target_link_libraries(rtview_window PUBLIC rtview_session five_models_fltk)
add_executable(rtview main.cpp)
target_link_libraries(rtview PRIVATE rtview_window five_models_command)
add_dependencies(rtview rt_textures)
