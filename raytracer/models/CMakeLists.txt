# One line per configuration of a model (see rt_add_model in ../CMakeLists.txt).
# The GA models of issue 4 add e.g.
#   rt_add_model(MODEL 5dga IMPL specialized PRECISION double TYPE rt::C3GA<double, rt::c3ga_specialized>
#                HEADER models/c3ga.hpp LIBRARIES c3ga_specialized)
rt_add_model(MODEL 3dla PRECISION double TYPE rt::LA3D<double> HEADER models/la3d.hpp)
rt_add_model(MODEL 3dla PRECISION float  TYPE rt::LA3D<float>  HEADER models/la3d.hpp)
