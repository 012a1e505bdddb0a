// Symbolic expansion of each requested function on its argument types into
// straight-line coordinate code, and the choice of its result type.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "spec.hpp"
#include "symbolic.hpp"

namespace gaigen {

// What a value applies to its polynomial p: p itself, F(1) / p,
// std::sqrt(std::abs(p)) (norm's result), or F(1) / std::sqrt(std::abs(p)).
// over_abs: x / |x| (exactly +-1, NaN for 0); abs: |x|.
enum class Op { value, reciprocal, sqrt_abs, inverse_sqrt_abs, over_abs, abs };

// One statement of a specialized function's body, on its variables (the
// arguments' coordinates and the locals, ExpandedFunction::vars).
struct Statement {
  enum class Kind {
    define,         // const F <local> = <op>(values[0]);
    array,          // F <name>[values.size()] = {values...};
    declare_array,  // F <name>[size];
    change_basis,   // <name>(<arguments>): to_orthogonal_<g> or to_user_<g>, one grade's change of basis
    exp_of_square,  // c_ and sn_ of exp(A) = c_ + sn_ A from values[0] = A A, a scalar; times e^values[1] if given
    coefficients,   // const <arguments[0]> <local> = <name>(values...): a runtime function's
                    // coefficients (gaigen/runtime/bivector_exp.hpp, versor_log.hpp), read as k_.c0, ...
  };
  Kind kind;
  int local = -1;                      // define: the variable defined
  Op op = Op::value;                   // define: value or reciprocal
  std::string name;                    // array, declare_array: the array; change_basis: the function
  size_t size = 0;                     // declare_array
  std::vector<std::string> arguments;  // change_basis: the arrays it reads and writes
  std::vector<Poly> values;
};

// The variable ids a statement reads.
std::vector<int> reads(const Statement& s);

using Terms = std::vector<std::pair<Monomial, Rational>>;  // a polynomial's terms in the order they are printed

// A specialized function as data: its signature, its statements, and its
// result's fields as polynomials in its variables. The emitters print it.
struct ExpandedFunction {
  FunctionKind kind;
  std::string name;                         // C++ name: gp, dual, grade2, ...
  int grade = -1;                           // grade selection's grade, else -1
  std::vector<std::string> argument_types;  // specialized type names
  bool scalar_argument = false;             // scale(x, s)
  bool om_argument = false;                 // apply_om(M, x): an outermorphism first
  Variables vars;                           // the names of the polynomials' variables
  std::vector<Statement> body;              // statements before the return
  std::string result_type;                  // a type name, or "F" for a scalar
  std::vector<Terms> result_fields;         // one per non-constant slot (or the scalar)
  Op result_op = Op::value;                 // applied to each field: value, or sqrt_abs or abs (norm)
  std::optional<Poly> result_factor;        // a common factor of every field (inv_n2_), if any
  int multiplications = 0;                  // cost figure for the summary
};

// What a spec asks for, expanded: its functions, plus the synthetic types and
// the combinations that have no closed form (these fall back to generic).
struct Expansion {
  std::vector<TypeSpec> types;  // the spec's types, then synthetic ones
  std::vector<ExpandedFunction> functions;
  std::vector<std::string> not_specialized;                         // "inverse(dualSphere): ..." notes
  std::vector<std::pair<std::string, std::string>> constant_types;  // constant -> type
};

// The algebra's pseudoscalar I and its inverse (empty for a degenerate metric).
BladeSum pseudoscalar(const Algebra& alg);
BladeSum pseudoscalar_inverse(const Algebra& alg);
// The right complement of a basis blade, metric-free: B ^ complement(B) = I
// (I the basis vectors' outer product in basis order), and its inverse.
BladeSum complement_of_blade(const Algebra& alg, Blade b);
BladeSum uncomplement_of_blade(const Algebra& alg, Blade b);

// The blade of log(-1) (the first basis 2-blade, in bitmap order, whose
// square is -1), 0 if there is none; whether I I = 0.
Blade pi_plane(const Algebra& alg);
bool null_pseudoscalar(const Algebra& alg);

// The name of the synthetic type of these blades (grade-major order), and
// back: the blades of a synthetic type's name, or nothing for another name.
std::string synthetic_type_name(const Algebra& alg, const std::vector<Blade>& blades);
std::optional<std::vector<Blade>> synthetic_type_blades(const Algebra& alg, const std::string& name);
// The coordinates of the synthetic type of these blades: each grade's laid
// out like the spec's type of that grade (one of types, not synthetic) if
// there is one, else in bitmap order.
std::vector<Slot> synthetic_type_slots(const Algebra& alg, const std::vector<TypeSpec>& types,
                                       const std::vector<Blade>& blades);

Algebra make_algebra(const Spec& spec);
Expansion expand(const Spec& spec, const Algebra& alg);

// Canonical (basis-order) coordinates of a type's slots, as symbols "prefix.field".
SymMV symbolic_argument(const TypeSpec& type, const std::string& prefix, Variables& vars);

}  // namespace gaigen
