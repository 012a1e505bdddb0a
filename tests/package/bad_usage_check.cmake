# gaigen_add_algebra and find_package(gaigen) on bad input: every case fails
# with its message (configure time, or build time for a bad spec).
#   cmake -DBUILD_DIR=<this build> -DSOURCE=<tests/package/bad> -DWORK=<scratch dir>
#         -DGENERATOR=<cmake generator> -DCXX=<compiler> -P bad_usage_check.cmake
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/empty")
set(prefix "${WORK}/prefix")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}" RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} failed")
endif()
set(spec "${WORK}/bad.gaspec")
file(WRITE "${spec}" "algebra bad\nbasis e1 e2\nmetric e1.e1 = 1\ntype vector = e1 e3\n")

# expect(NAME PREFIX MATCH): configures (and for bad_spec builds) CASE NAME and
# checks that it fails with MATCH in its output.
function(expect name prefix match)
  set(build "${WORK}/${name}")
  execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE}" -B "${build}" -G "${GENERATOR}" -DCMAKE_CXX_COMPILER=${CXX}
                          "-DCMAKE_PREFIX_PATH=${prefix}" -DCASE=${name} "-DSPEC=${spec}"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0 AND name STREQUAL "bad_spec")
    execute_process(COMMAND ${CMAKE_COMMAND} --build "${build}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  endif()
  if(rc EQUAL 0)
    message(FATAL_ERROR "case ${name} succeeded, expected a failure matching '${match}'")
  endif()
  string(REGEX REPLACE "[ \t\n]+" " " all "${out}${err}")  # CMake wraps its messages
  if(NOT all MATCHES "${match}")
    message(FATAL_ERROR "case ${name}: output does not match '${match}':\n${out}${err}")
  endif()
  message(STATUS "${name}: failed as expected")
endfunction()

expect(no_package "${WORK}/empty" "Could not find a package configuration file provided by \"gaigen\"")
expect(too_new "${prefix}" "gaigen.*version: 1\\.0\\.0")
expect(missing_spec "${prefix}" "gaigen_add_algebra\\(bad\\): [^ ]*/nowhere\\.gaspec: no such spec file")
expect(unknown_option "${prefix}" "gaigen_add_algebra: unknown argument\\(s\\) 'FLAVOUR vanilla'")
expect(no_target "${prefix}" "gaigen_add_algebra: TARGET NAME is required")
expect(bad_float "${prefix}" "gaigen_add_algebra\\(bad\\): FLOATS 'half': expected double or float")
expect(only_used_alone "${prefix}" "gaigen_add_algebra\\(bad\\): ONLY_USED needs PROFILE files")
expect(bad_spec "${prefix}" "bad\\.gaspec:4:[0-9]+: unknown basis name .e3.")
