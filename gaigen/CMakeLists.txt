# The generator: spec -> algebra -> symbolic expansion -> C++.
add_library(gaigen_core STATIC
  src/rational.cpp src/algebra.cpp src/congruence.cpp src/spec_parser.cpp src/names.cpp src/symbolic.cpp
  src/expand.cpp src/orthogonal_product.cpp src/emit_generic.cpp src/emit_header.cpp src/emit_profile.cpp
  src/summary.cpp src/output.cpp src/profile.cpp src/generate.cpp)
target_include_directories(gaigen_core PUBLIC src)
add_executable(gaigen src/main.cpp)
target_link_libraries(gaigen PRIVATE gaigen_core)

# A profiling build: every generated algebra counts its calls and fallbacks
# and writes a profile at exit (docs/profile-format.md).
option(GAIGEN_PROFILE "Generate the algebras instrumented, to write profiles" OFF)
# The generator that gaigen_algebra runs: this tree's (empty), or a built one,
# so that trees of one source (scripts/pgo.sh's) need not build it again.
set(GAIGEN_EXECUTABLE "" CACHE FILEPATH "A built gaigen to generate with (empty: this tree's)")

# gaigen_algebra(NAME SPEC [PROFILE FILE...] [ONLY_USED]): runs gaigen at build
# time (again whenever the spec, a profile or the generator changes) and
# defines the library NAME with the generated header and source from the
# build tree. PROFILE reads profiles back (a specialization for every
# fallback); ONLY_USED keeps only the functions the profiles saw called.
function(gaigen_algebra name spec)
  cmake_parse_arguments(PARSE_ARGV 2 G "ONLY_USED" "" "PROFILE")
  if(G_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "gaigen_algebra(${name}): unexpected arguments ${G_UNPARSED_ARGUMENTS}")
  endif()
  if(G_ONLY_USED AND NOT G_PROFILE)
    message(FATAL_ERROR "gaigen_algebra(${name}): ONLY_USED needs PROFILE files")
  endif()
  set(out ${CMAKE_BINARY_DIR}/generated/${name})
  set(options)
  foreach(profile IN LISTS G_PROFILE)
    list(APPEND options --profile ${profile})
  endforeach()
  if(G_ONLY_USED)
    list(APPEND options --only-used)
  endif()
  if(GAIGEN_PROFILE)
    list(APPEND options --instrument)
  endif()
  set(generator gaigen)
  if(GAIGEN_EXECUTABLE)
    set(generator ${GAIGEN_EXECUTABLE})
  endif()
  add_custom_command(
    OUTPUT ${out}/${name}.hpp ${out}/${name}.cpp ${out}/${name}_testing.hpp
    COMMAND ${generator} ${spec} --out ${out} ${options}
    DEPENDS ${generator} ${spec} ${G_PROFILE}
    COMMENT "gaigen: generating ${name} from ${spec}"
    VERBATIM)
  add_library(${name} STATIC ${out}/${name}.cpp ${out}/${name}.hpp)
  target_include_directories(${name} PUBLIC ${out})
endfunction()
