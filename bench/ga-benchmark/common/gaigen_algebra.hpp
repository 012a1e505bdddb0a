// The generated algebra of the suite's model and dimension (GABM_MODEL,
// GABM_D_DIMENSIONS) as gaigen_algebra: gabm_c3ga for ConformalModel and
// D = 3, and so on, and gabm_c3ga_ik for the inverse kinematics
// (bench/ga-benchmark/write_specs.py names them).
#pragma once

#if GABM_CHECK_MODEL(ConformalModel)
#define GAIGEN_GABM_KIND c
#elif GABM_CHECK_MODEL(EuclideanModel)
#define GAIGEN_GABM_KIND e
#elif GABM_CHECK_MODEL(HomogeneousModel)
#define GAIGEN_GABM_KIND h
#elif GABM_CHECK_MODEL(MinkowskiModel)
#define GAIGEN_GABM_KIND m
#endif

#if GABM_CHECK_OPERATION(AlgorithmInverseKinematics)  // its own algebra (write_specs.py)
#define GAIGEN_GABM_JOIN(kind, d) gabm_##kind##d##ga_ik
#else
#define GAIGEN_GABM_JOIN(kind, d) gabm_##kind##d##ga
#endif
#define GAIGEN_GABM_NAME(kind, d) GAIGEN_GABM_JOIN(kind, d)
#define GAIGEN_GABM_QUOTE(x) #x
#define GAIGEN_GABM_HEADER(name) GAIGEN_GABM_QUOTE(name.hpp)

#include GAIGEN_GABM_HEADER(GAIGEN_GABM_NAME(GAIGEN_GABM_KIND, GABM_D_DIMENSIONS))
namespace gaigen_algebra = GAIGEN_GABM_NAME(GAIGEN_GABM_KIND, GABM_D_DIMENSIONS);
