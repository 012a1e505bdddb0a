# Runs one command line and checks its exit status and output:
#   cmake -DEXE=... -DARGS="a|b|c" -DRC=<expected exit status> -DMATCH=<regex on stdout+stderr> -P cli_check.cmake
string(REPLACE "|" ";" ARGS "${ARGS}")
execute_process(COMMAND ${EXE} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL RC)
  message(FATAL_ERROR "exit status ${rc}, expected ${RC}\n--- output:\n${out}${err}")
endif()
if(NOT "${out}${err}" MATCHES "${MATCH}")
  message(FATAL_ERROR "output does not match '${MATCH}'\n--- output:\n${out}${err}")
endif()
