# One file per model, each adding its configurations with rt_add_model (see
# ../CMakeLists.txt), e.g.
#   rt_add_model(MODEL 5dga IMPL specialized PRECISION double
#                TYPE "rt::GA5D<double, c3ga::impl<double>::specialized>"
#                HEADER models/ga5d.hpp LIBRARIES c3ga)
foreach(model la3d ga3d la4d ga4d ga5d)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${model}.cmake OPTIONAL)
endforeach()
