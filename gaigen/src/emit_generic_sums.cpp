// The generic multivector's coordinate-wise functions: sums, negation and
// scaling, the sign maps (reverse, involution, conjugate), grade selection,
// dual and undual (contractions with a constant pseudoscalar), complement and
// uncomplement, norm and the versor inverse.
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

#include "emit.hpp"

namespace gaigen {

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

// A linear map that takes each grade g to grade n - g, given by the exact
// image of each basis blade, grade by grade (dual and undual, the
// contractions with I^-1 and I; complement and uncomplement).
std::string emit_grade_flip(const Algebra& alg, const std::string& name, const std::function<BladeSum(Blade)>& image) {
  int n = alg.dimension();
  std::vector<Blade> order = grade_major_order(alg);
  std::vector<int> index(alg.size());
  for (size_t i = 0; i < order.size(); ++i) index[order[i]] = int(i);
  std::ostringstream o;
  o << "entry_inline_ mv " << name << "(const mv& a) {\n  mv r_;\n  const unsigned x_ = a.gu;\n";
  for (int g = 0; g <= n; ++g) {
    std::map<int, std::map<int, Rational>> terms;  // result coordinate -> a's coordinate -> coefficient
    for (Blade x : alg.blades_of_grade(g))
      for (const auto& [blade, c] : image(x)) {
        if (grade_of(blade) != n - g) throw std::logic_error(name + " left grade n - g");
        Rational& t = terms[index[blade]][index[x]];
        t = t + c;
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
        t += " " + (local ? stored_local("r_.c", i, replace_all(f, "#", k))
                          : "r_.c[" + k + "] = " + replace_all(f, "#", k) + ";");
      }
      return t;
    };
    o << "  if (x_ & " << bit << ") {\n"
      << "    if (!(b.gu & " << bit << ")) {" << each("a.c[#]", false) << " r_.gu |= " << bit << "; }\n"
      << "    else if (!(a.gu & " << bit << ")) {" << each(minus ? "-b.c[#]" : "b.c[#]", false) << " r_.gu |= " << bit
      << "; }\n"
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
    for (int i = gr.begin; i < gr.end; ++i)
      o << " r_.c[" << i << "] = " << replace_all(f(g), "#", "a.c[" + std::to_string(i) + "]") << ";";
    o << " }\n";
  }
  o << "  return r_;\n}\n";
  return o.str();
}

}  // namespace

std::string emit_linear_functions(const Algebra& alg) {
  int n = alg.dimension();
  std::ostringstream o;
  o << emit_sum(alg, "add", false) << emit_sum(alg, "sub", true);
  o << emit_grade_map(alg, "neg(const mv& a)", "", [](int) { return std::string("-#"); });
  o << emit_grade_map(alg, "scale(const mv& a, F s)", "  if (s == F(0)) return r_;\n",
                      [](int) { return std::string("# * s"); });
  auto sign_map = [&](const char* name, int (*sign)(int)) {
    o << emit_grade_map(alg, std::string(name) + "(const mv& a)", "",
                        [sign](int g) { return std::string(sign(g) < 0 ? "-#" : "#"); });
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
  // a lc K for a constant multiple K of the pseudoscalar.
  auto contraction = [&](const BladeSum& K) {
    return [&alg, K](Blade x) {
      BladeSum r;
      for (const auto& [y, cy] : K)
        for (const auto& [blade, c] : alg.product(Product::left_contraction, x, y)) r[blade] = r[blade] + c * cy;
      return r;
    };
  };
  if (!I_inverse.empty())
    o << "// X I^-1\n"
      << emit_grade_flip(alg, "dual", contraction(I_inverse)) << "// X I\n"
      << emit_grade_flip(alg, "undual", contraction(I));
  else
    o << "entry_inline_ mv dual(const mv&) { throw std::domain_error(\"dual: the metric is degenerate (complement is "
         "the metric-free alternative)\"); }\n"
         "entry_inline_ mv undual(const mv&) { throw std::domain_error(\"undual: the metric is degenerate "
         "(uncomplement is the metric-free alternative)\"); }\n";
  o << "// the right complement, metric-free: B ^ complement(B) = I for a basis blade B\n"
    << emit_grade_flip(alg, "complement", [&alg](Blade x) { return complement_of_blade(alg, x); })
    << "// its inverse: uncomplement(complement(X)) = X\n"
    << emit_grade_flip(alg, "uncomplement", [&alg](Blade x) { return uncomplement_of_blade(alg, x); });
  o << "entry_inline_ F norm(const mv& a) { return std::sqrt(std::abs(norm2(a))); }\n"
       "entry_inline_ mv versor_inverse(const mv& a) { return scale(reverse(a), F(1) / norm2(a)); }\n";
  return o.str();
}

}  // namespace gaigen
