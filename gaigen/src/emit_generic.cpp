// The generic implementation, Gaigen 2003 style: one multivector type that
// records which grades it uses, stores only their coordinates, and at run time
// dispatches each product to a kernel per pair of grade parts.
#include <sstream>

#include <algorithm>

#include <functional>
#include <map>
#include <stdexcept>

#include "congruence.hpp"
#include "emit.hpp"
#include "expand.hpp"
#include "runtime_text.hpp"

namespace gaigen {

std::string float_namespace(const std::string& float_type) { return float_type == "float" ? "f32" : "f64"; }

std::vector<Blade> grade_major_order(const Algebra& alg) {
  std::vector<Blade> order;
  for (int g = 0; g <= alg.dimension(); ++g)
    for (Blade b : alg.blades_of_grade(g)) order.push_back(b);
  return order;
}

namespace {

struct KernelSet {
  const char* name;
  Product product;
};
const KernelSet kernel_sets[] = {
    {"gp", Product::geometric},          {"op", Product::outer},
    {"lc", Product::left_contraction},   {"rc", Product::right_contraction},
    {"sp", Product::scalar},             {"hip", Product::hestenes_inner},
};

// The terms of the product of two basis blades, in the user basis or in the
// orthogonal basis o.
std::vector<BladeTerm> blade_terms(const Algebra& alg, const OrthogonalBasis* o, Product p, Blade a, Blade b) {
  std::vector<BladeTerm> out;
  if (o) {
    if (auto t = orthogonal_blade_product(*o, p, a, b)) out.push_back(*t);
  } else {
    for (const auto& [blade, c] : alg.product(p, a, b)) out.push_back(BladeTerm{blade, {c}});
  }
  return out;
}

// The grade-major index of the first blade of grade g.
int grade_start_of(const Algebra& alg, int g) {
  int s = 0;
  for (int h = 0; h < g; ++h) s += int(alg.blades_of_grade(h).size());
  return s;
}

// A positive coefficient as a C++ factor: "" for 1, "m*" else (an integer
// exactly, a fraction in F).
std::string factor_text(const Rational& m) {
  return m == Rational(1) ? "" : (m.den() == 1 ? m.to_cpp() : m.to_cpp_float()) + "*";
}

// The terms of the product of the grade-r part of A and the grade-s part of
// B, in the user basis or (given o) the orthogonal one: per result coordinate
// (its grade-major index) the sum "c*A[i]*B[j] + ...", with A and B indexed
// in grade-major order too.
struct PairTerms {
  std::map<int, std::string> terms;
  unsigned grades = 0;   // the result grades that have a term
  size_t count = 0;      // the number of terms
};
PairTerms pair_terms(const Algebra& alg, const OrthogonalBasis* o, Product p, int r, int s, const std::string& A,
                     const std::string& B) {
  std::vector<Blade> order = grade_major_order(alg);
  std::vector<int> index(alg.size());
  for (size_t i = 0; i < order.size(); ++i) index[order[i]] = int(i);
  PairTerms out;
  for (Blade x : alg.blades_of_grade(r))
    for (Blade y : alg.blades_of_grade(s))
      for (const BladeTerm& bt : blade_terms(alg, o, p, x, y)) {
        std::string& t = out.terms[index[bt.blade]];
        const Rational& c = bt.factors[0];
        bool negative = c < Rational(0);
        std::string factor = factor_text(negative ? -c : c);
        for (size_t k = 1; k < bt.factors.size(); ++k) factor += bt.factors[k].to_cpp_float() + "*";
        std::string term = factor + A + "[" + std::to_string(index[x]) + "]*" + B + "[" + std::to_string(index[y]) + "]";
        t += t.empty() ? (negative ? "-" : "") + term : (negative ? " - " : " + ") + term;
        out.grades |= 1u << grade_of(bt.blade);
        ++out.count;
      }
  return out;
}

// y = m x, straight-line, for one grade's change of basis.
std::string matrix_function(const std::string& name, const Matrix& m) {
  std::string body = "inline void " + name + "(const F* x, F* y) {\n";
  Variables v;
  for (size_t j = 0; j < m.size(); ++j) v.add("x[" + std::to_string(j) + "]");
  for (size_t i = 0; i < m.size(); ++i) {
    Poly row;
    for (size_t j = 0; j < m.size(); ++j) add_to(row, variable_poly(int(j), m[i][j]));
    body += "  y[" + std::to_string(i) + "] = " + to_cpp(row, v) + ";\n";
  }
  return body + "}\n";
}

}  // namespace

// The changes of basis between the user basis and the orthogonal one, grade
// by grade (for a non-diagonal metric; see congruence.hpp).
std::string emit_orthogonal_conversions(const Algebra& alg) {
  const OrthogonalBasis* o = alg.orthogonal();
  if (!o) return "";
  std::ostringstream out;
  int n = alg.dimension();
  out << "// The orthogonal basis f_k = sum_i T[i][k] e_i of this metric (T^T G T = D by\n"
         "// congruence): f_k . f_k =";
  for (const Rational& d : o->congruence.squares) out << " " << d.to_string();
  out << ".\n// to_orthogonal_<g> maps the grade-g coordinates (bitmap order) from the user\n"
         "// basis to the f basis (the outermorphism of T^-1), to_user_<g> back (of T).\n";
  for (int g = 0; g <= n; ++g)
    out << matrix_function("to_orthogonal_" + std::to_string(g), o->to_orthogonal[g])
        << matrix_function("to_user_" + std::to_string(g), o->to_user[g]);
  auto table = [&](const char* name) {
    out << "inline void (*const " << name << "[])(const F*, F*) = {";
    for (int g = 0; g <= n; ++g) out << (g ? ", " : "") << name << "_" << g;
    out << "};\n";
  };
  table("to_orthogonal");
  table("to_user");
  return out.str() + "\n";
}

// The outermorphism struct: per grade k the matrix of f on the grade-k
// blades, and make_om, which builds them from the images of the basis
// vectors by f(e_j ^ B) = f(e_j) ^ f(B), staged grade by grade.
std::string emit_outermorphism(const Algebra& alg) {
  int n = alg.dimension();
  std::ostringstream o;
  o << "// An outermorphism f: g<k>[row][column] is the row-blade coordinate of the\n"
       "// image of the column blade, for the grade-k blades in bitmap order.\n"
       "struct om {\n";
  for (int g = 1; g <= n; ++g) {
    size_t k = alg.blades_of_grade(g).size();
    o << "  F g" << g << "[" << k << "][" << k << "];\n";
  }
  o << "};\n\n";
  o << "// The outermorphism of the linear map with m[i][j] = the " << alg.basis_names()[0]
    << "..-coordinate i of f(basis vector j).\n";
  o << "inline om make_om(const F (&m)[" << n << "][" << n << "]) {\n  om M;\n";
  o << "  for (int i = 0; i < " << n << "; ++i)\n    for (int j = 0; j < " << n << "; ++j) M.g1[i][j] = m[i][j];\n";
  for (int g = 2; g <= n; ++g) {
    std::vector<Blade> blades = alg.blades_of_grade(g), lower = alg.blades_of_grade(g - 1);
    for (size_t c = 0; c < blades.size(); ++c) {
      Blade b = blades[c];
      int j = __builtin_ctz(b);
      Blade rest = b & ~(1u << j);
      size_t rc = std::find(lower.begin(), lower.end(), rest) - lower.begin();
      Variables v;
      SymMV image_j, image_rest;
      for (int i = 0; i < n; ++i) image_j[1u << i] = variable_poly(v.add("m[" + std::to_string(i) + "][" + std::to_string(j) + "]"));
      for (size_t r = 0; r < lower.size(); ++r)
        image_rest[lower[r]] = variable_poly(v.add("M.g" + std::to_string(g - 1) + "[" + std::to_string(r) + "][" + std::to_string(rc) + "]"));
      SymMV image = product(alg, Product::outer, image_j, image_rest);
      for (size_t r = 0; r < blades.size(); ++r) {
        auto it = image.find(blades[r]);
        o << "  M.g" << g << "[" << r << "][" << c << "] = " << (it == image.end() ? std::string("F(0)") : to_cpp(it->second, v)) << ";\n";
      }
    }
  }
  o << "  return M;\n}\n\n";
  return o.str();
}

// Whether the generic functions' hot paths are inline in the header (see
// emit_generic_hot): up to 32 coordinates (5 dimensions), where all of a
// product's kernels stay small enough to inline at every call site; larger
// algebras keep them in the source, so that including their header stays cheap.
bool generic_inline(const Algebra& alg);
bool mixed_inline(const Algebra& alg);
std::string emit_generic_hot(const Algebra& alg, bool in_header);

std::string emit_versor_applications(const Algebra& alg, const char* linkage);
// Kernels are always inlined where the code is optimized.
const char* const kernel_inline_definition =
    "#if defined(__GNUC__) && defined(__OPTIMIZE__)\n#define kernel_inline_ [[gnu::always_inline]] inline\n#else\n#define kernel_inline_ inline\n#endif\n";

// Whether an mv copies only its used grades. Above 16 coordinates a whole
// copy of c is a block move ('rep movs', 264 bytes for c3ga) that cost more
// than the grade tests: measured on the paper's scene without BSP, the
// graded copy made 5dga generic 8% faster, and 3dga and 4dga (8 and 16
// coordinates, copied by a few vector moves) 3% slower.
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
       "#pragma GCC diagnostic ignored \"-Wmaybe-uninitialized\"   // the coordinates of grades not in gu are never read\n"
       "#pragma GCC diagnostic ignored \"-Wuninitialized\"\n#endif\n"
       "class mv {\n public:\n"
       "  static constexpr const char* name = \"mv\";\n"
       "  unsigned gu = 0;\n"
       "  F c[" << alg.size() << "];\n"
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
       "  int size() const { int s_ = 0; for (int g_ = 0; g_ <= dimension; ++g_) s_ += (gu >> g_) & 1u ? grade_size[g_] : 0; return s_; }\n"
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
       "    for (int i_ = 0; i_ < " << alg.size() << "; ++i_) r_.c[i_] = full_[i_];\n"
       "    for (int g_ = 0; g_ <= dimension; ++g_) {\n"
       "      if (!((grades_ >> g_) & 1u)) continue;\n"
       "      bool nonzero_ = false;\n"
       "      for (int i_ = grade_start[g_]; i_ < grade_start[g_] + grade_size[g_]; ++i_) nonzero_ |= full_[i_] != F(0);\n"
       "      if (nonzero_) r_.gu |= 1u << g_;\n"
       "    }\n"
       "    return r_;\n"
       "  }\n"
       "  // The full grade-major array of the coordinates.\n"
       "  void to_full(F* full_) const {\n"
       "    for (int i_ = 0; i_ < " << alg.size() << "; ++i_) full_[i_] = (gu >> grade_of_blade[blade_at[i_]]) & 1u ? c[i_] : F(0);\n"
       "  }\n";
  if (graded_copy(alg)) {
    o << " private:\n"
         "  constexpr void copy_grades_(const mv& o_) {\n"
         "    if (std::is_constant_evaluated()) {   // a constant sets every coordinate\n"
         "      for (int i_ = 0; i_ < " << alg.size() << "; ++i_) c[i_] = o_.c[i_];\n"
         "      return;\n"
         "    }\n";
    for (int g = 0; g <= alg.dimension(); ++g)
      o << "    if ((o_.gu >> " << g << ") & 1u) for (int i_ = " << grade_start_of(alg, g) << "; i_ < " << grade_start_of(alg, g + 1)
        << "; ++i_) c[i_] = o_.c[i_];\n";
    o << "  }\n";
  }
  o << "};\n"
       "#if defined(__GNUC__) && !defined(__clang__)\n#pragma GCC diagnostic pop\n#endif\n" "\n";
  o << emit_outermorphism(alg);
  o << emit_orthogonal_conversions(alg);
  if (generic_inline(alg)) o << emit_generic_hot(alg, true);
  else
    o << "mv gp(const mv& a, const mv& b);\nmv op(const mv& a, const mv& b);\nmv lc(const mv& a, const mv& b);\n"
         "mv rc(const mv& a, const mv& b);\nF sp(const mv& a, const mv& b);\nmv hip(const mv& a, const mv& b);\n"
         "mv add(const mv& a, const mv& b);\nmv sub(const mv& a, const mv& b);\nmv neg(const mv& a);\n"
         "mv scale(const mv& a, F s);\nmv reverse(const mv& a);\nmv involution(const mv& a);\nmv conjugate(const mv& a);\n"
         "mv grade(const mv& a, int g);\n"
         "mv dual(const mv& a);      // X I^-1 (throws std::domain_error for a degenerate metric)\n"
         "mv undual(const mv& a);    // X I\n"
         "F norm2(const mv& a);      // <X ~X>_0\n"
         "F norm(const mv& a);       // sqrt|<X ~X>_0|\n"
         "mv versor_inverse(const mv& a);\n";
  for (int g = 0; g <= n; ++g) o << "inline mv grade" << g << "(const mv& a) { return grade(a, " << g << "); }\n";
  o << "mv inverse(const mv& a);   // general inverse (throws std::domain_error if there is none)\n"
       "// V X V^-1 and V X ~V (V X V^-1 for a unit versor, V ~V = 1), grade-preserving.\n"
    << (mixed_inline(alg) ? emit_versor_applications(alg, "inline ")
                          : "mv apply_versor(const mv& v, const mv& x);\nmv apply_unit_versor(const mv& v, const mv& x);\n")
    << "mv exp(const mv& a);       // exp of a 2-blade\n"
       "mv apply_om(const om& M, const mv& a);   // f(X) for the outermorphism M\n"
       "inline mv to_mv(const mv& a) { return a; }\n\n";
  return o.str();
}

