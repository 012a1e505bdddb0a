# stability: where each model breaks under translation and scale, and its
# stiff cases (docs/results/stability.md). On the accuracy tool's
# configurations and long double reference.
# Cases 2-8: one file each (cases/), their shared part (case_support.cpp)
# and their list (cases.cpp).
add_library(rt_stability STATIC scene_transform.cpp sweep.cpp stability_report.cpp cases.cpp case_support.cpp
  cases/grazing_rays.cpp cases/shared_edges.cpp cases/degenerate_triangles.cpp cases/spheres.cpp
  cases/refraction.cpp cases/motion_chains.cpp cases/deep_recursion.cpp)
target_include_directories(rt_stability PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rt_stability PUBLIC rt_accuracy)

add_executable(stability main.cpp)
target_link_libraries(stability PRIVATE rt_stability five_models_command)
target_compile_definitions(stability PRIVATE RT_GNUPLOT="${GNUPLOT_EXECUTABLE}" RT_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
add_dependencies(stability rt_textures)
