# gaigen_add_algebra(TARGET NAME SPEC FILE [FLOATS double float] [PROFILE FILE...] [ONLY_USED] [INSTRUMENT])
#
# Runs gaigen at build time, again whenever the spec, a profile or the
# generator changes, and defines the static library NAME: the generated
# ALGEBRA.cpp, with the directory of ALGEBRA.hpp and ALGEBRA_testing.hpp as its public
# include directory (C++20), where ALGEBRA is the spec's `algebra` name. The
# output goes to ${CMAKE_BINARY_DIR}/generated/NAME/.
#   TARGET      the library's name; also the directory the code goes to
#   SPEC        the algebra spec (docs/spec-format.md); relative to the current source directory
#   FLOATS      the float types to emit, replacing the spec's `float` statement
#   PROFILE     profiles to read back: a specialization for every fallback they record
#   ONLY_USED   keep only the spec's functions the profiles saw called (needs PROFILE)
#   INSTRUMENT  a profiling build: the code counts calls and fallbacks and writes a
#               profile at exit (also when the variable GAIGEN_PROFILE is true)
# The generator is the imported target gaigen::gaigen (find_package(gaigen)),
# or the file GAIGEN_EXECUTABLE when that variable is set.
# A bad spec fails the build with gaigen's `file:line:column: what is wrong`.
include_guard(GLOBAL)

function(gaigen_add_algebra)
  set(usage "gaigen_add_algebra(TARGET NAME SPEC FILE [FLOATS double float] [PROFILE FILE...] [ONLY_USED] [INSTRUMENT])")
  cmake_parse_arguments(PARSE_ARGV 0 G "ONLY_USED;INSTRUMENT" "TARGET;SPEC" "FLOATS;PROFILE")
  if(G_UNPARSED_ARGUMENTS)
    list(JOIN G_UNPARSED_ARGUMENTS " " extra)
    message(FATAL_ERROR "gaigen_add_algebra: unknown argument(s) '${extra}'; usage: ${usage}")
  endif()
  foreach(keyword IN LISTS G_KEYWORDS_MISSING_VALUES)
    message(FATAL_ERROR "gaigen_add_algebra: ${keyword} needs a value; usage: ${usage}")
  endforeach()
  if(NOT G_TARGET)
    message(FATAL_ERROR "gaigen_add_algebra: TARGET NAME is required; usage: ${usage}")
  endif()
  if(NOT G_SPEC)
    message(FATAL_ERROR "gaigen_add_algebra(${G_TARGET}): SPEC FILE is required; usage: ${usage}")
  endif()
  get_filename_component(spec "${G_SPEC}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${spec}" OR IS_DIRECTORY "${spec}")
    message(FATAL_ERROR "gaigen_add_algebra(${G_TARGET}): ${spec}: no such spec file")
  endif()
  set(options)
  foreach(f IN LISTS G_FLOATS)
    if(NOT f MATCHES "^(double|float)$")
      message(FATAL_ERROR "gaigen_add_algebra(${G_TARGET}): FLOATS '${f}': expected double or float")
    endif()
    list(APPEND options --float ${f})
  endforeach()
  set(profiles)
  foreach(p IN LISTS G_PROFILE)
    get_filename_component(p "${p}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND profiles ${p})
    list(APPEND options --profile ${p})
  endforeach()
  if(G_ONLY_USED)
    if(NOT profiles)
      message(FATAL_ERROR "gaigen_add_algebra(${G_TARGET}): ONLY_USED needs PROFILE files")
    endif()
    list(APPEND options --only-used)
  endif()
  if(G_INSTRUMENT OR GAIGEN_PROFILE)
    list(APPEND options --instrument)
  endif()
  if(GAIGEN_EXECUTABLE)
    set(generator ${GAIGEN_EXECUTABLE})
  elseif(TARGET gaigen::gaigen)
    get_target_property(generator gaigen::gaigen ALIASED_TARGET)  # this tree's gaigen
    if(NOT generator)
      set(generator gaigen::gaigen)                                # the installed one
    endif()
  else()
    message(FATAL_ERROR "gaigen_add_algebra(${G_TARGET}): no generator: call find_package(gaigen) first")
  endif()
  # The generated files take the spec's algebra name; CMake reads it here, and
  # again whenever the spec changes.
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${spec}")
  file(STRINGS "${spec}" algebra_lines REGEX "^[ \t]*algebra[ \t]+[A-Za-z_][A-Za-z0-9_]*")
  set(name ${G_TARGET})
  if(algebra_lines)
    list(GET algebra_lines 0 line)
    string(REGEX REPLACE "^[ \t]*algebra[ \t]+([A-Za-z_][A-Za-z0-9_]*).*" "\\1" name "${line}")
  endif()
  set(out ${CMAKE_BINARY_DIR}/generated/${G_TARGET})
  add_custom_command(
    OUTPUT ${out}/${name}.hpp ${out}/${name}.cpp ${out}/${name}_testing.hpp
    COMMAND ${generator} ${spec} --out ${out} ${options}
    DEPENDS ${generator} ${spec} ${profiles}
    COMMENT "gaigen: generating ${name} from ${spec}"
    VERBATIM)
  add_library(${G_TARGET} STATIC ${out}/${name}.cpp ${out}/${name}.hpp)
  target_include_directories(${G_TARGET} PUBLIC ${out})
  target_compile_features(${G_TARGET} PUBLIC cxx_std_20)
endfunction()
