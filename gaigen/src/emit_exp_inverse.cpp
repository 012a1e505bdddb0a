// The generic exp, normalize, log and sqrt (fixed code, gaigen/runtime/exp.hpp,
// versor_functions.hpp) and the generic general inverse: in closed form up
// to 5 dimensions, else by solving the left multiplication's linear system.
#include <sstream>
#include <utility>

#include "emit.hpp"
#include "runtime_text.hpp"

namespace gaigen {

std::string emit_generic_exp() { return std::string(runtime_text::exp) + runtime_text::versor_functions; }

namespace {

// The generic closed form's test of its result: singular where a coordinate
// of A X - 1 exceeds 1 / this (docs/spec-format.md: measured on random
// singular and invertible multivectors).
constexpr int inverse_tolerance = 64;

// N and d = A N (a scalar) of the closed form, for n = dimension <= 5, with
// A-bar the conjugate, A-hat the involution, m_[i,j] the negation of grades
// i and j, P = A A-bar and B = P P-hat (expand.cpp has the same forms).
std::string closed_form(int n) {
  if (n <= 2) return "  const mv n_ = conjugate(a_);\n  const F d_ = sp(a_, n_);\n";
  std::string p = "  const mv bar_ = conjugate(a_), p_ = gp(a_, bar_);\n";
  if (n == 3) return p + "  const mv p_hat_ = involution(p_), n_ = gp(bar_, p_hat_);\n  const F d_ = sp(p_, p_hat_);\n";
  if (n == 4) return p + "  const mv q_ = negate_grades_(p_, 3, 4), n_ = gp(bar_, q_);\n  const F d_ = sp(p_, q_);\n";
  return p +
         "  const mv p_hat_ = involution(p_), b_ = gp(p_, p_hat_), q_ = negate_grades_(b_, 1, 4);\n"
         "  const mv n_ = gp(gp(bar_, p_hat_), q_);\n  const F d_ = sp(b_, q_);\n";
}

}  // namespace

std::string emit_generic_inverse(const Algebra& alg) {
  std::ostringstream o;
  const int n = alg.dimension();
  if (n <= 5) {
    const int degree = n <= 2 ? 2 : n <= 4 ? 4 : 8;  // of d in the coordinates of A
    o << "// The general inverse in closed form (Hitzer and Sangwine, 2017): X = N / d\n"
         "// with d = A N a scalar (docs/spec-format.md, inverse). A is first scaled by a\n"
         "// power of two (exact) to a largest coordinate in [1, 2), so that d, of degree\n"
         "// "
      << degree
      << " in A, stays in range. A is singular when the largest coordinate of\n"
         "// A X - 1 exceeds 1/"
      << inverse_tolerance
      << ": X is then the round-off of N / d (where both\n"
         "// are round-off for a singular A, X can look like any value).\n"
         "namespace inverse_ {\n"
         "inline mv negate_grades_(mv x_, int g1_, int g2_) {\n"
         "  for (int g_ : {g1_, g2_})\n"
         "    if ((x_.gu >> g_) & 1u) for (int i_ = grade_start[g_]; i_ < grade_start[g_] + grade_size[g_]; ++i_) "
         "x_.c[i_] = -x_.c[i_];\n"
         "  return x_;\n}\n"
         "// The largest |coordinate| of x_, NaN if any is.\n"
         "inline F largest_(const mv& x_) {\n"
         "  F m_ = F(0);\n"
         "  for (int g_ = 0; g_ <= dimension; ++g_)\n"
         "    if ((x_.gu >> g_) & 1u)\n"
         "      for (int i_ = grade_start[g_]; i_ < grade_start[g_] + grade_size[g_]; ++i_) {\n"
         "        const F v_ = std::abs(x_.c[i_]);\n"
         "        m_ = v_ > m_ || v_ != v_ ? v_ : m_;\n"
         "      }\n"
         "  return m_;\n}\n}  // namespace inverse_\n"
         "mv inverse(const mv& a) {\n"
         "  using inverse_::negate_grades_;\n"
         "  const F largest_ = inverse_::largest_(a);\n"
         "  if (!(largest_ > F(0)) || !std::isfinite(largest_)) throw std::domain_error(\"inverse: the multivector is "
         "not invertible\");\n"
         "  const F unit_ = std::ldexp(F(1), -std::ilogb(largest_));\n"
         "  const mv a_ = scale(a, unit_);\n"
      << closed_form(n)
      << "  const mv x_ = scale(n_, F(1) / d_);\n"
         "  const mv r_ = sub(gp(a_, x_), mv(F(1)));\n"
         "  if (!(d_ != F(0) && inverse_::largest_(r_) <= F(1) / F("
      << inverse_tolerance
      << ")))\n"
         "    throw std::domain_error(\"inverse: the multivector is not invertible\");\n"
         "  return scale(x_, unit_);\n}\n";
    return o.str();
  }
  o << "// The general inverse: solve L_a x = 1 for the left multiplication matrix\n"
       "// L_a, by Gaussian elimination with partial pivoting.\n"
       "mv inverse(const mv& a) {\n"
       "  constexpr int n = "
    << alg.size()
    << ";\n"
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
       "    for (int i = col + 1; i < n; ++i) if (std::abs(m[i * (n + 1) + col]) > std::abs(m[pivot * (n + 1) + col])) "
       "pivot = i;\n"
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
