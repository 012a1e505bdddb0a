# 5D conformal geometric algebra (paper section 4.5) on the generated algebra
# c3ga, in both generated implementations and both float types.
foreach(precision double float)
  foreach(impl specialized generic)
    rt_add_model(MODEL 5dga IMPL ${impl} PRECISION ${precision}
                 TYPE "rt::GA5D<${precision}, c3ga::impl<${precision}>::${impl}>"
                 HEADER models/ga5d.hpp LIBRARIES c3ga)
  endforeach()
endforeach()