namespace {

// The grades of an algebra's coordinates, each grade's grade-major range.
struct GradeRange {
  int begin, end;
};
GradeRange grade_range(const Algebra& alg, int g) {
  int s = grade_start_of(alg, g);
  return {s, s + int(alg.blades_of_grade(g).size())};
}
// The locals x<i>_ that hold a grade's new coordinates, as arguments.
std::string locals_of(const GradeRange& gr) {
  std::string t;
  for (int i = gr.begin; i < gr.end; ++i) t += (t.empty() ? "x" : ", x") + std::to_string(i) + "_";
  return t;
}
// Coordinate i computed into its local x<i>_ and stored at out[i]: the grade
// usage is then decided from the locals (nonzero_values_), not read back.
std::string stored_local(const std::string& out, int i, const std::string& rhs) {
  std::string x = "x" + std::to_string(i) + "_";
  return "const F " + x + " = " + (rhs.empty() ? "F(0)" : rhs) + "; " + out + "[" + std::to_string(i) + "] = " + x + ";";
}

// One product's kernels, per pair of grade parts (r, s): its terms in the
// basis where they cost less (the orthogonal basis when its terms plus the
// changes of basis of the two parts and of the result grades are fewer than
// the user basis's terms).
struct PairKernel {
  bool orthogonal = false;
  PairTerms terms;   // on A = the a-side array, B = the b-side array
};

std::vector<std::vector<PairKernel>> product_kernels(const Algebra& alg, Product p) {
  int n = alg.dimension();
  const OrthogonalBasis* o = alg.orthogonal();
  std::vector<std::vector<PairKernel>> k(n + 1, std::vector<PairKernel>(n + 1));
  for (int r = 0; r <= n; ++r)
    for (int s = 0; s <= n; ++s) {
      PairKernel& pk = k[r][s];
      pk.terms = pair_terms(alg, nullptr, p, r, s, "A", "B");
      if (!o || pk.terms.count == 0) continue;
      PairTerms ot = pair_terms(alg, o, p, r, s, "A", "B");
      size_t cost = ot.count + nonzeros(o->to_orthogonal[r]) + nonzeros(o->to_orthogonal[s]);
      for (int t = 0; t <= n; ++t)
        if (ot.grades & (1u << t)) cost += nonzeros(o->to_user[t]);
      if (cost < pk.terms.count) pk = PairKernel{true, ot};
    }
  return k;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

// The terms of a pair kernel's coordinate i, on arrays A and B; empty where
// the kernel has none.
std::string coordinate_terms(const PairTerms& pt, int i, const std::string& A, const std::string& B) {
  auto it = pt.terms.find(i);
  return it == pt.terms.end() ? "" : replace_all(replace_all(it->second, "A[", A + "["), "B[", B + "[");
}

// The statements r_[i] += terms of a pair kernel for result grade t, on a_ and b_.
std::string kernel_lines(const Algebra& alg, const PairTerms& pt, int t, const std::string& indent) {
  std::vector<Blade> order = grade_major_order(alg);
  std::string body;
  for (size_t i = 0; i < order.size(); ++i) {
    std::string rhs = grade_of(order[i]) == t ? coordinate_terms(pt, int(i), "a_", "b_") : "";
    if (!rhs.empty()) body += indent + "r_[" + std::to_string(i) + "] += " + rhs + ";\n";
  }
  return body;
}

std::string grade_mask_text(unsigned grades) { return std::to_string(grades) + "u"; }

std::string emit_product_mixed(const Algebra& alg, const char* name, Product p, const char* linkage);

// One product's kernels and its function p_(a, b, want_): the grades in want_
// of a p b. Single grade parts (the common case) take one case of a switch with
// the kernel straight-line into the result (in the user basis, its terms into
// locals whose bits decide the grade usage: reading the stored coordinates
// back cost 9-17% of a single-grade product); mixed grades go to p_mixed_
// (emit_product_mixed: here, where mixed_inline, else in the source), which
// accumulates kernel by kernel. Either way the grades that came out zero are
// dropped.
std::string emit_product(const Algebra& alg, const char* name, Product p) {
  int n = alg.dimension();
  auto k = product_kernels(alg, p);
  std::vector<Blade> order = grade_major_order(alg);
  std::ostringstream o;
  // The kernels: r_ += a_ p b_ for the grade parts (r, s), the result grades in want_.
  for (int r = 0; r <= n; ++r)
    for (int s = 0; s <= n; ++s) {
      const PairKernel& pk = k[r][s];
      if (!pk.terms.grades) continue;
      o << "kernel_inline_ void " << name << "_" << r << "_" << s << "_(const F* __restrict a_, const F* __restrict b_, F* __restrict r_, unsigned want_) {"
        << (pk.orthogonal ? "   // orthogonal basis" : "") << "\n";
      for (int t = 0; t <= n; ++t)
        if (pk.terms.grades & (1u << t))
          o << "  if ((want_ >> " << t << ") & 1u) {\n" << kernel_lines(alg, pk.terms, t, "    ") << "  }\n";
      o << "}\n";
      if (pk.orthogonal) continue;
      // The single-grade case's kernel (user basis): r_ = a_ p b_, each
      // coordinate computed into a local and stored; returns the grades whose
      // locals are not all +-0 (nothing read back from r_). A function of its
      // own, so that unoptimized builds keep one case's locals on the stack.
      o << "kernel_inline_ unsigned " << name << "_" << r << "_" << s << "_set_(const F* __restrict a_, const F* __restrict b_, F* __restrict r_, unsigned want_) {\n"
           "  unsigned gu_ = 0u;\n";
      for (int t = 0; t <= n; ++t) {
        if (!(pk.terms.grades & (1u << t))) continue;
        const GradeRange gr = grade_range(alg, t);
        o << "  if ((want_ >> " << t << ") & 1u) {\n";
        for (int i = gr.begin; i < gr.end; ++i) o << "    " << stored_local("r_", i, coordinate_terms(pk.terms, i, "a_", "b_")) << "\n";
        o << "    if (nonzero_values_(" << locals_of(gr) << ")) gu_ |= " << (1u << t) << "u;\n  }\n";
      }
      o << "  return gu_;\n}\n";
    }
  if (mixed_inline(alg)) o << emit_product_mixed(alg, name, p, "entry_inline_ ");
  else o << "mv " << name << "_mixed_(const mv& a, const mv& b, unsigned want_);   // more than one grade part\n";
  o << "// The grades in wanted_ (Want_) or all grades of a " << name << " b.\n"
       "template <bool Want_> entry_inline_ mv " << name << "_(const mv& a, const mv& b, unsigned wanted_) {\n"
       "  const unsigned want_ = Want_ ? wanted_ : ~0u;\n"
       "  mv r_;\n"
       "  const unsigned ga_ = a.gu, gb_ = b.gu;\n"
       "  if (!ga_ || !gb_) return r_;\n"
       "  if ((ga_ & (ga_ - 1)) || (gb_ & (gb_ - 1))) {   // (r_ returned everywhere: no copy of the result)\n"
       "    r_ = " << name << "_mixed_(a, b, want_);\n"
       "    return r_;\n"
       "  }\n"
       "  {   // one grade part each\n"
       "    switch (lowest_grade_(ga_) * " << n + 1 << " + lowest_grade_(gb_)) {\n";
  for (int r = 0; r <= n; ++r)
    for (int s = 0; s <= n; ++s) {
      const PairKernel& pk = k[r][s];
      if (!pk.terms.grades) continue;
      o << "      case " << r * (n + 1) + s << ": {\n";
      if (!pk.orthogonal) {
        o << "        r_.gu = " << name << "_" << r << "_" << s << "_set_(a.c, b.c, r_.c, want_);\n        return r_;\n      }\n";
        continue;
      }
      // In the orthogonal basis: the parts converted in, the kernel, the result
      // converted out and its grades tested.
      o << "        F xa_[" << alg.size() << "], xb_[" << alg.size() << "], o_[" << alg.size() << "];\n"
          << "        to_orthogonal_" << r << "(a.c + " << grade_start_of(alg, r) << ", xa_ + " << grade_start_of(alg, r) << ");\n"
          << "        to_orthogonal_" << s << "(b.c + " << grade_start_of(alg, s) << ", xb_ + " << grade_start_of(alg, s) << ");\n";
      // The result starts at -0 where a term comes (-0 + x is x exactly, so the
      // compiler folds the first addition away), at 0 elsewhere.
      for (int t = 0; t <= n; ++t) {
        if (!(pk.terms.grades & (1u << t))) continue;
        o << "        if ((want_ >> " << t << ") & 1u) {";
        for (size_t i = 0; i < order.size(); ++i)
          if (grade_of(order[i]) == t)
            o << " o_[" << i << "] = " << (pk.terms.terms.count(int(i)) ? "-F(0)" : "F(0)") << ";";
        o << " }\n";
      }
      o << "        " << name << "_" << r << "_" << s << "_(xa_, xb_, o_, want_);\n";
      for (int t = 0; t <= n; ++t)
        if (pk.terms.grades & (1u << t))
          o << "        if ((want_ >> " << t << ") & 1u) to_user_" << t << "(o_ + " << grade_start_of(alg, t) << ", r_.c + "
            << grade_start_of(alg, t) << ");\n";
      o << "        r_.gu = 0u";
      for (int t = 0; t <= n; ++t)
        if (pk.terms.grades & (1u << t))
          o << " | (((want_ >> " << t << ") & 1u) && nonzero_range_(r_.c, " << grade_start_of(alg, t) << ", "
            << grade_start_of(alg, t) + int(alg.blades_of_grade(t).size()) << ") ? " << (1u << t) << "u : 0u)";
      o << ";\n        return r_;\n      }\n";
    }
  o << "      default: return r_;\n    }\n  }\n}\n";
  o << "entry_inline_ mv " << name << "(const mv& a, const mv& b) { return " << name << "_<false>(a, b, ~0u); }\n\n";
  return o.str();
}

// The mixed-grade path of a product (see emit_product): its result grades per
// pair of grade parts, and p_mixed_(a, b, want_).
std::string emit_product_mixed(const Algebra& alg, const char* name, Product p, const char* linkage) {
  int n = alg.dimension();
  auto k = product_kernels(alg, p);
  bool any_orthogonal = false;
  for (int r = 0; r <= n; ++r)
    for (int s = 0; s <= n; ++s) any_orthogonal |= k[r][s].orthogonal;
  std::ostringstream o;
  std::string user_table, orthogonal_table;
  for (int r = 0; r <= n; ++r) {
    user_table += "{";
    orthogonal_table += "{";
    for (int s = 0; s <= n; ++s) {
      user_table += grade_mask_text(k[r][s].orthogonal ? 0 : k[r][s].terms.grades) + (s < n ? ", " : "");
      orthogonal_table += grade_mask_text(k[r][s].orthogonal ? k[r][s].terms.grades : 0) + (s < n ? ", " : "");
    }
    user_table += r < n ? "}, " : "}";
    orthogonal_table += r < n ? "}, " : "}";
  }
  o << "// " << name << ": the result grades of each pair of grade parts (user basis";
  o << (any_orthogonal ? "; orthogonal basis" : "") << ").\n";
  o << "constexpr unsigned " << name << "_user_grades_[" << n + 1 << "][" << n + 1 << "] = {" << user_table << "};\n";
  if (any_orthogonal)
    o << "constexpr unsigned " << name << "_orthogonal_grades_[" << n + 1 << "][" << n + 1 << "] = {" << orthogonal_table << "};\n";
  o << linkage << "mv " << name << "_mixed_(const mv& a, const mv& b, unsigned want_) {\n"
       "  mv r_;\n"
       "  const unsigned ga_ = a.gu, gb_ = b.gu;\n";
  o << "  unsigned touched_ = 0" << (any_orthogonal ? ", touched_o_ = 0" : "") << ";\n"
       "  for (unsigned x_ = ga_; x_; x_ &= x_ - 1)\n"
       "    for (unsigned y_ = gb_; y_; y_ &= y_ - 1) {\n"
       "      touched_ |= " << name << "_user_grades_[lowest_grade_(x_)][lowest_grade_(y_)];\n";
  if (any_orthogonal)
    o << "      touched_o_ |= " << name << "_orthogonal_grades_[lowest_grade_(x_)][lowest_grade_(y_)];\n";
  o << "    }\n  touched_ &= want_;\n";
  if (any_orthogonal)
    o << "  touched_o_ &= want_;\n"
         "  F xa_[" << alg.size() << "], xb_[" << alg.size() << "], o_[" << alg.size() << "];\n"
         "  if (touched_o_) {\n"
         "    to_orthogonal_parts_(a, xa_);\n    to_orthogonal_parts_(b, xb_);\n"
         "    zero_grades_(o_, touched_o_);\n  }\n"
         "  zero_grades_(r_.c, touched_ | touched_o_);\n";
  else
    o << "  zero_grades_(r_.c, touched_);\n";
  o << "  for (unsigned x_ = ga_; x_; x_ &= x_ - 1)\n"
       "    for (unsigned y_ = gb_; y_; y_ &= y_ - 1) {\n"
       "      switch (lowest_grade_(x_) * " << n + 1 << " + lowest_grade_(y_)) {\n";
  for (int r = 0; r <= n; ++r)
    for (int s = 0; s <= n; ++s) {
      const PairKernel& pk = k[r][s];
      if (!pk.terms.grades) continue;
      o << "        case " << r * (n + 1) + s << ": " << name << "_" << r << "_" << s << "_("
        << (pk.orthogonal ? "xa_, xb_, o_" : "a.c, b.c, r_.c") << ", want_); break;\n";
    }
  o << "        default: break;\n      }\n    }\n";
  if (any_orthogonal)
    o << "  for (unsigned x_ = touched_o_; x_; x_ &= x_ - 1) {\n"
         "    const int t_ = lowest_grade_(x_);\n"
         "    F u_[" << alg.size() << "];\n"
         "    to_user[t_](o_ + grade_start[t_], u_);\n"
         "    for (int i_ = 0; i_ < grade_size[t_]; ++i_) r_.c[grade_start[t_] + i_] += u_[i_];\n"
         "  }\n"
         "  r_.gu = nonzero_grades_(r_.c, touched_ | touched_o_);\n";
  else
    o << "  r_.gu = nonzero_grades_(r_.c, touched_);\n";
  o << "  return r_;\n}\n\n";
  return o.str();
}

// sp(a, b) and norm2(a) = <a ~a>_0: the sum over the common grades of the
// scalar kernels, straight into an F. <A_r B_s>_0 is zero unless r = s.
std::string emit_scalar_products(const Algebra& alg) {
  int n = alg.dimension();
  auto k = product_kernels(alg, Product::scalar);
  for (int r = 0; r <= n; ++r)
    for (int s = 0; s <= n; ++s)
      if (r != s && k[r][s].terms.count) throw std::logic_error("a scalar product of different grades");
  std::ostringstream o;
  auto body = [&](bool norm) {
    std::string text = "  F s_ = F(0);\n  const unsigned x_ = " + std::string(norm ? "a.gu" : "a.gu & b.gu") + ";\n";
    for (int g = 0; g <= n; ++g) {
      const PairKernel& pk = k[g][g];
      auto it = pk.terms.terms.find(0);
      if (it == pk.terms.terms.end()) continue;
      std::string sign = norm && reverse_sign(g) < 0 ? "-" : "";
      std::string start = std::to_string(grade_start_of(alg, g));
      text += "  if ((x_ >> " + std::to_string(g) + ") & 1u) {\n";
      std::string A = "a.c", B = norm ? "a.c" : "b.c";
      if (pk.orthogonal) {
        text += "    F xa_[" + std::to_string(alg.size()) + "], xb_[" + std::to_string(alg.size()) + "];\n";
        text += "    to_orthogonal_" + std::to_string(g) + "(a.c + " + start + ", xa_ + " + start + ");\n";
        text += "    to_orthogonal_" + std::to_string(g) + "(" + B + " + " + start + ", xb_ + " + start + ");\n";
        A = "xa_";
        B = "xb_";
      }
      text += "    s_ " + std::string(sign.empty() ? "+=" : "-=") + " " +
              replace_all(replace_all(it->second, "A[", A + "["), "B[", B + "[") + ";\n  }\n";
    }
    return text + "  return s_;\n";
  };
  o << "entry_inline_ F sp(const mv& a, const mv& b) {\n" << body(false) << "}\n";
  o << "entry_inline_ F norm2(const mv& a) {\n" << body(true) << "}\n";
  return o.str();
}

}  // namespace

namespace {

// c x as one term of a sum: signed, with " + " or " - " unless it is the first.
std::string scaled_term(const Rational& c, const std::string& x, bool first) {
  bool negative = c < Rational(0);
  return (first ? (negative ? "-" : "") : (negative ? " - " : " + ")) + factor_text(negative ? -c : c) + x;
}

// The coordinate-wise functions below (dual and undual, sums, grade maps, and
// the scalar products above) test each grade's bit in turn rather than loop
// over the set bits: in such a loop GCC moved the stores out of it, behind a
// flag per grade, and a scaling of one grade cost about 70 instructions.

// f(a) = a lc K for a constant multiple K = k I of the pseudoscalar (dual: K = I^-1,
// undual: K = I), grade by grade: each grade g of a goes to grade n - g, its
// coefficients the exact products of the basis blades with K.
std::string emit_pseudoscalar_contraction(const Algebra& alg, const std::string& name, const BladeSum& K) {
  int n = alg.dimension();
  std::vector<Blade> order = grade_major_order(alg);
  std::vector<int> index(alg.size());
  for (size_t i = 0; i < order.size(); ++i) index[order[i]] = int(i);
  std::ostringstream o;
  o << "entry_inline_ mv " << name << "(const mv& a) {\n  mv r_;\n  const unsigned x_ = a.gu;\n";
  for (int g = 0; g <= n; ++g) {
    std::map<int, std::map<int, Rational>> terms;   // result coordinate -> a's coordinate -> coefficient
    for (Blade x : alg.blades_of_grade(g))
      for (const auto& [y, cy] : K)
        for (const auto& [blade, c] : alg.product(Product::left_contraction, x, y)) {
          if (grade_of(blade) != n - g) throw std::logic_error("a contraction with the pseudoscalar left grade n - g");
          Rational& t = terms[index[blade]][index[x]];
          t = t + c * cy;
        }
    GradeRange out = grade_range(alg, n - g);
    o << "  if ((x_ >> " << g << ") & 1u) {";
    for (int i = out.begin; i < out.end; ++i) {
      std::string rhs;
      if (terms.count(i))
        for (const auto& [j, c] : terms[i])
          if (!c.is_zero()) rhs += scaled_term(c, "a.c[" + std::to_string(j) + "]", rhs.empty());
      o << " " << stored_local("r_.c", i, rhs);
    }
    o << "\n    if (nonzero_values_(" << locals_of(out) << ")) r_.gu |= " << (1u << (n - g)) << "u;\n  }\n";
  }
  o << "  return r_;\n}\n";
  return o.str();
}

// a + b or a - b, grade by grade: a grade of one only is copied (negated for
// b in a - b), a grade of both summed and kept if it is not zero (tested on
// the sums, not on the stored coordinates read back).
std::string emit_sum(const Algebra& alg, const std::string& name, bool minus) {
  int n = alg.dimension();
  std::ostringstream o;
  o << "entry_inline_ mv " << name << "(const mv& a, const mv& b) {\n  mv r_;\n  const unsigned x_ = a.gu | b.gu;\n";
  for (int g = 0; g <= n; ++g) {
    GradeRange gr = grade_range(alg, g);
    std::string bit = std::to_string(1u << g) + "u";
    auto each = [&](const std::string& f, bool local) {
      std::string t;
      for (int i = gr.begin; i < gr.end; ++i) {
        std::string k = std::to_string(i);
        t += " " + (local ? stored_local("r_.c", i, replace_all(f, "#", k)) : "r_.c[" + k + "] = " + replace_all(f, "#", k) + ";");
      }
      return t;
    };
    o << "  if (x_ & " << bit << ") {\n"
      << "    if (!(b.gu & " << bit << ")) {" << each("a.c[#]", false) << " r_.gu |= " << bit << "; }\n"
      << "    else if (!(a.gu & " << bit << ")) {" << each(minus ? "-b.c[#]" : "b.c[#]", false) << " r_.gu |= " << bit << "; }\n"
      << "    else {" << each(minus ? "a.c[#] - b.c[#]" : "a.c[#] + b.c[#]", true) << "\n"
      << "      if (nonzero_values_(" << locals_of(gr) << ")) r_.gu |= " << bit << ";\n    }\n"
      << "  }\n";
  }
  o << "  return r_;\n}\n";
  return o.str();
}

// A coordinate-wise map of a, grade by grade: f(x) with x "a.c[i]" written #,
// given the grade.
std::string emit_grade_map(const Algebra& alg, const std::string& signature, const std::string& before,
                           const std::function<std::string(int)>& f) {
  int n = alg.dimension();
  std::ostringstream o;
  o << "entry_inline_ mv " << signature << " {\n  mv r_;\n" << before << "  const unsigned x_ = a.gu;\n  r_.gu = x_;\n";
  for (int g = 0; g <= n; ++g) {
    GradeRange gr = grade_range(alg, g);
    o << "  if ((x_ >> " << g << ") & 1u) {";
    for (int i = gr.begin; i < gr.end; ++i) o << " r_.c[" << i << "] = " << replace_all(f(g), "#", "a.c[" + std::to_string(i) + "]") << ";";
    o << " }\n";
  }
  o << "  return r_;\n}\n";
  return o.str();
}

}  // namespace

// apply_versor and apply_unit_versor, V X W on the grades of X with W = ~V /
// <V ~V>_0 or ~V. Where V and X are one grade part each (r and s) and every
// kernel on the way is in the user basis, the sandwich kernel sandwich_r_s_:
// V X into locals, then (V X) W accumulated kernel by kernel into grade s,
// with no intermediate multivector, dispatch or grade test between the two
// products. Elsewhere, the two generic products.
std::string emit_versor_applications(const Algebra& alg, const char* linkage) {
  int n = alg.dimension();
  auto k = product_kernels(alg, Product::geometric);
  std::ostringstream o, cases;
  o << kernel_inline_definition;
  for (int r = 0; r <= n; ++r)
    for (int s = 0; s <= n; ++s) {
      const PairKernel& first = k[r][s];
      if (!first.terms.grades || first.orthogonal) continue;
      // the second product's kernels (t, r) that reach grade s
      std::vector<int> second;
      bool user_basis = true;
      for (int t = 0; t <= n; ++t)
        if ((first.terms.grades >> t) & 1u && (k[t][r].terms.grades >> s) & 1u) {
          second.push_back(t);
          user_basis &= !k[t][r].orthogonal;
        }
      if (!user_basis) continue;
      if (second.empty()) {   // no term reaches grade s (a degenerate metric): zero
        cases << "      case " << r * (n + 1) + s << ": return r_;\n";
        continue;
      }
      std::string rs = std::to_string(r) + "_" + std::to_string(s);
      GradeRange gv = grade_range(alg, r), gx = grade_range(alg, s);
      o << "kernel_inline_ unsigned sandwich_" << rs << "_(const F* __restrict v_, const F* __restrict x_, F k_, F* __restrict r_) {\n"
           "  F t_[" << alg.size() << "], w_[" << alg.size() << "];\n"
           "  const unsigned gt_ = gp_" << rs << "_set_(v_, x_, t_, ~0u);   // V X\n";
      for (int i = gv.begin; i < gv.end; ++i) o << "  w_[" << i << "] = v_[" << i << "] * k_;\n";
      // -0 + x is x exactly: a single contribution is stored as computed
      for (int i = gx.begin; i < gx.end; ++i) o << "  r_[" << i << "] = -F(0);\n";
      for (int t : second)
        o << "  if (gt_ & " << (1u << t) << "u) gp_" << t << "_" << r << "_(t_, w_, r_, " << (1u << s) << "u);\n";
      o << "  return nonzero_grades_(r_, " << (1u << s) << "u);\n}\n";
      cases << "      case " << r * (n + 1) + s << ": r_.gu = sandwich_" << rs << "_(v.c, x.c, F(" << reverse_sign(r)
            << ")#, r_.c); return r_;\n";
    }
  o << "#undef kernel_inline_\n";
  // W_r = k V_r: k the sign of the reverse on grade r, over <V ~V>_0 for apply_versor
  auto function = [&](const std::string& name, bool inverse, const std::string& general) {
    o << linkage << "mv " << name << "(const mv& v, const mv& x) {\n"
         "  const unsigned gv_ = v.gu, gx_ = x.gu;\n"
         "  if (gv_ && gx_ && !(gv_ & (gv_ - 1)) && !(gx_ & (gx_ - 1))) {   // one grade part each\n"
         "    mv r_;\n"
      << (inverse ? "    const F inverse_norm2_ = F(1) / norm2(v);\n"
                    "    if (inverse_norm2_ == F(0)) return r_;   // as scale(~V, 0)\n"
                  : "")
      << "    switch (lowest_grade_(gv_) * " << n + 1 << " + lowest_grade_(gx_)) {\n"
      << replace_all(cases.str(), "#", inverse ? " * inverse_norm2_" : "")
      << "      default: break;\n    }\n  }\n"
         "  return " << general << ";\n}\n";
  };
  o << "// Only the grades of x are computed in the second product.\n";
  function("apply_versor", true, "gp_<true>(gp(v, x), versor_inverse(v), x.gu)");
  function("apply_unit_versor", false, "gp_<true>(gp(v, x), reverse(v), x.gu)");
  return o.str();
}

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
  int n = alg.dimension();
  std::ostringstream o;
  o << "// ---- the generic functions"
    << (!in_header ? ""
        : mixed_inline(alg) ? ", inline (exp, inverse and the outermorphism application are in the source)"
                            : ", inline (the mixed-grade products, exp, inverse and the\n"
                              "// versor and outermorphism applications are in the source)")
    << " ----\n"
       "// A result's coordinates of the grades it does not use stay unset.\n"
       "#if defined(__GNUC__) && !defined(__clang__)\n#pragma GCC diagnostic push\n"
       "#pragma GCC diagnostic ignored \"-Wmaybe-uninitialized\"   // the coordinates of grades not in gu are never read\n"
       "#pragma GCC diagnostic ignored \"-Wuninitialized\"\n#endif\n";
  o << "// Optimized, every kernel is inlined into its product's cases: the compiler\n"
       "// then writes a single pair's result in place"
    << (in_header ? "; and every function here into its caller.\n" : ".\n")
    << (in_header ? "#if defined(__GNUC__) && defined(__OPTIMIZE__)\n#define entry_inline_ [[gnu::always_inline]] inline\n#else\n#define entry_inline_ inline\n#endif\n"
                  : "#define entry_inline_\n");
  o << kernel_inline_definition << runtime_text::grade_bits <<
       "// The grades of 'grades' that have a nonzero coordinate in c_, grade by\n"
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
  o << emit_sum(alg, "add", false) << emit_sum(alg, "sub", true);
  o << emit_grade_map(alg, "neg(const mv& a)", "", [](int) { return std::string("-#"); });
  o << emit_grade_map(alg, "scale(const mv& a, F s)", "  if (s == F(0)) return r_;\n", [](int) { return std::string("# * s"); });
  auto sign_map = [&](const char* name, int (*sign)(int)) {
    o << emit_grade_map(alg, std::string(name) + "(const mv& a)", "", [sign](int g) { return std::string(sign(g) < 0 ? "-#" : "#"); });
  };
  sign_map("reverse", reverse_sign);
  sign_map("involution", involution_sign);
  sign_map("conjugate", conjugate_sign);
  o << "entry_inline_ mv grade(const mv& a, int g) {\n"
       "  mv r_;\n"
       "  if (g < 0 || g > dimension || !((a.gu >> g) & 1u)) return r_;\n"
       "  switch (g) {\n";
  for (int g = 0; g <= n; ++g) {
    GradeRange gr = grade_range(alg, g);
    o << "    case " << g << ":";
    for (int i = gr.begin; i < gr.end; ++i) o << " r_.c[" << i << "] = a.c[" << i << "];";
    o << " break;\n";
  }
  o << "    default: break;\n  }\n  r_.gu = 1u << g;\n  return r_;\n}\n";
  BladeSum I = pseudoscalar(alg), I_inverse = pseudoscalar_inverse(alg);
  if (!I_inverse.empty())
    o << "// X I^-1\n" << emit_pseudoscalar_contraction(alg, "dual", I_inverse) << "// X I\n"
      << emit_pseudoscalar_contraction(alg, "undual", I);
  else
    o << "entry_inline_ mv dual(const mv&) { throw std::domain_error(\"dual: the metric is degenerate\"); }\n"
         "entry_inline_ mv undual(const mv&) { throw std::domain_error(\"undual: the metric is degenerate\"); }\n";
  o << "entry_inline_ F norm(const mv& a) { return std::sqrt(std::abs(norm2(a))); }\n"
       "entry_inline_ mv versor_inverse(const mv& a) { return scale(reverse(a), F(1) / norm2(a)); }\n";
  o << "#undef entry_inline_\n#undef kernel_inline_\n"
       "#if defined(__GNUC__) && !defined(__clang__)\n#pragma GCC diagnostic pop\n#endif\n\n";
  return o.str();
}

