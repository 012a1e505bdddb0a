// Symbolic expansion of each requested function on its argument types into
// straight-line coordinate code, and the choice of its result type.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "spec.hpp"
#include "symbolic.hpp"

namespace gaigen {

struct ExpandedFunction {
  FunctionKind kind;
  std::string name;                        // C++ name: gp, dual, grade2, ...
  int grade = -1;                          // grade selection's grade, else -1
  std::vector<std::string> argument_types; // specialized type names
  bool scalar_argument = false;            // scale(x, s)
  bool om_argument = false;                // apply_om(M, x): an outermorphism first
  std::vector<std::string> body;           // statements before the return
  std::string result_type;                 // a type name, or "F" for a scalar
  std::vector<std::string> result_fields;  // one expression per non-constant slot (or the scalar)
  std::string result_factor;               // a common factor of every field ("inv_n2"), or empty
  int multiplications = 0;                 // cost figure for the summary
};

// What a spec asks for, expanded: its functions, plus the synthetic types and
// the combinations that have no closed form (these fall back to generic).
struct Expansion {
  std::vector<TypeSpec> types;             // the spec's types, then synthetic ones
  std::vector<ExpandedFunction> functions;
  std::vector<std::string> not_specialized;   // "inverse(dualSphere): ..." notes
  std::vector<std::pair<std::string, std::string>> constant_types;  // constant -> type
};

// The algebra's pseudoscalar I and its inverse (empty for a degenerate metric).
BladeSum pseudoscalar(const Algebra& alg);
BladeSum pseudoscalar_inverse(const Algebra& alg);

// The name of the synthetic type of these blades (grade-major order), and
// back: the blades of a synthetic type's name, or nothing for another name.
std::string synthetic_type_name(const Algebra& alg, const std::vector<Blade>& blades);
std::optional<std::vector<Blade>> synthetic_type_blades(const Algebra& alg, const std::string& name);

Algebra make_algebra(const Spec& spec);
Expansion expand(const Spec& spec, const Algebra& alg);

// Canonical (basis-order) coordinates of a type's slots, as symbols "prefix.field".
SymMV symbolic_argument(const TypeSpec& type, const std::string& prefix, Variables& vars);

}  // namespace gaigen
