// The outermorphism of a linear map: the om struct of its matrices per
// grade, make_om, and the generic apply_om.
#include <algorithm>
#include <sstream>

#include "emit.hpp"

namespace gaigen {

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
      for (int i = 0; i < n; ++i)
        image_j[1u << i] = variable_poly(v.add("m[" + std::to_string(i) + "][" + std::to_string(j) + "]"));
      for (size_t r = 0; r < lower.size(); ++r)
        image_rest[lower[r]] = variable_poly(
            v.add("M.g" + std::to_string(g - 1) + "[" + std::to_string(r) + "][" + std::to_string(rc) + "]"));
      SymMV image = product(alg, Product::outer, image_j, image_rest);
      for (size_t r = 0; r < blades.size(); ++r) {
        auto it = image.find(blades[r]);
        o << "  M.g" << g << "[" << r << "][" << c
          << "] = " << (it == image.end() ? std::string("F(0)") : to_cpp(it->second, v)) << ";\n";
      }
    }
  }
  o << "  return M;\n}\n\n";
  return o.str();
}

// The generic apply_om(M, a).
std::string emit_apply_om(const Algebra& alg) {
  std::ostringstream o;
  o << "// Grade by grade, each grade's matrix times its coordinates, the loop bounds\n"
       "// constants (the compiler unrolls the small grades).\n"
       "mv apply_om(const om& M, const mv& a) {\n"
       "  mv r_;\n"
       "  const unsigned x_ = a.gu;\n"
       "  if (x_ & 1u) r_.c[0] = a.c[0];\n";
  for (int g = 1; g <= alg.dimension(); ++g) {
    const std::string k = std::to_string(alg.blades_of_grade(g).size()), start = std::to_string(grade_start_of(alg, g));
    o << "  if ((x_ >> " << g
      << ") & 1u)\n"
         "    for (int i_ = 0; i_ < "
      << k
      << "; ++i_) {\n"
         "      F v_ = F(0);\n"
         "      for (int j_ = 0; j_ < "
      << k << "; ++j_) v_ += M.g" << g << "[i_][j_] * a.c[" << start
      << " + j_];\n"
         "      r_.c["
      << start
      << " + i_] = v_;\n"
         "    }\n";
  }
  o << "  r_.gu = nonzero_grades_(r_.c, a.gu);\n  return r_;\n}\n\n";
  return o.str();
}

}  // namespace gaigen
