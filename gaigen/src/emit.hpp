// C++ emission: one header (the generic multivector's interface, the
// specialized types and functions, the fallbacks) and one source (the generic
// multivector's grade-part kernels), for every float type of the spec.
#pragma once
#include <string>
#include <vector>

#include "expand.hpp"
#include "version.hpp"

namespace gaigen {

struct GeneratedCode {
  std::string header;   // NAME.hpp
  std::string source;   // NAME.cpp
  std::string testing;  // NAME_testing.hpp: every specialized function behind one mv signature, for tests
};

struct EmitOptions {
  bool instrument = false;  // a profiling build: counters and observers (emit_profile.cpp)
};

GeneratedCode emit(const Spec& spec, const Algebra& alg, const Expansion& expansion, const EmitOptions& options = {});

// ---- shared by the emitters (emit_common.cpp) ----
std::string float_namespace(const std::string& float_type);  // double -> f64
std::vector<Blade> grade_major_order(const Algebra& alg);    // the generic storage order
int grade_start_of(const Algebra& alg, int g);               // the grade-major index of grade g's first blade
// A grade's coordinates, its grade-major range [begin, end).
struct GradeRange {
  int begin, end;
};
GradeRange grade_range(const Algebra& alg, int g);
std::string locals_of(const GradeRange& gr);  // "x3_, x4_, x5_": a grade's locals, as arguments
// "const F x<i>_ = rhs; out[i] = x<i>_;": coordinate i into its local and stored.
std::string stored_local(const std::string& out, int i, const std::string& rhs);
std::string factor_text(const Rational& m);  // a positive coefficient as a factor: "", "2*", "0.5*"
std::string replace_all(std::string s, const std::string& from, const std::string& to);

// ---- the specialized header (emit_header.cpp) and its instrumentation (emit_profile.cpp) ----
std::vector<std::string> statement_lines(const Statement& s, const Variables& v);  // a body statement as C++ lines
std::string function_spec_line(const ExpandedFunction& f);  // "gp vector vector", "grade rotor 2"
std::string emit_profile_runtime(const Spec& spec);
std::string emit_profile_record(const Algebra& alg, const Expansion& e, const std::string& float_type);
std::string emit_profile_writer(const Algebra& alg, const Expansion& e, const std::string& float_type);
std::string emit_profile_file_writer(const Spec& spec);

// ---- the generic multivector, in a float namespace ----
// emit_generic.cpp: the mv class and where each function goes.
std::string emit_generic_interface(const Algebra& alg);  // the header's part
std::string emit_generic_source(const Algebra& alg);     // NAME.cpp's part
std::string emit_generic_hot(const Algebra& alg, bool in_header);
bool generic_inline(const Algebra& alg);            // the hot functions inline in the header (up to 32 coordinates)
bool mixed_inline(const Algebra& alg);              // the mixed-grade products and versor applications too
extern const char* const kernel_inline_definition;  // the kernel_inline_ macro
// emit_generic_products.cpp: the products' kernels and dispatch.
struct KernelSet {
  const char* name;
  Product product;
};
extern const KernelSet kernel_sets[6];
std::string emit_product(const Algebra& alg, const char* name, Product p);
std::string emit_product_mixed(const Algebra& alg, const char* name, Product p, const char* linkage);
std::string emit_scalar_products(const Algebra& alg);
std::string emit_versor_applications(const Algebra& alg, const char* linkage);
// emit_generic_sums.cpp: sums, sign maps, grade selection, dual, norm, versor inverse.
std::string emit_linear_functions(const Algebra& alg);
// emit_change_of_basis.cpp: to_orthogonal_<g> and to_user_<g> (a non-diagonal metric).
std::string emit_orthogonal_conversions(const Algebra& alg);
// emit_outermorphism.cpp: the om struct, make_om and the generic apply_om.
std::string emit_outermorphism(const Algebra& alg);
std::string emit_apply_om(const Algebra& alg);
// emit_exp_inverse.cpp: the generic exp and general inverse.
std::string emit_generic_exp();
std::string emit_generic_inverse(const Algebra& alg);

}  // namespace gaigen
