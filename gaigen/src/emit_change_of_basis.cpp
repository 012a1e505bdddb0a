// The changes of basis of a non-diagonal metric (congruence.hpp): per grade
// the straight-line maps between the user basis and the orthogonal one.
#include <sstream>

#include "congruence.hpp"
#include "emit.hpp"

namespace gaigen {

namespace {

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

}  // namespace gaigen
