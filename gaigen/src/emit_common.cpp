// Helpers that the emitters share (declared in emit.hpp): the generic
// storage order and its grade ranges, and the text of coefficients and locals.
#include "emit.hpp"

namespace gaigen {

std::string float_namespace(const std::string& float_type) { return float_type == "float" ? "f32" : "f64"; }

std::vector<Blade> grade_major_order(const Algebra& alg) {
  std::vector<Blade> order;
  for (int g = 0; g <= alg.dimension(); ++g)
    for (Blade b : alg.blades_of_grade(g)) order.push_back(b);
  return order;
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

// The grades of an algebra's coordinates, each grade's grade-major range.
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
  return "const F " + x + " = " + (rhs.empty() ? "F(0)" : rhs) + "; " + out + "[" + std::to_string(i) + "] = " + x +
         ";";
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

}  // namespace gaigen
