// Symbolic multivectors: each coordinate a polynomial, with rational
// coefficients, in named scalar variables (argument coordinates and the
// intermediates of a generated function). Zero terms are dropped and equal
// monomials collected as the arithmetic goes.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "algebra.hpp"

namespace gaigen {

using Monomial = std::vector<int>;  // sorted variable ids; empty = the constant term
using Poly = std::map<Monomial, Rational>;
using SymMV = std::map<Blade, Poly>;

class Variables {
 public:
  int add(std::string cpp_name) {
    names_.push_back(std::move(cpp_name));
    return int(names_.size()) - 1;
  }
  const std::string& name(int id) const { return names_[id]; }

 private:
  std::vector<std::string> names_;
};

Poly constant_poly(Rational c);
Poly variable_poly(int id, Rational c = Rational(1));
Poly operator*(const Poly& a, const Poly& b);
void add_to(Poly& sum, const Poly& term, Rational factor = Rational(1));
bool is_constant(const Poly& p);                        // zero or a constant term only
Rational constant_value(const Poly& p);                 // the constant term
std::string to_cpp(const Poly& p, const Variables& v);  // its terms in monomial order
std::string to_cpp(const std::vector<std::pair<Monomial, Rational>>& terms, const Variables& v);  // in this order

SymMV product(const Algebra& alg, Product kind, const SymMV& a, const SymMV& b);
SymMV linear_combination(const SymMV& a, Rational fa, const SymMV& b, Rational fb);
SymMV times(const SymMV& a, const Poly& factor);
SymMV select_grades(const SymMV& a, unsigned grade_mask);
SymMV sign_by_grade(const SymMV& a, int (*sign)(int grade));
SymMV constant_mv(const BladeSum& value);
unsigned grade_mask(const SymMV& a);

int reverse_sign(int grade);
int involution_sign(int grade);
int conjugate_sign(int grade);

}  // namespace gaigen
