# Every model's tests against 3D LA: one folder per model of the registry
# (tests/models/STEM/, whose CMakeLists.txt adds the target STEM_tests); the
# registry refuses a model without one. The baseline is tested in
# tests/raytracer.
get_property(models GLOBAL PROPERTY RT_MODELS)
foreach(model IN LISTS models)
  rt_model_get(baseline ${model} BASELINE)
  rt_model_get(stem ${model} STEM)
  if(NOT baseline)
    add_subdirectory(${stem})
    target_compile_options(${stem}_tests PRIVATE ${RT_MODELS_COMPILE_OPTIONS})
  endif()
endforeach()
