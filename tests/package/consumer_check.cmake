# Builds examples/consumer as a user would, against an installed gaigen:
#   cmake -DMODE=install|deb -DBUILD_DIR=<this build> -DSOURCE=<examples/consumer>
#         -DWORK=<scratch dir> -DEXPECTED=<expected output> [-DEXPECTED_PROFILED=<file>]
#         -DGENERATOR=<cmake generator> -DCXX=<compiler> -DCPACK=<cpack> -P consumer_check.cmake
# install: cmake --install BUILD_DIR --prefix WORK/prefix, then the consumer,
#          then its profile loop (an instrumented run, a regeneration from its
#          profile, no fallback left).
# deb:     cpack -G DEB, dpkg-deb -x into WORK/root, then the consumer against WORK/root/usr.
# Either way the installed files are listed in WORK/files.txt.
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    list(JOIN ARGN " " cmd)
    message(FATAL_ERROR "failed (${rc}): ${cmd}\n${out}${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

if(MODE STREQUAL "install")
  set(prefix "${WORK}/prefix")
  run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
elseif(MODE STREQUAL "deb")
  run(${CPACK} -G DEB --config "${BUILD_DIR}/CPackConfig.cmake" -B "${WORK}/pkg")
  file(GLOB debs "${WORK}/pkg/gaigen_*.deb")
  list(LENGTH debs n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "cpack made ${n} gaigen_*.deb files in ${WORK}/pkg, expected 1")
  endif()
  run(dpkg-deb -f ${debs} Package Version Depends)
  foreach(want "Package: gaigen" "Version: 1.0.0" "libc6" "libstdc\\+\\+6" "cmake \\(>= 3.20\\)")
    if(NOT out MATCHES "${want}")
      message(FATAL_ERROR "the package's control fields lack '${want}':\n${out}")
    endif()
  endforeach()
  file(SIZE ${debs} size)
  message(STATUS "${debs}: ${size} bytes\n${out}")
  run(dpkg-deb -x ${debs} "${WORK}/root")
  set(prefix "${WORK}/root/usr")
else()
  message(FATAL_ERROR "MODE must be install or deb, got '${MODE}'")
endif()

# What was installed: the generator, its docs, the CMake package, nothing else.
file(GLOB_RECURSE files RELATIVE "${prefix}" "${prefix}/*")
list(SORT files)
list(JOIN files "\n" listing)
file(WRITE "${WORK}/files.txt" "${listing}\n")
message(STATUS "installed under ${prefix}:\n${listing}")
foreach(want "bin/gaigen" "gaigenConfig.cmake" "gaigenConfigVersion.cmake" "gaigenTargets.cmake"
             "GaigenAddAlgebra.cmake" "share/doc/gaigen/spec-format.md" "share/doc/gaigen/tutorial.md")
  if(NOT listing MATCHES "(^|\n)[^\n]*${want}(\n|$)")
    message(FATAL_ERROR "not installed: ${want}")
  endif()
endforeach()
if(listing MATCHES "raytrace|rt-|figure4|imgdiff")
  message(FATAL_ERROR "the ray tracer was installed too:\n${listing}")
endif()
run("${prefix}/bin/gaigen" --version)
if(NOT out STREQUAL "gaigen 1.0.0\n")
  message(FATAL_ERROR "gaigen --version printed '${out}', expected 'gaigen 1.0.0'")
endif()

# The consumer, configured and built as a user would.
set(build "${WORK}/consumer")
run(${CMAKE_COMMAND} -S "${SOURCE}" -B "${build}" -G "${GENERATOR}" -DCMAKE_CXX_COMPILER=${CXX}
    -DCMAKE_BUILD_TYPE= "-DCMAKE_PREFIX_PATH=${prefix}")  # no optimization: seconds to build
file(STRINGS "${build}/CMakeCache.txt" dir_line REGEX "^gaigen_DIR:")
string(FIND "${dir_line}" "${prefix}/" at)
if(NOT at GREATER -1)
  message(FATAL_ERROR "find_package(gaigen) found another gaigen: ${dir_line}")
endif()
function(build_and_check expected)
  run(${CMAKE_COMMAND} --build "${build}")
  if(NOT out MATCHES "gaigen: generating pga2")
    message(FATAL_ERROR "the build did not run gaigen:\n${out}")
  endif()
  execute_process(COMMAND "${build}/pga2_demo" WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE rc
                  OUTPUT_VARIABLE got ERROR_VARIABLE err)
  file(READ "${expected}" want)
  if(NOT rc EQUAL 0 OR NOT got STREQUAL want)
    message(FATAL_ERROR "pga2_demo: exit ${rc}\n--- output:\n${got}${err}--- expected (${expected}):\n${want}")
  endif()
endfunction()
build_and_check("${EXPECTED}")

if(MODE STREQUAL "install" AND EXPECTED_PROFILED)
  # The profile loop of the tutorial: an instrumented build writes
  # pga2.profile at exit; regenerated from it, nothing falls back.
  run(${CMAKE_COMMAND} -S "${SOURCE}" -B "${build}" -DPGA2_INSTRUMENT=ON)
  build_and_check("${EXPECTED}")
  if(NOT EXISTS "${WORK}/pga2.profile")
    message(FATAL_ERROR "the instrumented pga2_demo wrote no ${WORK}/pga2.profile")
  endif()
  file(RENAME "${WORK}/pga2.profile" "${WORK}/run.profile")
  run(${CMAKE_COMMAND} -S "${SOURCE}" -B "${build}" -DPGA2_INSTRUMENT=OFF "-DPGA2_PROFILE=${WORK}/run.profile")
  build_and_check("${EXPECTED_PROFILED}")
endif()
