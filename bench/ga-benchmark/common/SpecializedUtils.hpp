// The suite's blade maker and squared norm for a gaigen solution (gaigen_impl).
#pragma once
#include "operations.hpp"

GABM_DEFINE_MAKE_BLADE(scalar_factor, vector_factors, grade) {
  return gaigen_gabm::make_blade<gaigen_impl, grade>(scalar_factor, vector_factors);
}

GABM_DEFINE_SQUARED_REVERSE_NORM(arg, grade) { return gaigen_gabm::SquaredReverseNorm(arg); }
