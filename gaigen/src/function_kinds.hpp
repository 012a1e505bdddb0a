// The function kinds a spec can ask for: one table, one entry per kind, that
// the spec reader, the profile reader, the expansion and the emitters read.
// A new kind is an enumerator, its entry in function_table()
// (function_kinds.cpp), its expansion (a case in expand.cpp) and its generic
// implementation (emit_generic_*.cpp); see docs/generator.md.
#pragma once
#include <optional>
#include <vector>

#include "algebra.hpp"

namespace gaigen {

// Function kinds, one per emitted function family.
enum class FunctionKind {
  gp,
  op,
  lc,
  rc,
  sp,
  hip,  // products
  add,
  sub,
  neg,
  scale,  // linear
  reverse,
  involution,
  conjugate,
  grade,  // sign flips and grade selection
  dual,
  undual,
  norm,
  norm2,
  inverse,
  versor_inverse,  // metric
  apply_versor,
  apply_unit_versor,
  exp,
  apply_om,
  complement,
  uncomplement,
  rp,
  cp,  // metric-free duality, the regressive and commutator products
  normalize,
  log,
  sqrt,  // versor calculus: unit norm, principal log, square root
};

// The shape of a kind's C++ signature beyond its type arguments.
enum class Signature {
  plain,          // f(a) or f(a, b)
  outermorphism,  // f(M, a): an outermorphism first (apply_om)
  scalar,         // f(a, s): a scalar last (scale)
  grade,          // f<g>(a): one function per grade g, gradeG(a) (grade selection)
};

struct FunctionInfo {
  FunctionKind kind;
  const char* name;
  int type_arguments;  // specialized-type arguments
  const char* meaning;
  Signature signature = Signature::plain;
  bool returns_scalar = false;     // the generic function returns F, not mv
  std::optional<Product> product;  // a bilinear product of the algebra: expanded as that product
};
const std::vector<FunctionInfo>& function_table();
const FunctionInfo& info(FunctionKind);

}  // namespace gaigen
