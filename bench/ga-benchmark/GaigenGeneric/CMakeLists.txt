# ga-benchmark's solution GaigenGeneric (bench/ga-benchmark/common/gaigen_solution.cmake).
get_filename_component(here "${CMAKE_CURRENT_LIST_DIR}" REALPATH)
include(${here}/../common/gaigen_solution.cmake)
gaigen_solution(GaigenGeneric)
