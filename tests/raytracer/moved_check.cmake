# A scene moved far from the origin renders the image of the scene at the
# origin, in every configuration (raytrace --list-configs, each one's
# executable rt-NAME beside raytrace):
#   -DBIN=<dir> -DIMGDIFF=... -DORIGIN=a.scene -DMOVED=b.scene -DSIZE=WxH -DOUT=<dir>
# Each configuration's image of MOVED against its own image of ORIGIN: double
# none of the pixels over 2/255; float at most FLOAT_PERCENT of them (the
# stability sweeps' onset, docs/results/stability.md).
set(FLOAT_PERCENT 0.1)
file(REMOVE_RECURSE "${OUT}")
file(MAKE_DIRECTORY "${OUT}")
execute_process(COMMAND ${BIN}/raytrace --list-configs RESULT_VARIABLE rc OUTPUT_VARIABLE names ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR names STREQUAL "")
  message(FATAL_ERROR "${BIN}/raytrace --list-configs: exit ${rc}\n${err}")
endif()
string(STRIP "${names}" names)
string(REPLACE "\n" ";" names "${names}")
list(TRANSFORM names PREPEND "rt-" OUTPUT_VARIABLE exes)
set(report "")
set(failed "")
foreach(exe IN LISTS exes)
  foreach(which IN ITEMS ORIGIN MOVED)
    execute_process(COMMAND ${BIN}/${exe} --scene ${${which}} --out ${OUT}/${exe}-${which}.png --size ${SIZE} --quiet --threads 1
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${exe} --scene ${${which}}: exit ${rc}\n${out}${err}")
    endif()
  endforeach()
  execute_process(COMMAND ${IMGDIFF} ${OUT}/${exe}-ORIGIN.png ${OUT}/${exe}-MOVED.png
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT out MATCHES "pixels_over_2_of_255 +([0-9]+) \\(([0-9.]+)%\\)")
    message(FATAL_ERROR "imgdiff: exit ${rc}\n${out}${err}")
  endif()
  set(over ${CMAKE_MATCH_1})
  set(percent ${CMAKE_MATCH_2})
  string(APPEND report "${exe}: ${over} pixels over 2/255 (${percent}%)\n")
  if(exe MATCHES "-double$" AND NOT over EQUAL 0)
    list(APPEND failed ${exe})
  elseif(exe MATCHES "-float$" AND percent GREATER FLOAT_PERCENT)
    list(APPEND failed ${exe})
  endif()
endforeach()
message("${report}")
if(failed)
  message(FATAL_ERROR "${MOVED}: not the image at the origin in ${failed}")
endif()
