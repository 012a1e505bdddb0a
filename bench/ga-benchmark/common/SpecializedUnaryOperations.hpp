// The suite's unary operations for a gaigen solution: common/operations.hpp.
#pragma once
#include "operations.hpp"

GABM_DEFINE_UNARY_OPERATION(CliffordConjugation, arg) { return gaigen_gabm::CliffordConjugation(arg); }
GABM_DEFINE_UNARY_OPERATION(Dualization, arg) { return gaigen_gabm::Dualization(arg); }
GABM_DEFINE_UNARY_OPERATION(GradeInvolution, arg) { return gaigen_gabm::GradeInvolution(arg); }
GABM_DEFINE_UNARY_OPERATION(Inversion, arg) { return gaigen_gabm::Inversion(arg); }
GABM_DEFINE_UNARY_OPERATION(Normalization, arg) { return gaigen_gabm::Normalization(arg); }
GABM_DEFINE_UNARY_OPERATION(Reversion, arg) { return gaigen_gabm::Reversion(arg); }
GABM_DEFINE_UNARY_OPERATION(SquaredReverseNorm, arg) { return gaigen_gabm::SquaredReverseNorm(arg); }
GABM_DEFINE_UNARY_OPERATION(UnaryMinus, arg) { return gaigen_gabm::UnaryMinus(arg); }
GABM_DEFINE_UNARY_OPERATION(UnaryPlus, arg) { return gaigen_gabm::UnaryPlus(arg); }
GABM_DEFINE_UNARY_OPERATION(Undualization, arg) { return gaigen_gabm::Undualization(arg); }
