// The suite's binary operations for a gaigen solution: common/operations.hpp.
#pragma once
#include "operations.hpp"

using gaigen_binary = gaigen_gabm::binary<GABM_LEFT_GRADE, GABM_RIGHT_GRADE>;

GABM_DEFINE_BINARY_OPERATION(Addition, lhs, rhs) { return gaigen_binary::Addition(lhs, rhs); }
GABM_DEFINE_BINARY_OPERATION(CommutatorProduct, lhs, rhs) { return gaigen_binary::CommutatorProduct(lhs, rhs); }
GABM_DEFINE_BINARY_OPERATION(DotProduct, lhs, rhs) { return gaigen_binary::DotProduct(lhs, rhs); }
GABM_DEFINE_BINARY_OPERATION(GeometricProduct, lhs, rhs) { return gaigen_binary::GeometricProduct(lhs, rhs); }
GABM_DEFINE_BINARY_OPERATION(HestenesInnerProduct, lhs, rhs) { return gaigen_binary::HestenesInnerProduct(lhs, rhs); }
GABM_DEFINE_BINARY_OPERATION(InverseGeometricProduct, lhs, rhs) {
  return gaigen_binary::InverseGeometricProduct<gaigen_impl>(lhs, rhs);
}
GABM_DEFINE_BINARY_OPERATION(LeftContraction, lhs, rhs) { return gaigen_binary::LeftContraction(lhs, rhs); }
GABM_DEFINE_BINARY_OPERATION(OuterProduct, lhs, rhs) { return gaigen_binary::OuterProduct(lhs, rhs); }
GABM_DEFINE_BINARY_OPERATION(RegressiveProduct, lhs, rhs) { return gaigen_binary::RegressiveProduct(lhs, rhs); }
GABM_DEFINE_BINARY_OPERATION(RightContraction, lhs, rhs) { return gaigen_binary::RightContraction(lhs, rhs); }
GABM_DEFINE_BINARY_OPERATION(ScalarProduct, lhs, rhs) { return gaigen_binary::ScalarProduct(lhs, rhs); }
GABM_DEFINE_BINARY_OPERATION(Subtraction, lhs, rhs) { return gaigen_binary::Subtraction(lhs, rhs); }
