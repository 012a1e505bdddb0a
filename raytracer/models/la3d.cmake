# 3D linear algebra (paper section 4.1), the baseline.
rt_add_model(MODEL 3dla PRECISION double TYPE rt::LA3D<double> HEADER models/la3d.hpp)
rt_add_model(MODEL 3dla PRECISION float  TYPE rt::LA3D<float>  HEADER models/la3d.hpp)
