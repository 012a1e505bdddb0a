add_subdirectory(gaigen)
add_subdirectory(assets)
add_subdirectory(raytracer)
add_subdirectory(models)
add_subdirectory(embree)
add_subdirectory(docs)
add_subdirectory(accuracy)
add_subdirectory(pgo)

# The fuzz harnesses (tests/fuzz), only in a clang build for fuzzing.
option(FIVE_MODELS_FUZZ "Build the libFuzzer harnesses (clang, see scripts/fuzz.sh)" OFF)
if(FIVE_MODELS_FUZZ)
  add_subdirectory(fuzz)
endif()
