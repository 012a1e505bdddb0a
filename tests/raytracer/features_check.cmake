# The ray tracer's features (core/features.hpp), one check per call:
#   -DEXE=... -DSCENE=... -DEXPECTED=a,b -DOUT=<dir>   EXE --print-features SCENE prints "a;b"
#   -DEXE=<reduced> -DFULL=<full build> -DIMGDIFF=... -DSCENE=... -DOUT=<dir>
#                          both render SCENE (small), the images differ in no pixel by over 2/255
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
if(DEFINED EXPECTED)
  execute_process(COMMAND ${EXE} --print-features ${SCENE} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(STRIP "${out}" out)
  string(REPLACE "," ";" EXPECTED "${EXPECTED}")
  if(NOT rc EQUAL 0 OR NOT out STREQUAL "${EXPECTED}")
    message(FATAL_ERROR "--print-features ${SCENE}: exit ${rc}, printed '${out}', expected '${EXPECTED}'\n${err}")
  endif()
  return()
endif()
foreach(build IN ITEMS FULL EXE)
  execute_process(COMMAND ${${build}} --scene ${SCENE} --out ${OUT}/${build}.png --size 160x120 --quiet
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${${build}}: exit ${rc}\n${out}${err}")
  endif()
endforeach()
execute_process(COMMAND ${IMGDIFF} ${OUT}/FULL.png ${OUT}/EXE.png RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "pixels_over_2_of_255 +0 ")
  message(FATAL_ERROR "the reduced build's image differs from the full build's:\n${out}${err}")
endif()
