# The fixed runtime code of the generated files, real headers (gaigen/runtime/),
# embedded into the generator as strings (runtime_text.hpp) at build time.
set(gaigen_runtime_headers
  ${CMAKE_CURRENT_SOURCE_DIR}/runtime/ratio.hpp ${CMAKE_CURRENT_SOURCE_DIR}/runtime/fallbacks.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/runtime/grade_bits.hpp ${CMAKE_CURRENT_SOURCE_DIR}/runtime/exp.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/runtime/bivector_exp.hpp
  ${CMAKE_CURRENT_SOURCE_DIR}/runtime/versor_log.hpp ${CMAKE_CURRENT_SOURCE_DIR}/runtime/versor_functions.hpp)
set(gaigen_runtime_text ${CMAKE_CURRENT_BINARY_DIR}/runtime_text/runtime_text.hpp)
add_custom_command(
  OUTPUT ${gaigen_runtime_text}
  COMMAND ${CMAKE_COMMAND} -DOUT=${gaigen_runtime_text} "-DINPUTS=${gaigen_runtime_headers}"
          -P ${PROJECT_SOURCE_DIR}/cmake/GaigenEmbedRuntime.cmake
  DEPENDS ${gaigen_runtime_headers} ${PROJECT_SOURCE_DIR}/cmake/GaigenEmbedRuntime.cmake
  COMMENT "gaigen: embedding the runtime headers"
  VERBATIM)
include(GNUInstallDirs)
install(FILES ${gaigen_runtime_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/gaigen/runtime)

# The generator: spec -> algebra -> symbolic expansion -> C++.
add_library(gaigen_core STATIC
  src/rational.cpp src/algebra.cpp src/function_kinds.cpp src/congruence.cpp src/spec_parser.cpp src/names.cpp
  src/symbolic.cpp src/expand.cpp src/orthogonal_product.cpp src/emit_common.cpp src/emit_generic.cpp
  src/emit_generic_products.cpp src/emit_generic_sums.cpp src/emit_change_of_basis.cpp src/emit_outermorphism.cpp
  src/emit_exp_inverse.cpp src/emit_header.cpp src/emit_lanes.cpp src/emit_profile.cpp
  src/summary.cpp src/output.cpp src/profile.cpp src/generate.cpp src/term_order.cpp ${gaigen_runtime_text})
target_include_directories(gaigen_core PUBLIC src PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/runtime_text)
target_compile_definitions(gaigen_core PUBLIC GAIGEN_VERSION="${PROJECT_VERSION}")
add_executable(gaigen src/main.cpp)
target_link_libraries(gaigen PRIVATE gaigen_core five_models_command)

# A profiling build: every generated algebra counts its calls and fallbacks
# and writes a profile at exit (docs/profile-format.md).
option(GAIGEN_PROFILE "Generate the algebras instrumented, to write profiles" OFF)
# The generator that gaigen_add_algebra runs: this tree's (empty), or a built one,
# so that trees of one source (scripts/pgo.sh's) need not build it again.
set(GAIGEN_EXECUTABLE "" CACHE FILEPATH "A built gaigen to generate with (empty: this tree's)")

# gaigen_add_algebra(TARGET NAME SPEC FILE ...): the function of the installed
# package (cmake/GaigenAddAlgebra.cmake), here on this tree's generator.
add_executable(gaigen::gaigen ALIAS gaigen)
include(${PROJECT_SOURCE_DIR}/cmake/GaigenAddAlgebra.cmake)
