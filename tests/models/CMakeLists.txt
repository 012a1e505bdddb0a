# Tests of the four models against 3D LA: one folder per model.
foreach(model ga3d la4d ga4d ga5d)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${model}/CMakeLists.txt)
    add_subdirectory(${model})
    target_compile_options(${model}_tests PRIVATE ${RT_MODELS_COMPILE_OPTIONS})
  endif()
endforeach()
