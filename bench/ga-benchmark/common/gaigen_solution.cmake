# ga-benchmark's solution for a gaigen implementation, included by the suite's
# CMakeLists.txt through source/Gaigen/CMakeLists.txt (the specialized types)
# and source/GaigenGeneric/CMakeLists.txt (the generic mv), each a link to
# this tree's bench/ga-benchmark/ (scripts/ga-benchmark.sh makes them).
# gaigen_solution(NAME): sets the variables the suite reads for NAME. The
# algebras, one per enabled model and dimension, are generated from the specs
# of write_specs.py with the installed gaigen (find_package(gaigen), its
# prefix in CMAKE_PREFIX_PATH) and shared by both solutions.
include_guard(GLOBAL)

get_filename_component(gaigen_gabm_common "${CMAKE_CURRENT_LIST_DIR}" REALPATH)
set(gaigen_gabm_ConformalModel_MNEMONIC c)
set(gaigen_gabm_EuclideanModel_MNEMONIC e)
set(gaigen_gabm_HomogeneousModel_MNEMONIC h)
set(gaigen_gabm_MinkowskiModel_MNEMONIC m)

find_package(gaigen 1.0 QUIET)
find_package(Python3 QUIET COMPONENTS Interpreter)
set(gaigen_gabm_models)
foreach(model IN LISTS MODELS_LIST)
  if(GABenchmarkModel_${model}_ENABLED)
    foreach(d RANGE ${${model}_MIN_D_DIMENSIONS} ${${model}_MAX_D_DIMENSIONS})
      list(APPEND gaigen_gabm_models ${gaigen_gabm_${model}_MNEMONIC}${d}ga)
    endforeach()
  endif()
endforeach()
set(gaigen_gabm_found FALSE)
if(gaigen_FOUND AND Python3_FOUND AND gaigen_gabm_models)
  set(specs ${CMAKE_BINARY_DIR}/gaigen-specs)
  execute_process(COMMAND ${Python3_EXECUTABLE} ${gaigen_gabm_common}/../write_specs.py ${specs}
                          --models ${gaigen_gabm_models} RESULT_VARIABLE written OUTPUT_QUIET)
  if(NOT written EQUAL 0)
    message(FATAL_ERROR "${gaigen_gabm_common}/../write_specs.py failed")
  endif()
  foreach(m IN LISTS gaigen_gabm_models)
    gaigen_add_algebra(TARGET gaigen_gabm_${m} SPEC ${specs}/gabm_${m}.gaspec)
  endforeach()
  set(gaigen_gabm_found TRUE)
endif()

macro(gaigen_solution name)
  set(${name}_SUCCESS ${gaigen_gabm_found})
  set(${name}_INCLUDE_DIR ${gaigen_gabm_common})
  set(${name}_INCLUDE_EXTRA_DIR "")
  set(${name}_LIBS_INIT "")
  foreach(operation AlgorithmInverseKinematics BinaryOperations UnaryOperations)
    set(${name}_${operation}_INCLUDE_DIR "")
    set(${name}_${operation}_LIBS_INIT "gaigen_gabm_\${gaigen_gabm_\${MODEL}_MNEMONIC}\${D_DIMENSIONS}ga")
  endforeach()
  if(${name}_SUCCESS)
    set(${name}_ENABLED true CACHE BOOL "If set, gaigen's ${name} solution is added to the benchmark.")
  else()
    set(${name}_ENABLED false CACHE BOOL "If set, gaigen's ${name} solution is added to the benchmark." FORCE)
  endif()
endmacro()
