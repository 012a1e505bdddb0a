#include "algebra.hpp"

#include <cstdlib>

#include "congruence.hpp"

namespace gaigen {

Algebra::Algebra(std::vector<std::string> basis_names, std::vector<std::vector<Rational>> metric)
    : names_(std::move(basis_names)), metric_(std::move(metric)), diagonal_(true) {
  for (size_t i = 0; i < metric_.size(); ++i)
    for (size_t j = 0; j < metric_.size(); ++j) diagonal_ = diagonal_ && (i == j || metric_[i][j].is_zero());
}

// Each factor of a that has to pass a factor of b below it flips the sign.
int reordering_sign(Blade a, Blade b) {
  int swaps = 0;
  for (a >>= 1; a; a >>= 1) swaps += grade_of(a & b);
  return swaps % 2 ? -1 : 1;
}

const OrthogonalBasis* Algebra::orthogonal() const {
  if (!orthogonal_made_) {
    orthogonal_made_ = true;
    try {
      orthogonal_ = make_orthogonal_basis(*this);
    } catch (const std::overflow_error& e) {
      orthogonal_note_ = e.what();
    }
  }
  return orthogonal_.get();
}

static void accumulate(BladeSum& sum, Blade b, Rational c) {
  if (c.is_zero()) return;
  Rational& slot = sum[b];
  slot += c;
  if (slot.is_zero()) sum.erase(b);
}

// e_i x, from the two parts of a vector's product with a blade:
//   e_i ⌋ (b_1 ∧ ... ∧ b_k) = Σ_j (-1)^(j-1) (e_i · b_j) b_1 ∧ .. b_j omitted .. ∧ b_k
//   e_i ∧ B = ± the blade B ∪ {i}, the sign counting the factors e_i passes.
BladeSum Algebra::vector_times(int i, const BladeSum& x) const {
  BladeSum out;
  for (const auto& [b, c] : x) {
    int position = 0;
    for (int j = 0; j < dimension(); ++j) {
      if (!(b & (1u << j))) continue;
      Rational g = metric_[i][j];
      if (!g.is_zero()) accumulate(out, b & ~(1u << j), (position % 2 ? -c : c) * g);
      ++position;
    }
    if (!(b & (1u << i))) {
      int passed = grade_of(b & ((1u << i) - 1));
      accumulate(out, b | (1u << i), passed % 2 ? -c : c);
    }
  }
  return out;
}

// For A = e_i ∧ A' with e_i its first factor:  e_i ∧ A' = e_i A' − e_i ⌋ A', so
//   A B = e_i (A' B) − (e_i ⌋ A') B,
// a recursion on the grade of A that uses nothing but the metric.
const BladeSum& Algebra::geometric(Blade a, Blade b) const {
  auto key = std::make_pair(a, b);
  if (auto it = memo_.find(key); it != memo_.end()) return it->second;
  BladeSum result;
  if (diagonal_) {
    // Orthogonal vectors: e_a e_b = ± (product of e_i e_i over the common i) e_{a^b}.
    Rational c(reordering_sign(a, b));
    for (Blade common = a & b; common; common &= common - 1) c *= metric_[__builtin_ctz(common)][__builtin_ctz(common)];
    if (!c.is_zero()) result[a ^ b] = c;
  } else if (a == 0) {
    result[b] = Rational(1);
  } else {
    int i = __builtin_ctz(a);
    Blade rest = a & ~(1u << i);
    result = vector_times(i, geometric(rest, b));
    BladeSum contraction;  // e_i ⌋ A' (A' has no factor below i)
    int position = 0;
    for (int j = 0; j < dimension(); ++j) {
      if (!(rest & (1u << j))) continue;
      Rational g = metric_[i][j];
      if (!g.is_zero()) accumulate(contraction, rest & ~(1u << j), position % 2 ? -g : g);
      ++position;
    }
    for (const auto& [c, coefficient] : contraction)
      for (const auto& [d, value] : geometric(c, b)) accumulate(result, d, -(coefficient * value));
  }
  return memo_.emplace(key, std::move(result)).first->second;
}

std::vector<int> product_grades(Product p, int r, int s, int n) {
  switch (p) {
    case Product::geometric: {
      std::vector<int> g;
      for (int k = std::abs(r - s); k <= std::min(r + s, 2 * n - r - s); k += 2) g.push_back(k);
      return g;
    }
    case Product::outer:
      return r + s <= n ? std::vector<int>{r + s} : std::vector<int>{};
    case Product::left_contraction:
      return s >= r ? std::vector<int>{s - r} : std::vector<int>{};
    case Product::right_contraction:
      return r >= s ? std::vector<int>{r - s} : std::vector<int>{};
    case Product::scalar:
      return r == s ? std::vector<int>{0} : std::vector<int>{};
    case Product::hestenes_inner:
      return r > 0 && s > 0 ? std::vector<int>{std::abs(r - s)} : std::vector<int>{};
  }
  return {};
}

BladeSum Algebra::product(Product p, Blade a, Blade b) const {
  if (p == Product::outer)
    return a & b ? BladeSum{} : BladeSum{{a | b, Rational(reordering_sign(a, b))}};  // metric-free
  const BladeSum& full = geometric(a, b);
  if (p == Product::geometric) return full;
  std::vector<int> wanted = product_grades(p, grade_of(a), grade_of(b), dimension());
  BladeSum out;
  for (const auto& [blade, c] : full)
    for (int g : wanted)
      if (grade_of(blade) == g) out[blade] = c;
  return out;
}

std::string Algebra::blade_name(Blade b) const {
  if (b == 0) return "scalar";
  std::string s;
  for (int i = 0; i < dimension(); ++i)
    if (b & (1u << i)) s += (s.empty() ? "" : "^") + names_[i];
  return s;
}

std::string Algebra::blade_identifier(Blade b) const {
  std::string s = blade_name(b);
  for (char& c : s)
    if (c == '^') c = '_';
  return s;
}

std::vector<Blade> Algebra::blades_of_grade(int g) const {
  std::vector<Blade> out;
  for (Blade b = 0; b < size(); ++b)
    if (grade_of(b) == g) out.push_back(b);
  return out;
}

}  // namespace gaigen
