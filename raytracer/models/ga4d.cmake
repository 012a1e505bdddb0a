# The 4D homogeneous model in geometric algebra (paper section 4.4) on the
# generated algebra h3ga, in both generated implementations and both float types.
foreach(precision double float)
  foreach(impl specialized generic)
    rt_add_model(MODEL 4dga IMPL ${impl} PRECISION ${precision}
                 TYPE "rt::GA4D<${precision}, h3ga::impl<${precision}>::${impl}>"
                 HEADER models/ga4d.hpp LIBRARIES h3ga)
  endforeach()
endforeach()