// The generic source (inside a float namespace): the hot functions unless the
// header has them inline, then the mixed-grade products and the rest.
std::string emit_generic_source(const Algebra& alg) {
  int n = alg.dimension();
  std::ostringstream o;
  bool orthogonal = alg.orthogonal() != nullptr;
  if (!generic_inline(alg)) o << emit_generic_hot(alg, false);
  o << "#if defined(__GNUC__) && !defined(__clang__)\n#pragma GCC diagnostic push\n"
       "#pragma GCC diagnostic ignored \"-Wmaybe-uninitialized\"   // the coordinates of grades not in gu are never read\n"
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
  o << runtime_text::exp <<
       "// Grade by grade, each grade's matrix times its coordinates, the loop bounds\n"
       "// constants (the compiler unrolls the small grades).\n"
       "mv apply_om(const om& M, const mv& a) {\n"
       "  mv r_;\n"
       "  const unsigned x_ = a.gu;\n"
       "  if (x_ & 1u) r_.c[0] = a.c[0];\n";
  for (int g = 1; g <= n; ++g) {
    const std::string k = std::to_string(alg.blades_of_grade(g).size()), start = std::to_string(grade_start_of(alg, g));
    o << "  if ((x_ >> " << g << ") & 1u)\n"
         "    for (int i_ = 0; i_ < " << k << "; ++i_) {\n"
         "      F v_ = F(0);\n"
         "      for (int j_ = 0; j_ < " << k << "; ++j_) v_ += M.g" << g << "[i_][j_] * a.c[" << start << " + j_];\n"
         "      r_.c[" << start << " + i_] = v_;\n"
         "    }\n";
  }
  o <<
       "  r_.gu = nonzero_grades_(r_.c, a.gu);\n  return r_;\n}\n\n"
       "// The general inverse: solve L_a x = 1 for the left multiplication matrix\n"
       "// L_a, by Gaussian elimination with partial pivoting.\n"
       "mv inverse(const mv& a) {\n"
       "  constexpr int n = " << alg.size() << ";\n"
       "  std::vector<F> m(n * (n + 1), F(0));   // row-major, the last column the right-hand side\n"
       "  for (int k = 0; k < n; ++k) {\n"
       "    F unit[n] = {};\n    unit[k] = F(1);\n"
       "    const unsigned b = blade_at[k];\n"
       "    F column[n];\n    gp(a, mv::from_full(unit, 1u << grade_of_blade[b])).to_full(column);\n"
       "    for (int i = 0; i < n; ++i) m[i * (n + 1) + k] = column[i];\n  }\n"
       "  m[n] = F(1);\n"
       "  F largest = F(0);\n  for (F v : m) largest = std::max(largest, std::abs(v));\n"
       "  for (int col = 0; col < n; ++col) {\n"
       "    int pivot = col;\n"
       "    for (int i = col + 1; i < n; ++i) if (std::abs(m[i * (n + 1) + col]) > std::abs(m[pivot * (n + 1) + col])) pivot = i;\n"
       "    if (!(std::abs(m[pivot * (n + 1) + col]) > largest * std::numeric_limits<F>::epsilon() * F(n)))\n"
       "      throw std::domain_error(\"inverse: the multivector is not invertible\");\n"
       "    if (pivot != col) for (int j = 0; j <= n; ++j) std::swap(m[col * (n + 1) + j], m[pivot * (n + 1) + j]);\n"
       "    for (int i = 0; i < n; ++i) {\n"
       "      if (i == col) continue;\n"
       "      const F f = m[i * (n + 1) + col] / m[col * (n + 1) + col];\n"
       "      if (f == F(0)) continue;\n"
       "      for (int j = col; j <= n; ++j) m[i * (n + 1) + j] -= f * m[col * (n + 1) + j];\n    }\n  }\n"
       "  F x[n];\n  for (int i = 0; i < n; ++i) x[i] = m[i * (n + 1) + n] / m[i * (n + 1) + i];\n"
       "  return mv::from_full(x, (1u << (dimension + 1)) - 1);\n}\n";;
  o << "#if defined(__GNUC__) && !defined(__clang__)\n#pragma GCC diagnostic pop\n#endif\n";
  return o.str();
}

}  // namespace gaigen
