// Independent brute-force Clifford-algebra reference for the gaigen tests.
//
// This is the "ground truth" that generated geometric-algebra code is checked
// against.  It deliberately does NOT follow the generator's construction
// (recursive blade products from contraction and outer product with the
// bilinear form).  Instead it works with *words* of basis vectors and the
// Clifford relation only:
//
//   e_i e_i = g_ii,      e_j e_i = -e_i e_j + 2 g_ij   (j > i),
//
// which rewrites every word e_{i1} e_{i2} ... e_{ik} (any order, repeats) into
// a linear combination of *sorted words* (strictly increasing indices).  A
// sorted word is identified by the bitmap of its indices (bit i = e_i).
//
// Coordinates of a multivector (MV) are always given on the outer-product
// (blade) basis, exactly as the generator uses them: the basis element for
// bitmap b is e_{i1} ^ e_{i2} ^ ... with i1 < i2 < ... the set bits of b.
// Blades are converted to words by antisymmetrisation,
//
//   e_{i1} ^ ... ^ e_{ik} = (1/k!) sum_sigma sign(sigma) e_{i_sigma1}...e_{i_sigmak},
//
// giving a matrix W (blade -> sorted words) that is unitriangular in grade
// order; its inverse is obtained exactly by back-substitution.
//
// The geometric product of two MVs is: convert both to words, multiply
// word by word (concatenate + reduce, memoised), convert back.  All other
// products are defined from it by grade selection.
//
// Restrictions: dimension n <= 8; the metric must be symmetric.  Null and
// non-diagonal metrics are fine; dual()/inverse_general() additionally need an
// invertible pseudoscalar / multivector (nondegenerate metric) and throw
// std::domain_error otherwise.
//
// Thread safety: const member functions may be called concurrently; the
// internal memo tables are protected by a mutex.  Copies share the memo
// tables (the metric is immutable, so this is harmless).
#pragma once

#include <memory>
#include <vector>

namespace gaigen_ref {

class Algebra {
 public:
  using MV = std::vector<double>;  // size() entries, index = blade bitmap

  // metric[i][j] = e_i . e_j.  Must be square, symmetric, n <= 8.
  // Throws std::invalid_argument otherwise.
  explicit Algebra(std::vector<std::vector<double>> metric);

  int dimension() const;  // n
  int size() const;       // 2^n
  const std::vector<std::vector<double>>& metric() const;

  // ---- construction helpers --------------------------------------------
  MV zero() const;                                // all coordinates 0
  MV basis_blade(unsigned bitmap) const;          // unit coordinate at bitmap
  MV scalar(double s) const;                      // s * 1
  MV vector(const std::vector<double>& c) const;  // sum_i c[i] e_i (c.size()==n)
  MV pseudoscalar() const;                        // e_0 ^ e_1 ^ ... ^ e_{n-1}

  // grade of every basis blade (popcount of its bitmap), size() entries
  std::vector<int> grades() const;

  // ---- linear operations -----------------------------------------------
  MV add(const MV& a, const MV& b) const;
  MV sub(const MV& a, const MV& b) const;
  MV neg(const MV& a) const;
  MV scale(const MV& a, double s) const;
  MV grade(const MV& a, int k) const;  // <a>_k (zero for k outside 0..n)

  MV reverse(const MV& a) const;     // (-1)^{k(k-1)/2} on grade k
  MV involution(const MV& a) const;  // (-1)^k on grade k
  MV conjugate(const MV& a) const;   // (-1)^{k(k+1)/2} (reverse o involution)

  // ---- products --------------------------------------------------------
  MV gp(const MV& a, const MV& b) const;                  // geometric product
  MV outer(const MV& a, const MV& b) const;               // sum <<a>_r <b>_s>_{r+s}
  MV lc(const MV& a, const MV& b) const;                  // sum_{s>=r} <<a>_r <b>_s>_{s-r}
  MV rc(const MV& a, const MV& b) const;                  // sum_{r>=s} <<a>_r <b>_s>_{r-s}
  double scalar_product(const MV& a, const MV& b) const;  // <a b>_0
  // sum_{r,s>0} <<a>_r <b>_s>_{|r-s|}; grade-0 parts contribute nothing
  MV hestenes_inner(const MV& a, const MV& b) const;

  // ---- inverses, duals, norms, versors -----------------------------------
  // x with a x = 1 (= x a), via Gaussian elimination with partial pivoting on
  // the left-multiplication matrix of a, solved in long double.
  // Throws std::domain_error if singular.
  MV inverse_general(const MV& a) const;
  // The condition number of that system, |L|_1 |L^-1|_1 (infinite where it is
  // singular): the bound of any inverse's relative error is about it times
  // the float type's epsilon.
  double inverse_condition(const MV& a) const;
  MV dual(const MV& a) const;    // lc(a, inverse_general(I))
  MV undual(const MV& a) const;  // lc(a, I)
  // The right complement, metric-free: for a basis blade B, B ^ complement(B)
  // = I (the sign from outer() alone); uncomplement is its inverse map.
  MV complement(const MV& a) const;
  MV uncomplement(const MV& a) const;
  MV regressive(const MV& a, const MV& b) const;  // uncomplement(complement(a) ^ complement(b))
  MV commutator(const MV& a, const MV& b) const;  // (a b - b a) / 2

  double norm2(const MV& a) const;  // scalar_product(a, reverse(a))
  double norm(const MV& a) const;   // sqrt(|norm2(a)|)
  // reverse(a) / norm2(a); throws std::domain_error if norm2(a) == 0
  MV versor_inverse(const MV& a) const;
  // V X inverse_general(V)
  MV apply_versor(const MV& V, const MV& X) const;

  // exp(a) by truncated Taylor series with scaling and squaring: in long
  // double up to 6 dimensions (the products from the blade products), else
  // in double.
  MV exp(const MV& a) const;

  // k (1 - b I / (2 a)) V with V ~V = a + b I + ..., k = 1 / sqrt|a|, the
  // b I part only where I I = 0 (the dual-number square root of PGA's motors).
  MV normalize(const MV& a) const;

  // ---- low-level access (useful for debugging tests) ---------------------
  // Geometric product of two basis blades, dense blade coordinates.
  MV blade_product(unsigned a, unsigned b) const;
  // Blade bitmap b expressed on the sorted-word basis (column b of W).
  MV blade_to_words(unsigned bitmap) const;
  // Sorted word bitmap w expressed on the blade basis (column w of W^-1).
  MV word_to_blades(unsigned bitmap) const;

 private:
  struct Cache;

  enum class GradeRule { Outer, Left, Right, Scalar, Hestenes };
  MV graded_product(const MV& a, const MV& b, GradeRule rule) const;
  void check(const MV& a) const;

  int n_ = 0;
  int size_ = 1;
  std::vector<std::vector<double>> g_;
  std::vector<int> grade_;        // popcount per bitmap
  std::shared_ptr<Cache> cache_;  // W, W^-1 and memoised reductions/products
};

}  // namespace gaigen_ref
