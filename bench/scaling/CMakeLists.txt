# scaling: the cost curve of the first hit against triangles, pixels and
# threads, for the models and Embree 3 (docs/results/scaling.md).
add_executable(scaling scaling.cpp)
target_link_libraries(scaling PRIVATE rt_replays five_models_command)
target_compile_definitions(scaling PRIVATE RT_GNUPLOT="${GNUPLOT_EXECUTABLE}" RT_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
add_dependencies(scaling rt_textures)
