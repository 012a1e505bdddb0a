# Compiler defects that give silent wrong values, probed at configure time
# with the build type's own optimization flags.
#
# GCC 12.2's SLP vectorizer can drop a double's rounding to float when it
# packs two double(float(x)) values into one vector (seen first as a float
# model's point off by a fraction of a float ulp). tests/compiler/
# float_round_trip.cpp reproduces it; where it fails, every target is built
# with -fno-tree-slp-vectorize (measured on the paper scene: full-render
# times within 2% of the vectorized build for 3dla and the specialized
# models, the 4D and 5D GA generic ones 5% and about 15% slower). CTest runs the
# probe again as a test, with the build's flags.
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
separate_arguments(probe_flags UNIX_COMMAND "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}")
function(float_round_trip_holds result)
  try_run(run_status compiled ${CMAKE_BINARY_DIR}/compiler_checks ${CMAKE_SOURCE_DIR}/tests/compiler/float_round_trip.cpp
          COMPILE_DEFINITIONS ${probe_flags} ${ARGN} CXX_STANDARD 20 COMPILE_OUTPUT_VARIABLE log)
  if(NOT compiled)
    message(FATAL_ERROR "tests/compiler/float_round_trip.cpp did not compile:\n${log}")
  endif()
  if(run_status EQUAL 0)
    set(${result} ON PARENT_SCOPE)
  else()
    set(${result} OFF PARENT_SCOPE)
  endif()
endfunction()
float_round_trip_holds(holds)
if(NOT holds)
  float_round_trip_holds(holds_without_slp -fno-tree-slp-vectorize)
  if(NOT holds_without_slp)
    message(FATAL_ERROR "${CMAKE_CXX_COMPILER} ${CMAKE_CXX_COMPILER_VERSION} rounds double(float(x)) wrongly with "
                        "'${probe_flags}', even with -fno-tree-slp-vectorize (tests/compiler/float_round_trip.cpp)")
  endif()
  message(STATUS "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}'s SLP vectorizer drops float roundings "
                 "(tests/compiler/float_round_trip.cpp): building with -fno-tree-slp-vectorize")
  add_compile_options(-fno-tree-slp-vectorize)
endif()
