# Runs one command line of the ray tracer and checks it:
#   cmake -DEXE=... -DARGS="a|b|c" -DRC=<expected exit code> -DMATCH=<regex on stderr+stdout>
#         -DOUT=<output png> [-DJSON=<stats json to check>] -P cli_check.cmake
# On an expected failure (RC != 0) the output image must not exist afterwards
# (the failures themselves are rows of bad_inputs.table).
string(REPLACE "|" ";" ARGS "${ARGS}")
file(REMOVE "${OUT}" "${OUT}.tmp")
if(JSON)
  file(REMOVE "${JSON}")
endif()
execute_process(COMMAND ${EXE} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(NOT rc EQUAL RC)
  message(FATAL_ERROR "exit code ${rc}, expected ${RC}\n--- output:\n${all}")
endif()
if(NOT all MATCHES "${MATCH}")
  message(FATAL_ERROR "output does not match '${MATCH}'\n--- output:\n${all}")
endif()
if(NOT RC EQUAL 0 AND EXISTS "${OUT}")
  message(FATAL_ERROR "an output image was written on error: ${OUT}")
endif()
if(RC EQUAL 0 AND NOT EXISTS "${OUT}")
  message(FATAL_ERROR "no output image: ${OUT}")
endif()
if(JSON)
  file(READ "${JSON}" j)
  foreach(key model impl precision width height triangles rays seconds_bsp_build seconds_prepass seconds_render
              seconds_total peak_rss_bytes)
    string(JSON v ERROR_VARIABLE e GET "${j}" ${key})
    if(e)
      message(FATAL_ERROR "stats json lacks '${key}': ${e}\n${j}")
    endif()
  endforeach()
endif()
