// An orthogonal basis for any symmetric rational metric, exactly: the metric
// diagonalized by congruence (T^T G T = D, a rational Gram-Schmidt), and the
// change of basis of every grade as an outermorphism. In that basis a
// product of two basis blades is one signed, scaled blade.
#pragma once
#include <memory>
#include <optional>

#include "algebra.hpp"

namespace gaigen {

using Matrix = std::vector<std::vector<Rational>>;

struct Congruence {
  Matrix to_user;                 // T: column k holds f_k in the user basis
  Matrix to_orthogonal;           // T^-1
  std::vector<Rational> squares;  // f_k . f_k; zero for a degenerate direction
};

size_t nonzeros(const Matrix& m);

// Throws std::overflow_error naming the basis vector or grade where the
// 64-bit rationals overflow.
Congruence diagonalize(const Matrix& metric, const std::vector<std::string>& names);

// The outermorphism of the linear map m (column j = the image of e_j) on
// each grade g: [g][row][column] = row-blade coordinate of the image of the
// column blade, the blades of grade g in bitmap order (blades_of_grade).
std::vector<Matrix> outermorphism(const Algebra& alg, const Matrix& m);

struct OrthogonalBasis {
  Congruence congruence;
  std::vector<Matrix> to_user, to_orthogonal;  // per grade: the outermorphisms of T and T^-1
  // The lowest grade sum r + s from which on the products of grade parts
  // cost more in the user basis than in this one; 2n + 1 if never.
  int crossover = 0;
};

// f_a p f_b = factors[0] * factors[1] * ... f_blade: the sign times the
// squares of the common factors, exact, split into as few factors as fit
// 64-bit rationals (a product of many such squares can exceed them); none
// when the product is zero.
struct BladeTerm {
  Blade blade;
  std::vector<Rational> factors;
};
std::optional<BladeTerm> orthogonal_blade_product(const OrthogonalBasis& o, Product p, Blade a, Blade b);

// Null for a diagonal metric (the user basis is orthogonal already).
std::shared_ptr<const OrthogonalBasis> make_orthogonal_basis(const Algebra& alg);

}  // namespace gaigen
