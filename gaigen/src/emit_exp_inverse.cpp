// The generic exp, normalize, log and sqrt (fixed code, gaigen/runtime/exp.hpp,
// versor_functions.hpp) and the generic
// general inverse, which solves the left multiplication's linear system.
#include <sstream>

#include "emit.hpp"
#include "runtime_text.hpp"

namespace gaigen {

std::string emit_generic_exp() { return std::string(runtime_text::exp) + runtime_text::versor_functions; }

std::string emit_generic_inverse(const Algebra& alg) {
  std::ostringstream o;
  o <<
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

