# The models of 3D Euclidean geometry, one line each, in the paper's order:
# the one list (cmake/ModelRegistry.cmake says what each field means, and
# docs/raytracer.md how to add a model).
rt_model(NAME 3dla HEADER models/la3d.hpp TYPE rt::LA3D             PRECISIONS double float PAPER "3D LA" BASELINE)
rt_model(NAME 3dga HEADER models/ga3d.hpp TYPE rt::GA3D ALGEBRA e3ga PRECISIONS double float PAPER "3D GA")
rt_model(NAME 4dla HEADER models/la4d.hpp TYPE rt::LA4D             PRECISIONS double float PAPER "4D LA")
rt_model(NAME 4dga HEADER models/ga4d.hpp TYPE rt::GA4D ALGEBRA h3ga PRECISIONS double float PAPER "4D GA")
rt_model(NAME 5dga HEADER models/ga5d.hpp TYPE rt::GA5D ALGEBRA c3ga PRECISIONS double float PAPER "5D GA")
rt_model(NAME 4dpga HEADER models/pga4d.hpp TYPE rt::PGA4D ALGEBRA p3ga PRECISIONS double float)
