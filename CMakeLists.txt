cmake_minimum_required(VERSION 3.20)
project(five_models VERSION 1.0.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
add_compile_options(-Wall -Wextra -Wshadow)
# GCC 12 warns -Wrestrict inside libstdc++'s operator+("literal", std::string&&),
# a false positive of its optimizer (GCC bug 105329): the project's code has
# nothing to fix there, and the warning would hide real ones in the build log.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
include(cmake/compiler_checks.cmake)

# Every dependency is a Debian package (see run.sh for the list).
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(FLTK REQUIRED CONFIG)   # Debian ships FLTK 1.3 without a version file; its config needs /usr/bin/fluid (package fluid)
find_package(benchmark REQUIRED)
find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(assimp 5 REQUIRED)   # mesh files in every format but OBJ (raytracer/assets)
find_package(CLI11 2 REQUIRED CONFIG)

# Every program's command line: CLI11 and one convention (cli/cli.hpp).
add_library(five_models_cli INTERFACE)
target_include_directories(five_models_cli INTERFACE cli)
target_link_libraries(five_models_cli INTERFACE CLI11::CLI11)
target_compile_definitions(five_models_cli INTERFACE FIVE_MODELS_VERSION="${PROJECT_VERSION}")
# The same behind cli/command.hpp, CLI11 compiled once for the other programs.
add_library(five_models_command STATIC cli/command.cpp)
target_include_directories(five_models_command PUBLIC cli)
target_link_libraries(five_models_command PRIVATE five_models_cli)

enable_testing()
include(GoogleTest)

# The one list of models (raytracer/models/registry.cmake), read before the
# algebras they are built on.
include(cmake/ModelRegistry.cmake)
include(raytracer/models/registry.cmake)
rt_registry_check()

add_subdirectory(gaigen)
add_subdirectory(algebras)
add_subdirectory(raytracer)
add_subdirectory(bench)
# The interactive windows (FLTK): rtview and gaigen-ui (docs/viewer.md), and
# what both use of FLTK (fltk/).
add_subdirectory(fltk)
add_subdirectory(raytracer/viewer)
add_subdirectory(gaigen/ui)
# The tests need every feature of the ray tracer; a per-scene build has fewer.
if(RT_FEATURES STREQUAL "all")
  add_subdirectory(tests)
endif()
# Installs gaigen as a CMake package; cpack -G DEB makes its Debian package.
include(cmake/package.cmake)
