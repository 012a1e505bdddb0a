// The generic implementation, Gaigen 2003 style: one multivector type that
// records which grades it uses, stores only their coordinates, and at run time
// dispatches each product to a kernel per pair of grade parts. This file: the
// mv class, where each generic function goes (inline in the header or in the
// source), and the two parts' assembly; the functions themselves are in
// emit_generic_products.cpp, emit_generic_sums.cpp, emit_change_of_basis.cpp,
// emit_outermorphism.cpp and emit_exp_inverse.cpp.
#include <sstream>

#include "emit.hpp"
#include "runtime_text.hpp"

namespace gaigen {

// Kernels are always inlined where the code is optimized.
const char* const kernel_inline_definition =
    "#if defined(__GNUC__) && defined(__OPTIMIZE__)\n#define kernel_inline_ [[gnu::always_inline]] "
    "inline\n#else\n#define kernel_inline_ inline\n#endif\n";

// Whether an mv copies only its used grades. Above 16 coordinates a whole
// copy of c is a block move ('rep movs') that costs more than testing each
// grade; up to 16, a few vector moves copy it faster than the tests.
bool graded_copy(const Algebra& alg) { return alg.size() > 16; }

// The mv class and the generic functions: inline, or their declarations
// (inside a float namespace).
std::string emit_generic_interface(const Algebra& alg) {
  int n = alg.dimension();
  std::ostringstream o;
  o << "// The generic multivector: grade usage gu (bit g set = grade g stored) and\n"
       "// the coordinates in grade-major order (grade by grade, each grade's blades\n"
       "// in bitmap order), grade g at c[grade_start[g]]; the coordinates of the\n"
       "// grades not in gu are not read. Every function checks the grade usage at\n"
       "// run time and computes only on the stored grades.\n"
       "#if defined(__GNUC__) && !defined(__clang__)\n#pragma GCC diagnostic push\n"
       "#pragma GCC diagnostic ignored \"-Wmaybe-uninitialized\"   // the coordinates of grades not in gu are never "
       "read\n"
       "#pragma GCC diagnostic ignored \"-Wuninitialized\"\n#endif\n"
       "class mv {\n public:\n"
       "  static constexpr const char* name = \"mv\";\n"
       "  unsigned gu = 0;\n"
       "  F c["
    << alg.size()
    << "];\n"
       "  // Only gu is set: the coordinates of grades not in gu are never read, and\n"
       "  // zeroing all of c (as mv{} or a struct holding one did) cost a block store\n"
       "  // per temporary.\n"
       "  constexpr mv() {}\n"
       "  explicit mv(F scalar) : gu(scalar != F(0) ? 1u : 0u) { c[0] = scalar; }\n";
  if (graded_copy(alg))
    o << "  // A copy copies the used grades only: a whole copy of c was a block move\n"
         "  // per value.\n"
         "  constexpr mv(const mv& o_) : gu(o_.gu) { copy_grades_(o_); }\n"
         "  constexpr mv& operator=(const mv& o_) { gu = o_.gu; copy_grades_(o_); return *this; }\n";
  o << "  // The coordinate of a basis blade (a bitmap, see namespace blade).\n"
       "  F get(unsigned b) const {\n"
       "    const int g_ = grade_of_blade[b];\n"
       "    return (gu >> g_) & 1u ? c[grade_start[g_] + index_in_grade[b]] : F(0);\n"
       "  }\n"
       "  // The number of coordinates of the stored grades.\n"
       "  int size() const { int s_ = 0; for (int g_ = 0; g_ <= dimension; ++g_) s_ += (gu >> g_) & 1u ? "
       "grade_size[g_] : 0; return s_; }\n"
       "  explicit operator F() const { return gu & 1u ? c[0] : F(0); }\n"
       "  // To a specialized type T: T's coordinates (from_mv). Where this drops a\n"
       "  // coordinate that is not zero, it counts itself as the fallback 'lossy T'\n"
       "  // (fallback_report), so that no such loss is silent.\n"
       "  template <class T_> requires requires { T_::blades; } operator T_() const;\n"
       "  // From a full grade-major array, keeping the grades in 'grades' that have\n"
       "  // a nonzero coordinate (inline: a conversion from a specialized type folds;\n"
       "  // it copies every coordinate, so that none is left unset).\n"
       "  static mv from_full(const F* full_, unsigned grades_) {\n"
       "    mv r_;\n"
       "    for (int i_ = 0; i_ < "
    << alg.size()
    << "; ++i_) r_.c[i_] = full_[i_];\n"
       "    for (int g_ = 0; g_ <= dimension; ++g_) {\n"
       "      if (!((grades_ >> g_) & 1u)) continue;\n"
       "      bool nonzero_ = false;\n"
       "      for (int i_ = grade_start[g_]; i_ < grade_start[g_] + grade_size[g_]; ++i_) nonzero_ |= full_[i_] != "
       "F(0);\n"
       "      if (nonzero_) r_.gu |= 1u << g_;\n"
       "    }\n"
       "    return r_;\n"
       "  }\n"
       "  // The full grade-major array of the coordinates.\n"
       "  void to_full(F* full_) const {\n"
       "    for (int i_ = 0; i_ < "
    << alg.size()
    << "; ++i_) full_[i_] = (gu >> grade_of_blade[blade_at[i_]]) & 1u ? c[i_] : F(0);\n"
       "  }\n";
  if (graded_copy(alg)) {
    o << " private:\n"
         "  constexpr void copy_grades_(const mv& o_) {\n"
         "    if (std::is_constant_evaluated()) {   // a constant sets every coordinate\n"
         "      for (int i_ = 0; i_ < "
      << alg.size()
      << "; ++i_) c[i_] = o_.c[i_];\n"
         "      return;\n"
         "    }\n";
    for (int g = 0; g <= alg.dimension(); ++g)
      o << "    if ((o_.gu >> " << g << ") & 1u) for (int i_ = " << grade_start_of(alg, g) << "; i_ < "
        << grade_start_of(alg, g + 1) << "; ++i_) c[i_] = o_.c[i_];\n";
    o << "  }\n";
  }
  o << "};\n"
       "#if defined(__GNUC__) && !defined(__clang__)\n#pragma GCC diagnostic pop\n#endif\n"
       "\n";
  o << emit_outermorphism(alg);
  o << emit_orthogonal_conversions(alg);
  if (generic_inline(alg))
    o << emit_generic_hot(alg, true);
  else
    o << "mv gp(const mv& a, const mv& b);\nmv op(const mv& a, const mv& b);\nmv lc(const mv& a, const mv& b);\n"
         "mv rc(const mv& a, const mv& b);\nF sp(const mv& a, const mv& b);\nmv hip(const mv& a, const mv& b);\n"
         "mv add(const mv& a, const mv& b);\nmv sub(const mv& a, const mv& b);\nmv neg(const mv& a);\n"
         "mv scale(const mv& a, F s);\nmv reverse(const mv& a);\nmv involution(const mv& a);\nmv conjugate(const mv& "
         "a);\n"
         "mv grade(const mv& a, int g);\n"
         "mv dual(const mv& a);      // X I^-1 (throws std::domain_error for a degenerate metric)\n"
         "mv undual(const mv& a);    // X I\n"
         "mv complement(const mv& a);     // B ^ complement(B) = I for a basis blade B, metric-free\n"
         "mv uncomplement(const mv& a);   // uncomplement(complement(X)) = X\n"
         "F norm2(const mv& a);      // <X ~X>_0\n"
         "F norm(const mv& a);       // sqrt|<X ~X>_0|\n"
         "mv versor_inverse(const mv& a);\n";
  for (int g = 0; g <= n; ++g) o << "inline mv grade" << g << "(const mv& a) { return grade(a, " << g << "); }\n";
  o << "mv inverse(const mv& a);   // general inverse (throws std::domain_error if there is none)\n"
       "// V X V^-1 and V X ~V (V X V^-1 for a unit versor, V ~V = 1), grade-preserving.\n"
    << (mixed_inline(alg)
            ? emit_versor_applications(alg, "inline ")
            : "mv apply_versor(const mv& v, const mv& x);\nmv apply_unit_versor(const mv& v, const mv& x);\n")
    << "mv exp(const mv& a);       // exponential\n"
       "mv normalize(const mv& a); // V / sqrt(V ~V), a dual-number square root where I I = 0\n"
       "mv log(const mv& a);       // principal log of an even versor (NaN for any other value)\n"
       "mv sqrt(const mv& a);      // square root of an even versor (NaN for any other value)\n"
       "// the regressive product (metric-free) and the commutator product\n"
       "inline mv rp(const mv& a, const mv& b) { return uncomplement(op(complement(a), complement(b))); }\n"
       "inline mv cp(const mv& a, const mv& b) { return scale(sub(gp(a, b), gp(b, a)), F(0.5)); }\n"
       "mv apply_om(const om& M, const mv& a);   // f(X) for the outermorphism M\n"
       "inline mv to_mv(const mv& a) { return a; }\n\n";
  return o.str();
}

// Whether the generic functions' hot paths are inline in the header (see
// emit_generic_hot): up to 32 coordinates (5 dimensions), where all of a
// product's kernels stay small enough to inline at every call site; larger
// algebras keep them in the source, so that including their header stays cheap.
bool generic_inline(const Algebra& alg) { return alg.size() <= 32; }
// Whether the mixed-grade products and the versor applications are inline in
// the header too (small algebras in their own basis): a call site's wanted
// grades then reach the kernels.
bool mixed_inline(const Algebra& alg) { return alg.size() <= 16 && alg.orthogonal() == nullptr; }

// The generic functions on the hot path: the helpers, the products' kernels and
// single-grade cases, the scalar products, sums, scalings, sign maps, grade
// selection, dual and undual, norm and versor inverse. Inline in the header
// (in_header: each call site then dispatches on its own grades, and the
// compiler drops the coordinates its caller does not read), or in the source.
std::string emit_generic_hot(const Algebra& alg, bool in_header) {
  std::ostringstream o;
  o << "// ---- the generic functions"
    << (!in_header          ? ""
        : mixed_inline(alg) ? ", inline (exp, inverse and the outermorphism application are in the source)"
                            : ", inline (the mixed-grade products, exp, inverse and the\n"
                              "// versor and outermorphism applications are in the source)")
    << " ----\n"
       "// A result's coordinates of the grades it does not use stay unset.\n"
       "#if defined(__GNUC__) && !defined(__clang__)\n#pragma GCC diagnostic push\n"
       "#pragma GCC diagnostic ignored \"-Wmaybe-uninitialized\"   // the coordinates of grades not in gu are never "
       "read\n"
       "#pragma GCC diagnostic ignored \"-Wuninitialized\"\n#endif\n";
  o << "// Optimized, every kernel is inlined into its product's cases: the compiler\n"
       "// then writes a single pair's result in place"
    << (in_header ? "; and every function here into its caller.\n" : ".\n")
    << (in_header ? "#if defined(__GNUC__) && defined(__OPTIMIZE__)\n#define entry_inline_ [[gnu::always_inline]] "
                    "inline\n#else\n#define entry_inline_ inline\n#endif\n"
                  : "#define entry_inline_\n");
  o << kernel_inline_definition << runtime_text::grade_bits
    << "// The grades of 'grades' that have a nonzero coordinate in c_, grade by\n"
       "// grade with each grade's fixed range.\n"
       "inline unsigned nonzero_grades_(const F* c_, unsigned grades_) {\n"
       "  unsigned out_ = 0;\n";
  for (int g = 0; g <= alg.dimension(); ++g)
    o << "  if (((grades_ >> " << g << ") & 1u) && nonzero_range_(c_, " << grade_start_of(alg, g) << ", "
      << grade_start_of(alg, g + 1) << ")) out_ |= " << (1u << g) << "u;\n";
  o << "  return out_;\n}\n"
       "// Zeroes the grades 'grades' of c_, grade by grade with each grade's fixed\n"
       "// range (a store per coordinate; one loop over all of c_ compiled to 'rep\n"
       "// stos', whose start-up cost more than the product it served).\n"
       "inline void zero_grades_(F* c_, unsigned grades_) {\n";
  for (int g = 0; g <= alg.dimension(); ++g)
    o << "  if ((grades_ >> " << g << ") & 1u) for (int i_ = " << grade_start_of(alg, g) << "; i_ < "
      << grade_start_of(alg, g + 1) << "; ++i_) c_[i_] = F(0);\n";
  o << "}\n";
  o << "\n";
  for (const KernelSet& ks : kernel_sets)
    if (ks.product != Product::scalar) o << emit_product(alg, ks.name, ks.product);
  o << emit_scalar_products(alg);
  o << emit_linear_functions(alg);
  o << "#undef entry_inline_\n#undef kernel_inline_\n"
       "#if defined(__GNUC__) && !defined(__clang__)\n#pragma GCC diagnostic pop\n#endif\n\n";
  return o.str();
}

// The generic source (inside a float namespace): the hot functions unless the
// header has them inline, then the mixed-grade products and the rest.
std::string emit_generic_source(const Algebra& alg) {
  std::ostringstream o;
  bool orthogonal = alg.orthogonal() != nullptr;
  if (!generic_inline(alg)) o << emit_generic_hot(alg, false);
  o << "#if defined(__GNUC__) && !defined(__clang__)\n#pragma GCC diagnostic push\n"
       "#pragma GCC diagnostic ignored \"-Wmaybe-uninitialized\"   // the coordinates of grades not in gu are never "
       "read\n"
       "#pragma GCC diagnostic ignored \"-Wuninitialized\"\n#endif\n";
  if (orthogonal)
    o << "// A kernel multiplies in the orthogonal basis (see to_orthogonal in the header),\n"
         "// where a product of two basis blades is one signed, scaled blade, where that\n"
         "// costs fewer terms than the user basis, changes of basis included.\n";
  else if (!alg.orthogonal_note().empty())
    o << "// The kernels multiply in the user basis: " << alg.orthogonal_note() << ".\n";
  if (orthogonal)
    o << "// The stored grades of a in the orthogonal basis, at their grade-major places.\n"
         "void to_orthogonal_parts_(const mv& a, F* out_) {\n"
         "  for (unsigned x_ = a.gu; x_; x_ &= x_ - 1) {\n"
         "    const int g_ = lowest_grade_(x_);\n"
         "    to_orthogonal[g_](a.c + grade_start[g_], out_ + grade_start[g_]);\n"
         "  }\n}\n";
  for (const KernelSet& ks : kernel_sets)
    if (ks.product != Product::scalar && !mixed_inline(alg)) o << emit_product_mixed(alg, ks.name, ks.product, "");
  if (!mixed_inline(alg)) o << emit_versor_applications(alg, "");
  o << emit_generic_exp() << emit_apply_om(alg) << emit_generic_inverse(alg);
  o << "#if defined(__GNUC__) && !defined(__clang__)\n#pragma GCC diagnostic pop\n#endif\n";
  return o.str();
}

}  // namespace gaigen
