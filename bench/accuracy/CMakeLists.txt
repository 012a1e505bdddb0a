# accuracy: every registered configuration's error against a long double 3dla
# reference, beside its full-render time (docs/results/accuracy.md).

# One small generated source per configuration (config_entry.cpp.in), so
# that the configurations compile in parallel; all_configs.cpp lists them.
rt_config_sources(sources ${CMAKE_CURRENT_SOURCE_DIR}/config_entry.cpp.in)
rt_config_libraries(rt_libraries)

# The measurement as a library (the tool and tests/accuracy link it).
add_library(rt_accuracy STATIC accuracy.cpp errors.cpp reference.cpp report.cpp all_configs.cpp ${sources})
target_include_directories(rt_accuracy PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rt_accuracy PUBLIC rt_core rt_config rt_image_compare nlohmann_json::nlohmann_json ${rt_libraries})

add_executable(accuracy main.cpp)
target_link_libraries(accuracy PRIVATE rt_accuracy five_models_command)
target_compile_definitions(accuracy PRIVATE RT_GNUPLOT="${GNUPLOT_EXECUTABLE}" RT_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
add_dependencies(accuracy rt_textures)
