#include "symbolic.hpp"

#include <algorithm>

namespace gaigen {

Poly constant_poly(Rational c) {
  Poly p;
  if (!c.is_zero()) p[{}] = c;
  return p;
}

Poly variable_poly(int id, Rational c) {
  Poly p;
  if (!c.is_zero()) p[{id}] = c;
  return p;
}

void add_to(Poly& sum, const Poly& term, Rational factor) {
  for (const auto& [m, c] : term) {
    Rational& slot = sum[m];
    slot += c * factor;
    if (slot.is_zero()) sum.erase(m);
  }
}

Poly operator*(const Poly& a, const Poly& b) {
  Poly out;
  for (const auto& [ma, ca] : a)
    for (const auto& [mb, cb] : b) {
      Monomial m(ma.size() + mb.size());
      std::merge(ma.begin(), ma.end(), mb.begin(), mb.end(), m.begin());
      Rational& slot = out[m];
      slot += ca * cb;
      if (slot.is_zero()) out.erase(m);
    }
  return out;
}

bool is_constant(const Poly& p) { return p.empty() || (p.size() == 1 && p.begin()->first.empty()); }

Rational constant_value(const Poly& p) {
  auto it = p.find(Monomial{});
  return it == p.end() ? Rational(0) : it->second;
}

static std::string monomial_cpp(const Monomial& m, const Variables& v) {
  std::string s;
  for (int id : m) s += (s.empty() ? "" : "*") + v.name(id);
  return s;
}

std::string to_cpp(const Poly& p, const Variables& v) {
  return to_cpp(std::vector<std::pair<Monomial, Rational>>(p.begin(), p.end()), v);
}

std::string to_cpp(const std::vector<std::pair<Monomial, Rational>>& terms, const Variables& v) {
  if (terms.empty()) return "F(0)";
  std::string s;
  for (const auto& [m, c] : terms) {
    bool negative = c < Rational(0);
    Rational magnitude = negative ? -c : c;
    std::string term;
    if (m.empty())
      term = magnitude.to_cpp_float();
    else if (magnitude == Rational(1))
      term = monomial_cpp(m, v);
    else if (magnitude.den() == 1)
      term = magnitude.to_cpp() + "*" + monomial_cpp(m, v);
    else
      term = magnitude.to_cpp_float() + "*" + monomial_cpp(m, v);
    if (s.empty())
      s = negative ? "-" + term : term;
    else
      s += (negative ? " - " : " + ") + term;
  }
  return s;
}

SymMV product(const Algebra& alg, Product kind, const SymMV& a, const SymMV& b) {
  SymMV out;
  for (const auto& [ba, pa] : a)
    for (const auto& [bb, pb] : b) {
      BladeSum basis = alg.product(kind, ba, bb);
      if (basis.empty()) continue;
      Poly pq = pa * pb;
      for (const auto& [blade, c] : basis) add_to(out[blade], pq, c);
    }
  for (auto it = out.begin(); it != out.end();) it = it->second.empty() ? out.erase(it) : std::next(it);
  return out;
}

SymMV linear_combination(const SymMV& a, Rational fa, const SymMV& b, Rational fb) {
  SymMV out;
  for (const auto& [blade, p] : a) add_to(out[blade], p, fa);
  for (const auto& [blade, p] : b) add_to(out[blade], p, fb);
  for (auto it = out.begin(); it != out.end();) it = it->second.empty() ? out.erase(it) : std::next(it);
  return out;
}

SymMV times(const SymMV& a, const Poly& factor) {
  SymMV out;
  for (const auto& [blade, p] : a) {
    Poly q = p * factor;
    if (!q.empty()) out[blade] = std::move(q);
  }
  return out;
}

SymMV select_grades(const SymMV& a, unsigned mask) {
  SymMV out;
  for (const auto& [blade, p] : a)
    if (mask & (1u << grade_of(blade))) out[blade] = p;
  return out;
}

SymMV sign_by_grade(const SymMV& a, int (*sign)(int)) {
  SymMV out;
  for (const auto& [blade, p] : a) {
    Poly q;
    add_to(q, p, Rational(sign(grade_of(blade))));
    out[blade] = std::move(q);
  }
  return out;
}

SymMV constant_mv(const BladeSum& value) {
  SymMV out;
  for (const auto& [blade, c] : value) out[blade] = constant_poly(c);
  return out;
}

unsigned grade_mask(const SymMV& a) {
  unsigned mask = 0;
  for (const auto& [blade, p] : a) mask |= 1u << grade_of(blade);
  return mask;
}

int reverse_sign(int g) { return (g * (g - 1) / 2) % 2 ? -1 : 1; }
int involution_sign(int g) { return g % 2 ? -1 : 1; }
int conjugate_sign(int g) { return reverse_sign(g) * involution_sign(g); }

}  // namespace gaigen
