# A program that uses gaigen as any other project would: find_package, one
# spec, one gaigen_add_algebra call. Build it against an installed gaigen:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=/where/gaigen/is
#   cmake --build build-consumer && build-consumer/pga2_demo
# -DPGA2_INSTRUMENT=ON makes a profiling build (it writes pga2.profile at
# exit); -DPGA2_PROFILE=FILE regenerates the algebra from such a profile.
cmake_minimum_required(VERSION 3.20)
project(gaigen_consumer LANGUAGES CXX)

option(PGA2_INSTRUMENT "Generate pga2 instrumented, to write a profile" OFF)
set(PGA2_PROFILE "" CACHE FILEPATH "A profile to regenerate pga2 from (empty: none)")

find_package(gaigen 1.0 REQUIRED)

set(options)
if(PGA2_INSTRUMENT)
  list(APPEND options INSTRUMENT)
endif()
if(PGA2_PROFILE)
  list(APPEND options PROFILE ${PGA2_PROFILE})
endif()
gaigen_add_algebra(TARGET pga2 SPEC pga2.gaspec ${options})

add_executable(pga2_demo main.cpp)
target_link_libraries(pga2_demo PRIVATE pga2)
