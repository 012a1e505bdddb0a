// The generic implementation, Gaigen 2003 style: one multivector type that
// records which grades it uses, stores only their coordinates, and at run time
// dispatches each product to a kernel per pair of grade parts.
#include <sstream>

#include <algorithm>

#include "congruence.hpp"
#include "emit.hpp"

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

// acc[i] += Σ c a[p] b[q] for the grade-r part a and grade-s part b, with acc
// indexed in grade-major order.
// In the orthogonal basis o (when given) each pair of blades gives one term.
std::string kernel(const Algebra& alg, const OrthogonalBasis* o, Product p, int r, int s, unsigned& result_grades) {
  std::vector<Blade> order = grade_major_order(alg);
  std::vector<int> index(alg.size());
  for (size_t i = 0; i < order.size(); ++i) index[order[i]] = int(i);
  std::vector<Blade> ra = alg.blades_of_grade(r), sb = alg.blades_of_grade(s);
  std::map<int, std::string> terms;
  for (size_t i = 0; i < ra.size(); ++i)
    for (size_t j = 0; j < sb.size(); ++j)
      for (const BladeTerm& bt : blade_terms(alg, o, p, ra[i], sb[j])) {
        std::string& t = terms[index[bt.blade]];
        const Rational& c = bt.factors[0];
        bool negative = c < Rational(0);
        Rational m = negative ? -c : c;
        std::string factor = m == Rational(1) ? "" : (m.den() == 1 ? m.to_cpp() : m.to_cpp_float()) + "*";
        for (size_t k = 1; k < bt.factors.size(); ++k) factor += bt.factors[k].to_cpp_float() + "*";
        std::string term = factor + "a[" + std::to_string(i) + "]*b[" + std::to_string(j) + "]";
        t += t.empty() ? (negative ? "-" : "") + term : (negative ? " - " : " + ") + term;
        result_grades |= 1u << grade_of(bt.blade);
      }
  std::string body;
  for (const auto& [i, t] : terms) body += "  acc[" + std::to_string(i) + "] += " + t + ";\n";
  return body;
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

// The generic kernels multiply in the orthogonal basis when it is the cheaper
// one for the geometric products of grade parts (see OrthogonalBasis::crossover).
bool multiply_in_orthogonal_basis(const Algebra& alg) {
  return alg.orthogonal() && alg.orthogonal()->crossover <= 2 * alg.dimension();
}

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

// The mv class and the declarations of its functions (inside a float namespace).
std::string emit_generic_interface(const Algebra& alg) {
  int n = alg.dimension();
  std::ostringstream o;
  o << "// The generic multivector: grade usage gu (bit g set = grade g stored) and\n"
       "// the coordinates of the stored grades, grade by grade, each grade's blades\n"
       "// in bitmap order. Every function checks the grade usage at run time.\n"
       "class mv {\n public:\n"
       "  static constexpr const char* name = \"mv\";\n"
       "  unsigned gu = 0;\n"
       "  F c[" << alg.size() << "];\n"
       "  mv() = default;\n"
       "  explicit mv(F scalar) : gu(scalar != F(0) ? 1u : 0u) { c[0] = scalar; }\n"
       "  // The coordinate of a basis blade (a bitmap, see namespace blade).\n"
       "  F get(unsigned b) const {\n"
       "    const int g = grade_of_blade[b];\n"
       "    if (!(gu & (1u << g))) return F(0);\n"
       "    int offset = 0;\n"
       "    for (int h = 0; h < g; ++h) offset += (gu & (1u << h)) ? grade_size[h] : 0;\n"
       "    return c[offset + index_in_grade[b]];\n"
       "  }\n"
       "  int size() const { int s = 0; for (int g = 0; g <= dimension; ++g) s += (gu & (1u << g)) ? grade_size[g] : 0; return s; }\n"
       "  explicit operator F() const { return get(0); }\n"
       "  // To a specialized type T: T's coordinates (from_mv). Where this drops a\n"
       "  // coordinate that is not zero, it counts itself as the fallback 'lossy T'\n"
       "  // (fallback_report), so that no such loss is silent.\n"
       "  template <class T_> requires requires { T_::blades; } operator T_() const;\n"
       "  // Compresses a full grade-major array, keeping the grades in 'grades'\n"
       "  // that have a nonzero coordinate.\n"
       "  static mv from_full(const F* full, unsigned grades);\n"
       "  // The full grade-major array of the coordinates.\n"
       "  void to_full(F* full) const;\n"
       "};\n\n";
  o << emit_outermorphism(alg);
  o << "mv gp(const mv& a, const mv& b);\nmv op(const mv& a, const mv& b);\nmv lc(const mv& a, const mv& b);\n"
       "mv rc(const mv& a, const mv& b);\nF sp(const mv& a, const mv& b);\nmv hip(const mv& a, const mv& b);\n"
       "mv add(const mv& a, const mv& b);\nmv sub(const mv& a, const mv& b);\nmv neg(const mv& a);\n"
       "mv scale(const mv& a, F s);\nmv reverse(const mv& a);\nmv involution(const mv& a);\nmv conjugate(const mv& a);\n"
       "mv grade(const mv& a, int g);\n";
  for (int g = 0; g <= n; ++g) o << "inline mv grade" << g << "(const mv& a) { return grade(a, " << g << "); }\n";
  o << "mv dual(const mv& a);      // X I^-1 (throws std::domain_error for a degenerate metric)\n"
       "mv undual(const mv& a);    // X I\n"
       "F norm2(const mv& a);      // <X ~X>_0\n"
       "F norm(const mv& a);       // sqrt|<X ~X>_0|\n"
       "mv inverse(const mv& a);   // general inverse (throws std::domain_error if there is none)\n"
       "mv versor_inverse(const mv& a);\n"
       "mv apply_versor(const mv& v, const mv& x);  // V X V^-1, grade-preserving\n"
       "mv apply_unit_versor(const mv& v, const mv& x);  // V X ~V, grade-preserving: V X V^-1 for a unit versor (V ~V = 1)\n"
       "mv exp(const mv& a);       // exp of a 2-blade\n"
       "mv apply_om(const om& M, const mv& a);   // f(X) for the outermorphism M\n"
       "inline mv to_mv(const mv& a) { return a; }\n\n";
  o << emit_orthogonal_conversions(alg);
  return o.str();
}

// The kernels and the generic functions (inside a float namespace).
std::string emit_generic_source(const Algebra& alg, const BladeSum& pseudo, const BladeSum& pseudo_inverse) {
  int n = alg.dimension();
  std::vector<Blade> order = grade_major_order(alg);
  std::vector<int> index(alg.size());
  for (size_t i = 0; i < order.size(); ++i) index[order[i]] = int(i);
  std::ostringstream o;
  bool orthogonal = multiply_in_orthogonal_basis(alg);
  const OrthogonalBasis* kernel_basis = orthogonal ? alg.orthogonal() : nullptr;
  o << "namespace {\n\n";
  if (orthogonal)
    o << "// The kernels multiply in the orthogonal basis (see to_orthogonal in the header),\n"
         "// where a product of two basis blades is one signed, scaled blade.\n";
  else if (!alg.orthogonal_note().empty())
    o << "// The kernels multiply in the user basis: " << alg.orthogonal_note() << ".\n";
  o << "using kernel = void (*)(const F* a, const F* b, F* acc);\n"
       "struct product_table { kernel k[" << n + 1 << "][" << n + 1 << "]; unsigned grades[" << n + 1 << "][" << n + 1 << "]; };\n\n";
  for (const KernelSet& ks : kernel_sets) {
    std::string table_k, table_g;
    for (int r = 0; r <= n; ++r) {
      table_k += "  {";
      table_g += "  {";
      for (int s = 0; s <= n; ++s) {
        unsigned grades = 0;
        std::string body = kernel(alg, kernel_basis, ks.product, r, s, grades);
        std::string kname = std::string(ks.name) + "_" + std::to_string(r) + "_" + std::to_string(s);
        if (!body.empty()) {
          bool uses_a = body.find("a[") != std::string::npos;
          o << "void " << kname << "(const F* " << (uses_a ? "a" : "") << ", const F* b, F* acc) {\n" << body << "}\n";
          table_k += kname;
        } else {
          table_k += "nullptr";
        }
        table_g += std::to_string(grades) + "u";
        if (s < n) { table_k += ", "; table_g += ", "; }
      }
      table_k += "},\n";
      table_g += "},\n";
    }
    o << "constexpr product_table " << ks.name << "_table = {{\n" << table_k << "}, {\n" << table_g << "}};\n\n";
  }
  if (orthogonal)
    o << "// The stored grades of a, each mapped by its grade's change of basis.\n"
         "void convert(const mv& a, void (*const* by_grade)(const F*, F*), F* out) {\n"
         "  for (int g = 0, offset = 0; g <= dimension; ++g)\n"
         "    if (a.gu & (1u << g)) { by_grade[g](a.c + offset, out + offset); offset += grade_size[g]; }\n"
         "}\n\n";
  o << "mv run(const product_table& t, const mv& a, const mv& b) {\n"
       "  F acc[" << alg.size() << "] = {};\n"
       "  unsigned touched = 0;\n";
  if (orthogonal)
    o << "  F xa[" << alg.size() << "], xb[" << alg.size() << "];\n"
         "  convert(a, to_orthogonal, xa);\n  convert(b, to_orthogonal, xb);\n";
  o << "  const F* pa = " << (orthogonal ? "xa" : "a.c") << ";\n"
       "  for (int r = 0; r <= dimension; ++r) {\n"
       "    if (!(a.gu & (1u << r))) continue;\n"
       "    const F* pb = " << (orthogonal ? "xb" : "b.c") << ";\n"
       "    for (int s = 0; s <= dimension; ++s) {\n"
       "      if (!(b.gu & (1u << s))) continue;\n"
       "      if (t.k[r][s]) { t.k[r][s](pa, pb, acc); touched |= t.grades[r][s]; }\n"
       "      pb += grade_size[s];\n"
       "    }\n"
       "    pa += grade_size[r];\n"
       "  }\n";
  if (orthogonal)
    o << "  F user[" << alg.size() << "];\n"
         "  for (int g = 0; g <= dimension; ++g)\n"
         "    if (touched & (1u << g)) to_user[g](acc + grade_start[g], user + grade_start[g]);\n"
         "  return mv::from_full(user, touched);\n";
  else
    o << "  return mv::from_full(acc, touched);\n";
  o << "}\n\n"
       "[[maybe_unused]] mv constant(std::initializer_list<std::pair<unsigned, F>> coordinates) {\n"
       "  F full[" << alg.size() << "] = {};\n  unsigned grades = 0;\n"
       "  for (auto [b, v] : coordinates) { full[grade_start[grade_of_blade[b]] + index_in_grade[b]] = v; grades |= 1u << grade_of_blade[b]; }\n"
       "  return mv::from_full(full, grades);\n}\n\n"
       "mv map_grades(const mv& a, const int* sign) {\n"
       "  mv r = a;\n  int offset = 0;\n"
       "  for (int g = 0; g <= dimension; ++g) {\n"
       "    if (!(a.gu & (1u << g))) continue;\n"
       "    for (int i = 0; i < grade_size[g]; ++i) r.c[offset + i] = F(sign[g]) * a.c[offset + i];\n"
       "    offset += grade_size[g];\n  }\n  return r;\n}\n\n";
  auto signs = [&](int (*f)(int)) {
    std::string s = "{";
    for (int g = 0; g <= n; ++g) s += std::to_string(f(g)) + (g < n ? ", " : "}");
    return s;
  };
  o << "constexpr int reverse_signs[] = " << signs(reverse_sign) << ";\n"
    << "constexpr int involution_signs[] = " << signs(involution_sign) << ";\n"
    << "constexpr int conjugate_signs[] = " << signs(conjugate_sign) << ";\n\n";
  auto constant_text = [&](const BladeSum& v) {
    std::string s = "constant({";
    for (const auto& [b, c] : v) s += "{" + std::to_string(b) + "u, " + c.to_cpp_float() + "}";
    return s + "})";
  };
  o << "}  // namespace\n\n"
       "mv mv::from_full(const F* full, unsigned grades) {\n"
       "  mv r;\n  int offset = 0;\n"
       "  for (int g = 0; g <= dimension; ++g) {\n"
       "    if (!(grades & (1u << g))) continue;\n"
       "    const F* part = full + grade_start[g];\n"
       "    bool nonzero = false;\n"
       "    for (int i = 0; i < grade_size[g]; ++i) nonzero |= part[i] != F(0);\n"
       "    if (!nonzero) continue;\n"
       "    for (int i = 0; i < grade_size[g]; ++i) r.c[offset + i] = part[i];\n"
       "    offset += grade_size[g];\n    r.gu |= 1u << g;\n  }\n  return r;\n}\n\n"
       "void mv::to_full(F* full) const {\n"
       "  for (int i = 0; i < " << alg.size() << "; ++i) full[i] = F(0);\n"
       "  int offset = 0;\n"
       "  for (int g = 0; g <= dimension; ++g) {\n"
       "    if (!(gu & (1u << g))) continue;\n"
       "    for (int i = 0; i < grade_size[g]; ++i) full[grade_start[g] + i] = c[offset + i];\n"
       "    offset += grade_size[g];\n  }\n}\n\n"
       "mv gp(const mv& a, const mv& b) { return run(gp_table, a, b); }\n"
       "mv op(const mv& a, const mv& b) { return run(op_table, a, b); }\n"
       "mv lc(const mv& a, const mv& b) { return run(lc_table, a, b); }\n"
       "mv rc(const mv& a, const mv& b) { return run(rc_table, a, b); }\n"
       "F sp(const mv& a, const mv& b) { return run(sp_table, a, b).get(0); }\n"
       "mv hip(const mv& a, const mv& b) { return run(hip_table, a, b); }\n\n"
       "mv add(const mv& a, const mv& b) {\n"
       "  F x[" << alg.size() << "], y[" << alg.size() << "];\n  a.to_full(x);\n  b.to_full(y);\n"
       "  for (int i = 0; i < " << alg.size() << "; ++i) x[i] += y[i];\n"
       "  return mv::from_full(x, a.gu | b.gu);\n}\n"
       "mv sub(const mv& a, const mv& b) {\n"
       "  F x[" << alg.size() << "], y[" << alg.size() << "];\n  a.to_full(x);\n  b.to_full(y);\n"
       "  for (int i = 0; i < " << alg.size() << "; ++i) x[i] -= y[i];\n"
       "  return mv::from_full(x, a.gu | b.gu);\n}\n"
       "mv neg(const mv& a) { return scale(a, F(-1)); }\n"
       "mv scale(const mv& a, F s) {\n"
       "  if (s == F(0)) return mv();\n"
       "  mv r = a;\n  for (int i = 0, k = a.size(); i < k; ++i) r.c[i] *= s;\n  return r;\n}\n"
       "mv reverse(const mv& a) { return map_grades(a, reverse_signs); }\n"
       "mv involution(const mv& a) { return map_grades(a, involution_signs); }\n"
       "mv conjugate(const mv& a) { return map_grades(a, conjugate_signs); }\n"
       "mv grade(const mv& a, int g) {\n"
       "  F x[" << alg.size() << "];\n  a.to_full(x);\n  return mv::from_full(x, a.gu & (1u << g));\n}\n";
  if (!pseudo_inverse.empty()) {
    o << "mv dual(const mv& a) { static const mv inverse_pseudoscalar = " << constant_text(pseudo_inverse) << "; return lc(a, inverse_pseudoscalar); }\n"
      << "mv undual(const mv& a) { static const mv pseudoscalar = " << constant_text(pseudo) << "; return lc(a, pseudoscalar); }\n";
  } else {
    o << "mv dual(const mv&) { throw std::domain_error(\"" << "dual: the metric is degenerate\"); }\n"
      << "mv undual(const mv&) { throw std::domain_error(\"" << "undual: the metric is degenerate\"); }\n";
  }
  o << "F norm2(const mv& a) { return sp(a, reverse(a)); }\n"
       "F norm(const mv& a) { return std::sqrt(std::abs(norm2(a))); }\n"
       "mv versor_inverse(const mv& a) { return scale(reverse(a), F(1) / norm2(a)); }\n"
       "mv apply_versor(const mv& v, const mv& x) {\n"
       "  F full[" << alg.size() << "];\n  gp(gp(v, x), versor_inverse(v)).to_full(full);\n"
       "  return mv::from_full(full, x.gu);\n}\n"
       "mv apply_unit_versor(const mv& v, const mv& x) {\n"
       "  F full[" << alg.size() << "];\n  gp(gp(v, x), reverse(v)).to_full(full);\n"
       "  return mv::from_full(full, x.gu);\n}\n"
       "// exp(a0 + A) = e^a0 exp(A), the scalar part a0 commuting with all. Where\n"
       "// A A is a scalar s2 (up to round-off), the closed form cos/sin, cosh/sinh or\n"
       "// 1 + A; elsewhere (a non-simple bivector, any other A) the Taylor series of\n"
       "// x = A / 2^k, with x and x x at most 1/2 and 1/4, squared k times.\n"
       "F largest_coordinate_(const mv& a) {\n"
       "  F m = F(0);\n  for (int i = 0, k = a.size(); i < k; ++i) m = std::max(m, std::abs(a.c[i]));\n  return m;\n}\n"
       "mv exp(const mv& a) {\n"
       "  const F a0 = a.get(0);\n"
       "  const mv A = a0 == F(0) ? a : sub(a, mv(a0));\n"
       "  const mv square = gp(A, A);\n"
       "  const F s2 = square.get(0), size = largest_coordinate_(A);\n"
       "  const F rest = largest_coordinate_(sub(square, mv(s2)));\n"
       "  mv e;\n"
       "  if (rest <= F(64) * std::numeric_limits<F>::epsilon() * std::max(size * size, std::abs(s2))) {\n"
       "    F c, sn;\n"
       "    if (s2 < F(0)) { const F alpha = std::sqrt(-s2); c = std::cos(alpha); sn = std::sin(alpha) / alpha; }\n"
       "    else if (s2 > F(0)) { const F alpha = std::sqrt(s2); c = std::cosh(alpha); sn = std::sinh(alpha) / alpha; }\n"
       "    else { c = F(1); sn = F(1); }\n"
       "    e = add(mv(c), scale(A, sn));\n"
       "  } else {\n"
       "    int halvings = 0;\n    F factor = F(1);\n"
       "    const F square_size = largest_coordinate_(square);\n"
       "    while (size * factor > F(0.5) || square_size * factor * factor > F(0.25)) { factor /= F(2); ++halvings; }\n"
       "    const mv x = scale(A, factor);\n"
       "    mv term(F(1));\n    e = term;\n"
       "    for (int n = 1; n <= 40 && largest_coordinate_(term) > std::numeric_limits<F>::epsilon() * largest_coordinate_(e); ++n) {\n"
       "      term = scale(gp(term, x), F(1) / F(n));\n      e = add(e, term);\n    }\n"
       "    for (int k = 0; k < halvings; ++k) e = gp(e, e);\n"
       "  }\n"
       "  return a0 == F(0) ? e : scale(e, std::exp(a0));\n}\n\n"
       "mv apply_om(const om& M, const mv& a) {\n"
       "  F in[" << alg.size() << "], out[" << alg.size() << "] = {};\n  a.to_full(in);\n"
       "  out[0] = in[0];\n"
       "  const F* matrices[] = {nullptr";
  for (int g = 1; g <= n; ++g) o << ", &M.g" << g << "[0][0]";
  o << "};\n"
       "  for (int g = 1; g <= dimension; ++g) {\n"
       "    if (!(a.gu & (1u << g))) continue;\n"
       "    const int k = grade_size[g], s = grade_start[g];\n"
       "    for (int r = 0; r < k; ++r)\n"
       "      for (int c = 0; c < k; ++c) out[s + r] += matrices[g][r * k + c] * in[s + c];\n"
       "  }\n"
       "  return mv::from_full(out, a.gu);\n}\n\n"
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
       "  return mv::from_full(x, (1u << (dimension + 1)) - 1);\n}\n";
  return o.str();
}

}  // namespace gaigen
