# The generator: spec -> algebra -> symbolic expansion -> C++.
add_library(gaigen_core STATIC
  src/rational.cpp src/algebra.cpp src/function_kinds.cpp src/congruence.cpp src/spec_parser.cpp src/names.cpp src/symbolic.cpp
  src/expand.cpp src/orthogonal_product.cpp src/emit_generic.cpp src/emit_header.cpp src/emit_profile.cpp
  src/summary.cpp src/output.cpp src/profile.cpp src/generate.cpp src/term_order.cpp)
target_include_directories(gaigen_core PUBLIC src)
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
