#include "function_kinds.hpp"

#include <stdexcept>

namespace gaigen {

const std::vector<FunctionInfo>& function_table() {
  using S = Signature;
  static const std::vector<FunctionInfo> table = {
      {FunctionKind::gp, "gp", 2, "geometric product", S::plain, false, Product::geometric},
      {FunctionKind::op, "op", 2, "outer product", S::plain, false, Product::outer},
      {FunctionKind::lc, "lc", 2, "left contraction (the paper's inner product)", S::plain, false,
       Product::left_contraction},
      {FunctionKind::rc, "rc", 2, "right contraction", S::plain, false, Product::right_contraction},
      {FunctionKind::sp, "sp", 2, "scalar product", S::plain, true, Product::scalar},
      {FunctionKind::hip, "hip", 2, "Hestenes inner product", S::plain, false, Product::hestenes_inner},
      {FunctionKind::add, "add", 2, "addition", S::plain, false, std::nullopt},
      {FunctionKind::sub, "sub", 2, "subtraction", S::plain, false, std::nullopt},
      {FunctionKind::neg, "neg", 1, "negation", S::plain, false, std::nullopt},
      {FunctionKind::scale, "scale", 1, "multiplication by a scalar", S::scalar, false, std::nullopt},
      {FunctionKind::reverse, "reverse", 1, "reverse", S::plain, false, std::nullopt},
      {FunctionKind::involution, "involution", 1, "grade involution", S::plain, false, std::nullopt},
      {FunctionKind::conjugate, "conjugate", 1, "Clifford conjugate", S::plain, false, std::nullopt},
      {FunctionKind::grade, "grade", 1, "grade selection", S::grade, false, std::nullopt},
      {FunctionKind::dual, "dual", 1, "dual, X I^-1", S::plain, false, std::nullopt},
      {FunctionKind::undual, "undual", 1, "undual, X I", S::plain, false, std::nullopt},
      {FunctionKind::norm, "norm", 1, "norm, sqrt|<X ~X>_0|", S::plain, true, std::nullopt},
      {FunctionKind::norm2, "norm2", 1, "squared norm, <X ~X>_0", S::plain, true, std::nullopt},
      {FunctionKind::inverse, "inverse", 1, "inverse", S::plain, false, std::nullopt},
      {FunctionKind::versor_inverse, "versor_inverse", 1, "versor inverse, ~X / <X ~X>_0", S::plain, false,
       std::nullopt},
      {FunctionKind::apply_versor, "apply_versor", 2, "versor application, V X V^-1", S::plain, false, std::nullopt},
      {FunctionKind::apply_unit_versor, "apply_unit_versor", 2,
       "unit versor application, V X ~V (= V X V^-1 when V ~V = 1)", S::plain, false, std::nullopt},
      {FunctionKind::exp, "exp", 1, "exponential", S::plain, false, std::nullopt},
      {FunctionKind::apply_om, "apply_om", 1, "outermorphism application, f(X)", S::outermorphism, false, std::nullopt},
      {FunctionKind::complement, "complement", 1,
       "right complement, metric-free: B ^ complement(B) = I for a basis blade B", S::plain, false, std::nullopt},
      {FunctionKind::uncomplement, "uncomplement", 1,
       "inverse of the right complement: uncomplement(complement(X)) = X", S::plain, false, std::nullopt},
      {FunctionKind::rp, "rp", 2, "regressive product, uncomplement(complement(A) ^ complement(B))", S::plain, false,
       std::nullopt},
      {FunctionKind::cp, "cp", 2, "commutator product, (A B - B A) / 2", S::plain, false, std::nullopt},
      {FunctionKind::normalize, "normalize", 1,
       "versor normalization, V / sqrt(V ~V) (a dual-number square root where I I = 0)", S::plain, false, std::nullopt},
      {FunctionKind::log, "log", 1, "principal logarithm of an even versor", S::plain, false, std::nullopt},
      {FunctionKind::sqrt, "sqrt", 1, "square root of an even versor", S::plain, false, std::nullopt},
  };
  return table;
}

const FunctionInfo& info(FunctionKind k) {
  for (const auto& f : function_table())
    if (f.kind == k) return f;
  throw std::logic_error("unknown function kind");
}

}  // namespace gaigen
