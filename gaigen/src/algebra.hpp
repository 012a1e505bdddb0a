// The algebra: basis blades as bitmaps and their exact products, built from
// the metric (a symmetric bilinear form with rational entries) alone.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "rational.hpp"

namespace gaigen {

struct OrthogonalBasis;

using Blade = unsigned;                      // bit i set: basis vector i is a factor
using BladeSum = std::map<Blade, Rational>;  // a linear combination of basis blades

inline int grade_of(Blade b) { return __builtin_popcount(b); }

enum class Product { geometric, outer, left_contraction, right_contraction, scalar, hestenes_inner };

class Algebra {
 public:
  Algebra(std::vector<std::string> basis_names, std::vector<std::vector<Rational>> metric);

  int dimension() const { return int(names_.size()); }
  Blade size() const { return Blade(1) << names_.size(); }
  const std::vector<std::string>& basis_names() const { return names_; }
  const Rational& metric(int i, int j) const { return metric_[i][j]; }

  // The product of two basis blades, exact. The other products are grade
  // parts of the geometric product, which is exact for blades in any metric.
  const BladeSum& geometric(Blade a, Blade b) const;
  BladeSum product(Product p, Blade a, Blade b) const;

  // Readable names: "scalar", "e1", "e1^e2"; identifiers: "scalar", "e1", "e1_e2".
  std::string blade_name(Blade b) const;
  std::string blade_identifier(Blade b) const;

  // Basis blades in the storage order of the generic multivector: by grade,
  // then by bitmap.
  std::vector<Blade> blades_of_grade(int g) const;

  // The metric diagonalized by congruence (congruence.hpp), made on first use:
  // null for a diagonal metric, or when 64-bit rationals overflow (then
  // orthogonal_note() says where and everything stays in the user basis).
  const OrthogonalBasis* orthogonal() const;
  const std::string& orthogonal_note() const {
    orthogonal();
    return orthogonal_note_;
  }

 private:
  BladeSum vector_times(int i, const BladeSum& x) const;  // e_i x = e_i ⌋ x + e_i ∧ x
  std::vector<std::string> names_;
  std::vector<std::vector<Rational>> metric_;
  bool diagonal_;
  mutable bool orthogonal_made_ = false;
  mutable std::shared_ptr<const OrthogonalBasis> orthogonal_;
  mutable std::string orthogonal_note_;
  mutable std::map<std::pair<Blade, Blade>, BladeSum> memo_;
};

// e_a e_b = reordering_sign(a, b) e_{a^b} (times the squares of the common
// factors) for orthogonal basis vectors; also the sign of e_a ^ e_b.
int reordering_sign(Blade a, Blade b);

// The grades a product of grade-r and grade-s blades may have.
std::vector<int> product_grades(Product p, int r, int s, int dimension);

}  // namespace gaigen
