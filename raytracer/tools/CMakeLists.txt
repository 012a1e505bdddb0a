# Image comparison: the library rt_image_compare (used by the model tests)
# and the command build/bin/imgdiff.
add_library(rt_image_compare STATIC image_compare.cpp)
target_include_directories(rt_image_compare PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rt_image_compare PUBLIC rt_assets)
target_compile_features(rt_image_compare PUBLIC cxx_std_20)

add_executable(imgdiff imgdiff.cpp)
target_link_libraries(imgdiff PRIVATE rt_image_compare five_models_command)
