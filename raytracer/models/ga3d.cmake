# 3D geometric algebra (paper section 4.2) on the generated algebra e3ga, in
# both generated implementations and both float types.
foreach(precision double float)
  foreach(impl specialized generic)
    rt_add_model(MODEL 3dga IMPL ${impl} PRECISION ${precision}
                 TYPE "rt::GA3D<${precision}, e3ga::impl<${precision}>::${impl}>"
                 HEADER models/ga3d.hpp LIBRARIES e3ga)
  endforeach()
endforeach()
