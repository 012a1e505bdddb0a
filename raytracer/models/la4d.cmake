# 4D linear algebra (paper section 4.3): homogeneous points, Plücker lines, 4x4 matrices.
rt_add_model(MODEL 4dla PRECISION double TYPE rt::LA4D<double> HEADER models/la4d.hpp)
rt_add_model(MODEL 4dla PRECISION float  TYPE rt::LA4D<float>  HEADER models/la4d.hpp)
