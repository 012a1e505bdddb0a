// Brute-force Clifford-algebra reference: see clifford_reference.hpp for the
// construction.  Everything here is derived from the metric via the Clifford
// relation on words; no contraction/outer-product recursion is used.
#include "clifford_reference.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>

namespace gaigen_ref {

namespace {

// Sparse linear combination of basis elements: (bitmap, coefficient), sorted by
// bitmap, no exact zeros.
using Combo = std::vector<std::pair<unsigned, double>>;

Combo compress(const std::vector<double>& dense) {
  Combo c;
  for (unsigned i = 0; i < dense.size(); ++i)
    if (dense[i] != 0.0) c.emplace_back(i, dense[i]);
  return c;
}

// A word e_{i1} e_{i2} ... is stored as a std::string whose chars are the
// indices (0..7).
std::string word_of_bitmap(unsigned bitmap) {
  std::string w;
  for (int i = 0; bitmap != 0; ++i, bitmap >>= 1)
    if (bitmap & 1u) w.push_back(static_cast<char>(i));
  return w;
}

// Sign of a permutation given as a sequence of distinct chars.
int permutation_sign(const std::string& p) {
  int inversions = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j)
      if (p[i] > p[j]) ++inversions;
  return (inversions % 2 == 0) ? 1 : -1;
}

}  // namespace

// ---------------------------------------------------------------------------
// Shared state: immutable conversion matrices plus memo tables.
// Functions named *_locked require `mutex` to be held by the caller.
struct Algebra::Cache {
  int n = 0;
  int size = 1;
  std::vector<std::vector<double>> g;

  // W[word * size + blade]: blade -> sorted words (column = one blade).
  std::vector<double> W;
  // Winv[blade * size + word]: sorted word -> blades (column = one word).
  std::vector<double> Winv;

  std::mutex mutex;
  std::unordered_map<std::string, Combo> reduced;    // word -> sorted words
  std::vector<std::optional<Combo>> word_products;   // sorted u * sorted v
  std::vector<std::optional<Combo>> blade_products;  // blade a * blade b

  // Reduce an arbitrary word to sorted words with the Clifford relation.
  const Combo& reduce_locked(const std::string& w) {
    if (auto it = reduced.find(w); it != reduced.end()) return it->second;

    // First position p where the word is not strictly increasing.
    std::size_t p = 0;
    while (p + 1 < w.size() && w[p] < w[p + 1]) ++p;

    Combo result;
    if (p + 1 >= w.size()) {
      // Already sorted: it is a basis element of the word basis.
      unsigned bitmap = 0;
      for (char c : w) bitmap |= 1u << static_cast<unsigned>(c);
      result.emplace_back(bitmap, 1.0);
    } else {
      std::vector<double> acc(static_cast<std::size_t>(size), 0.0);
      const int j = w[p];
      const int i = w[p + 1];
      std::string removed = w;
      removed.erase(p, 2);
      if (i == j) {
        // e_i e_i = g_ii
        const double gii = g[i][i];
        if (gii != 0.0)
          for (const auto& [b, c] : reduce_locked(removed)) acc[b] += gii * c;
      } else {
        // j > i:  e_j e_i = -e_i e_j + 2 g_ij
        std::string swapped = w;
        std::swap(swapped[p], swapped[p + 1]);
        for (const auto& [b, c] : reduce_locked(swapped)) acc[b] -= c;
        const double gij2 = 2.0 * g[i][j];
        if (gij2 != 0.0)
          for (const auto& [b, c] : reduce_locked(removed)) acc[b] += gij2 * c;
      }
      result = compress(acc);
    }
    return reduced.emplace(w, std::move(result)).first->second;
  }

  // Product of two sorted words (given as bitmaps): concatenate and reduce.
  const Combo& word_product_locked(unsigned u, unsigned v) {
    auto& slot = word_products[static_cast<std::size_t>(u) * size + v];
    if (!slot) slot = reduce_locked(word_of_bitmap(u) + word_of_bitmap(v));
    return *slot;
  }

  // Geometric product on blade coordinates: blades -> words, multiply word by
  // word, words -> blades.
  MV gp_locked(const MV& a, const MV& b) {
    const std::size_t N = static_cast<std::size_t>(size);
    MV aw(N, 0.0), bw(N, 0.0);
    for (std::size_t blade = 0; blade < N; ++blade) {
      if (a[blade] == 0.0 && b[blade] == 0.0) continue;
      for (std::size_t word = 0; word < N; ++word) {
        const double w = W[word * N + blade];
        if (w == 0.0) continue;
        aw[word] += w * a[blade];
        bw[word] += w * b[blade];
      }
    }
    MV cw(N, 0.0);
    for (std::size_t u = 0; u < N; ++u) {
      if (aw[u] == 0.0) continue;
      for (std::size_t v = 0; v < N; ++v) {
        if (bw[v] == 0.0) continue;
        const double f = aw[u] * bw[v];
        for (const auto& [word, c] : word_product_locked(static_cast<unsigned>(u), static_cast<unsigned>(v)))
          cw[word] += f * c;
      }
    }
    MV result(N, 0.0);
    for (std::size_t word = 0; word < N; ++word) {
      if (cw[word] == 0.0) continue;
      for (std::size_t blade = 0; blade < N; ++blade) result[blade] += Winv[blade * N + word] * cw[word];
    }
    return result;
  }

  // Geometric product of two basis blades (memoised), blade coordinates.
  const Combo& blade_product_locked(unsigned a, unsigned b) {
    auto& slot = blade_products[static_cast<std::size_t>(a) * size + b];
    if (!slot) {
      MV ea(static_cast<std::size_t>(size), 0.0), eb = ea;
      ea[a] = 1.0;
      eb[b] = 1.0;
      slot = compress(gp_locked(ea, eb));
    }
    return *slot;
  }
};

// ---------------------------------------------------------------------------
Algebra::Algebra(std::vector<std::vector<double>> metric) : g_(std::move(metric)) {
  n_ = static_cast<int>(g_.size());
  if (n_ > 8) throw std::invalid_argument("gaigen_ref::Algebra: dimension > 8");
  double scale = 0.0;
  for (const auto& row : g_) {
    if (static_cast<int>(row.size()) != n_) throw std::invalid_argument("gaigen_ref::Algebra: metric is not square");
    for (double x : row) {
      if (!std::isfinite(x)) throw std::invalid_argument("gaigen_ref::Algebra: metric not finite");
      scale = std::max(scale, std::abs(x));
    }
  }
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < i; ++j)
      if (std::abs(g_[i][j] - g_[j][i]) > 1e-12 * scale)
        throw std::invalid_argument("gaigen_ref::Algebra: metric not symmetric");
  // Use exactly symmetric values (the relation only reads g[i][j] with i < j
  // and g[i][i], but keep the stored matrix consistent).
  for (int i = 0; i < n_; ++i)
    for (int j = 0; j < i; ++j) g_[i][j] = g_[j][i];

  size_ = 1 << n_;
  const std::size_t N = static_cast<std::size_t>(size_);
  grade_.resize(N);
  for (std::size_t b = 0; b < N; ++b) grade_[b] = std::popcount(static_cast<unsigned>(b));

  cache_ = std::make_shared<Cache>();
  Cache& C = *cache_;
  C.n = n_;
  C.size = size_;
  C.g = g_;
  C.word_products.resize(N * N);
  C.blade_products.resize(N * N);
  C.W.assign(N * N, 0.0);
  C.Winv.assign(N * N, 0.0);

  std::lock_guard<std::mutex> lock(C.mutex);

  // W: antisymmetrised products.  Accumulate sign(sigma) * reduce(word) over all
  // permutations (integer-exact for the leading term), then divide by k!.
  for (std::size_t blade = 0; blade < N; ++blade) {
    std::string perm = word_of_bitmap(static_cast<unsigned>(blade));
    double factorial = 1.0;
    for (std::size_t k = 2; k <= perm.size(); ++k) factorial *= static_cast<double>(k);
    std::vector<double> acc(N, 0.0);
    do {
      const double sign = permutation_sign(perm);
      for (const auto& [word, c] : C.reduce_locked(perm)) acc[word] += sign * c;
    } while (std::next_permutation(perm.begin(), perm.end()));
    for (std::size_t word = 0; word < N; ++word) C.W[word * N + blade] = acc[word] / factorial;
  }

  // Sanity: W is unitriangular with respect to grade (column `blade` has 1 on
  // word `blade` and otherwise only strictly lower grades).
  for (std::size_t blade = 0; blade < N; ++blade)
    for (std::size_t word = 0; word < N; ++word) {
      const double w = C.W[word * N + blade];
      if (word == blade ? (w != 1.0) : (w != 0.0 && grade_[word] >= grade_[blade]))
        throw std::logic_error("gaigen_ref::Algebra: W is not unitriangular");
    }

  // W^-1 by back-substitution in increasing grade:
  //   word_w = blade_w - sum_{c != w} W[c][w] word_c     (c of lower grade)
  std::vector<std::size_t> order(N);
  for (std::size_t i = 0; i < N; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return grade_[x] < grade_[y]; });
  for (std::size_t w : order) {
    C.Winv[w * N + w] = 1.0;
    for (std::size_t c = 0; c < N; ++c) {
      const double f = C.W[c * N + w];
      if (c == w || f == 0.0) continue;
      for (std::size_t blade = 0; blade < N; ++blade) C.Winv[blade * N + w] -= f * C.Winv[blade * N + c];
    }
  }
}

int Algebra::dimension() const { return n_; }
int Algebra::size() const { return size_; }
const std::vector<std::vector<double>>& Algebra::metric() const { return g_; }

void Algebra::check(const MV& a) const {
  if (static_cast<int>(a.size()) != size_)
    throw std::invalid_argument("gaigen_ref::Algebra: multivector has wrong size");
}

// ---- construction helpers --------------------------------------------------
Algebra::MV Algebra::zero() const { return MV(static_cast<std::size_t>(size_), 0.0); }

Algebra::MV Algebra::basis_blade(unsigned bitmap) const {
  if (bitmap >= static_cast<unsigned>(size_))
    throw std::out_of_range("gaigen_ref::Algebra::basis_blade: bitmap out of range");
  MV r = zero();
  r[bitmap] = 1.0;
  return r;
}

Algebra::MV Algebra::scalar(double s) const {
  MV r = zero();
  r[0] = s;
  return r;
}

Algebra::MV Algebra::vector(const std::vector<double>& c) const {
  if (static_cast<int>(c.size()) != n_)
    throw std::invalid_argument("gaigen_ref::Algebra::vector: wrong number of coordinates");
  MV r = zero();
  for (int i = 0; i < n_; ++i) r[1u << i] = c[static_cast<std::size_t>(i)];
  return r;
}

Algebra::MV Algebra::pseudoscalar() const { return basis_blade(static_cast<unsigned>(size_ - 1)); }

std::vector<int> Algebra::grades() const { return grade_; }

// ---- linear operations -----------------------------------------------------
Algebra::MV Algebra::add(const MV& a, const MV& b) const {
  check(a);
  check(b);
  MV r = a;
  for (std::size_t i = 0; i < r.size(); ++i) r[i] += b[i];
  return r;
}

Algebra::MV Algebra::sub(const MV& a, const MV& b) const {
  check(a);
  check(b);
  MV r = a;
  for (std::size_t i = 0; i < r.size(); ++i) r[i] -= b[i];
  return r;
}

Algebra::MV Algebra::neg(const MV& a) const { return scale(a, -1.0); }

Algebra::MV Algebra::scale(const MV& a, double s) const {
  check(a);
  MV r = a;
  for (double& x : r) x *= s;
  return r;
}

Algebra::MV Algebra::grade(const MV& a, int k) const {
  check(a);
  MV r = zero();
  for (std::size_t i = 0; i < r.size(); ++i)
    if (grade_[i] == k) r[i] = a[i];
  return r;
}

Algebra::MV Algebra::reverse(const MV& a) const {
  check(a);
  MV r = a;
  for (std::size_t i = 0; i < r.size(); ++i) {
    const int k = grade_[i];
    if ((k * (k - 1) / 2) % 2 != 0) r[i] = -r[i];
  }
  return r;
}

Algebra::MV Algebra::involution(const MV& a) const {
  check(a);
  MV r = a;
  for (std::size_t i = 0; i < r.size(); ++i)
    if (grade_[i] % 2 != 0) r[i] = -r[i];
  return r;
}

Algebra::MV Algebra::conjugate(const MV& a) const { return reverse(involution(a)); }

// ---- products --------------------------------------------------------------
Algebra::MV Algebra::gp(const MV& a, const MV& b) const {
  check(a);
  check(b);
  std::lock_guard<std::mutex> lock(cache_->mutex);
  return cache_->gp_locked(a, b);
}

Algebra::MV Algebra::graded_product(const MV& a, const MV& b, GradeRule rule) const {
  check(a);
  check(b);
  MV r = zero();
  std::lock_guard<std::mutex> lock(cache_->mutex);
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i] == 0.0) continue;
    const int ra = grade_[i];
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (b[j] == 0.0) continue;
      const int sb = grade_[j];
      int target = -1;
      switch (rule) {
        case GradeRule::Outer:
          target = ra + sb;
          break;
        case GradeRule::Left:
          target = (sb >= ra) ? sb - ra : -1;
          break;
        case GradeRule::Right:
          target = (ra >= sb) ? ra - sb : -1;
          break;
        case GradeRule::Scalar:
          target = 0;
          break;
        case GradeRule::Hestenes:
          target = (ra > 0 && sb > 0) ? std::abs(ra - sb) : -1;
          break;
      }
      if (target < 0 || target > n_) continue;
      const double f = a[i] * b[j];
      for (const auto& [k, c] : cache_->blade_product_locked(static_cast<unsigned>(i), static_cast<unsigned>(j)))
        if (grade_[k] == target) r[k] += f * c;
    }
  }
  return r;
}

Algebra::MV Algebra::outer(const MV& a, const MV& b) const { return graded_product(a, b, GradeRule::Outer); }
Algebra::MV Algebra::lc(const MV& a, const MV& b) const { return graded_product(a, b, GradeRule::Left); }
Algebra::MV Algebra::rc(const MV& a, const MV& b) const { return graded_product(a, b, GradeRule::Right); }
double Algebra::scalar_product(const MV& a, const MV& b) const { return graded_product(a, b, GradeRule::Scalar)[0]; }
Algebra::MV Algebra::hestenes_inner(const MV& a, const MV& b) const {
  return graded_product(a, b, GradeRule::Hestenes);
}

// ---- inverses, duals, norms, versors ----------------------------------------
namespace {

// Left-multiplication matrix L (row-major, L[k*N + j] = <a e_j>_k), in long
// double for the elimination.
std::vector<long double> left_matrix(const Algebra& alg, const Algebra::MV& a) {
  const std::size_t N = static_cast<std::size_t>(alg.size());
  std::vector<long double> L(N * N, 0.0L);
  for (std::size_t j = 0; j < N; ++j) {
    const Algebra::MV col = alg.gp(a, alg.basis_blade(static_cast<unsigned>(j)));
    for (std::size_t k = 0; k < N; ++k) L[k * N + j] = col[k];
  }
  return L;
}

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

double sum_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m += std::abs(x);
  return m;
}

// Solves L X = B (row-major, N x N and N x M) by Gaussian elimination with
// partial pivoting, in long double; B becomes X. Throws std::domain_error
// where a pivot is at most 1e-12 times L's largest entry.
void solve(std::vector<long double> L, std::vector<long double>& B, std::size_t N, std::size_t M) {
  long double scale = 0.0L;
  for (long double v : L) scale = std::max(scale, std::abs(v));
  if (scale == 0.0L) throw std::domain_error("gaigen_ref::inverse_general: zero multivector");
  for (std::size_t col = 0; col < N; ++col) {
    std::size_t piv = col;
    for (std::size_t r = col + 1; r < N; ++r)
      if (std::abs(L[r * N + col]) > std::abs(L[piv * N + col])) piv = r;
    if (std::abs(L[piv * N + col]) <= 1e-12L * scale)
      throw std::domain_error("gaigen_ref::inverse_general: multivector is not invertible");
    if (piv != col) {
      for (std::size_t c = 0; c < N; ++c) std::swap(L[piv * N + c], L[col * N + c]);
      for (std::size_t c = 0; c < M; ++c) std::swap(B[piv * M + c], B[col * M + c]);
    }
    for (std::size_t r = col + 1; r < N; ++r) {
      const long double f = L[r * N + col] / L[col * N + col];
      if (f == 0.0L) continue;
      for (std::size_t c = col; c < N; ++c) L[r * N + c] -= f * L[col * N + c];
      for (std::size_t c = 0; c < M; ++c) B[r * M + c] -= f * B[col * M + c];
    }
  }
  for (std::size_t col = N; col-- > 0;)
    for (std::size_t m = 0; m < M; ++m) {
      long double s = B[col * M + m];
      for (std::size_t c = col + 1; c < N; ++c) s -= L[col * N + c] * B[c * M + m];
      B[col * M + m] = s / L[col * N + col];
    }
}

long double norm1(const std::vector<long double>& A, std::size_t N) {  // the largest column sum of |A|
  long double m = 0.0L;
  for (std::size_t j = 0; j < N; ++j) {
    long double s = 0.0L;
    for (std::size_t k = 0; k < N; ++k) s += std::abs(A[k * N + j]);
    m = std::max(m, s);
  }
  return m;
}

}  // namespace

double Algebra::inverse_condition(const MV& a) const {
  check(a);
  const std::size_t N = static_cast<std::size_t>(size_);
  const std::vector<long double> L = left_matrix(*this, a);
  std::vector<long double> X(N * N, 0.0L);
  for (std::size_t i = 0; i < N; ++i) X[i * N + i] = 1.0L;
  try {
    solve(L, X, N, N);
  } catch (const std::domain_error&) {
    return HUGE_VAL;
  }
  return static_cast<double>(norm1(L, N) * norm1(X, N));
}

Algebra::MV Algebra::inverse_general(const MV& a) const {
  check(a);
  const std::size_t N = static_cast<std::size_t>(size_);
  std::vector<long double> y(N, 0.0L);  // right-hand side: the scalar 1
  y[0] = 1.0L;
  solve(left_matrix(*this, a), y, N, 1);
  MV x(N);
  for (std::size_t i = 0; i < N; ++i) x[i] = static_cast<double>(y[i]);

  // Guard against numerically singular input that slipped past the pivot test.
  MV residual = gp(a, x);
  residual[0] -= 1.0;
  if (!(max_abs(residual) <= 1e-6))
    throw std::domain_error("gaigen_ref::inverse_general: multivector is not invertible");
  return x;
}

Algebra::MV Algebra::dual(const MV& a) const { return lc(a, inverse_general(pseudoscalar())); }
Algebra::MV Algebra::undual(const MV& a) const { return lc(a, pseudoscalar()); }

Algebra::MV Algebra::complement(const MV& a) const {
  const unsigned top = static_cast<unsigned>(size_ - 1);
  MV r = zero();
  for (unsigned b = 0; b <= top; ++b) {
    const double sign = outer(basis_blade(b), basis_blade(top & ~b))[top];  // e_b ^ e_~b = sign I
    r[top & ~b] += a[b] * sign;
  }
  return r;
}

Algebra::MV Algebra::uncomplement(const MV& a) const {
  const unsigned top = static_cast<unsigned>(size_ - 1);
  MV r = zero();
  for (unsigned b = 0; b <= top; ++b) {
    const double sign = complement(basis_blade(b))[top & ~b];  // complement(e_b) = sign e_~b, sign = +-1
    r[b] += a[top & ~b] / sign;
  }
  return r;
}

Algebra::MV Algebra::regressive(const MV& a, const MV& b) const {
  return uncomplement(outer(complement(a), complement(b)));
}
Algebra::MV Algebra::commutator(const MV& a, const MV& b) const { return scale(sub(gp(a, b), gp(b, a)), 0.5); }

double Algebra::norm2(const MV& a) const { return scalar_product(a, reverse(a)); }
double Algebra::norm(const MV& a) const { return std::sqrt(std::abs(norm2(a))); }

Algebra::MV Algebra::versor_inverse(const MV& a) const {
  const double n2 = norm2(a);
  if (n2 == 0.0) throw std::domain_error("gaigen_ref::versor_inverse: norm2 is zero");
  return scale(reverse(a), 1.0 / n2);
}

Algebra::MV Algebra::apply_versor(const MV& V, const MV& X) const { return gp(gp(V, X), inverse_general(V)); }

// exp in long double, up to 6 dimensions: the products from the basis blades'
// products (the table of structure constants, nonzeros only), the Taylor
// series of a / 2^k with ||a / 2^k|| <= 1/2 to 1e-30, squared k times; so that
// the reference is more accurate than the double functions it checks.
static Algebra::MV exp_long_double(const Algebra& alg, const Algebra::MV& a) {
  const int n = alg.size();
  struct Term {
    int i, j, k;
    long double c;
  };
  std::vector<Term> table;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Algebra::MV p = alg.blade_product(unsigned(i), unsigned(j));
      for (int k = 0; k < n; ++k)
        if (p[k] != 0) table.push_back({i, j, k, p[k]});
    }
  auto gp = [&](const std::vector<long double>& x, const std::vector<long double>& y) {
    std::vector<long double> r(n, 0.0L);
    for (const Term& t : table) r[t.k] += t.c * x[t.i] * y[t.j];
    return r;
  };
  long double opnorm = 0;  // the induced 1-norm of the left multiplication, as in exp
  for (int j = 0; j < n; ++j) {
    long double s = 0;
    for (const Term& t : table)
      if (t.j == j) s += std::abs(t.c * (long double)a[t.i]);
    opnorm = std::max(opnorm, s);
  }
  int squarings = 0;
  while (opnorm > 0.5L && squarings < 1000) opnorm *= 0.5L, ++squarings;
  std::vector<long double> x(n), sum(n, 0.0L), term(n, 0.0L);
  for (int i = 0; i < n; ++i) x[i] = std::ldexp((long double)a[i], -squarings);
  sum[0] = term[0] = 1;
  for (int k = 1; k <= 60; ++k) {
    term = gp(term, x);
    long double size = 0, total = 0;
    for (int i = 0; i < n; ++i) term[i] /= k, sum[i] += term[i], size += std::abs(term[i]), total += std::abs(sum[i]);
    if (size <= 1e-30L * total) break;
  }
  for (int s = 0; s < squarings; ++s) sum = gp(sum, sum);
  Algebra::MV out(n);
  for (int i = 0; i < n; ++i) out[i] = double(sum[i]);
  return out;
}

Algebra::MV Algebra::exp(const MV& a) const {
  check(a);
  if (n_ <= 6) return exp_long_double(*this, a);
  const std::size_t N = static_cast<std::size_t>(size_);
  // Scale with a submultiplicative norm: the induced 1-norm of the left
  // multiplication matrix (max column abs sum), which bounds ||a^k x||_1.
  const std::vector<long double> L = left_matrix(*this, a);
  double opnorm = 0.0;
  for (std::size_t j = 0; j < N; ++j) {
    double s = 0.0;
    for (std::size_t k = 0; k < N; ++k) s += static_cast<double>(std::abs(L[k * N + j]));
    opnorm = std::max(opnorm, s);
  }
  int squarings = 0;
  while (opnorm > 0.5 && squarings < 1000) {
    opnorm *= 0.5;
    ++squarings;
  }
  const MV x = scale(a, std::ldexp(1.0, -squarings));

  // Taylor series: with ||x|| <= 1/2 the terms fall below 1e-20 by k = 20.
  MV sum = scalar(1.0);
  MV term = scalar(1.0);
  for (int k = 1; k <= 40; ++k) {
    term = scale(gp(term, x), 1.0 / k);
    sum = add(sum, term);
    if (sum_abs(term) <= 1e-20 * sum_abs(sum)) break;
  }
  for (int s = 0; s < squarings; ++s) sum = gp(sum, sum);
  return sum;
}

Algebra::MV Algebra::normalize(const MV& a) const {
  const MV n = gp(a, reverse(a));
  const double k = 1 / std::sqrt(std::abs(n[0]));
  const MV I = pseudoscalar(), II = gp(I, I);
  const bool null = std::all_of(II.begin(), II.end(), [](double x) { return x == 0.0; });
  const double b = null ? n[size_ - 1] : 0.0;
  return sub(scale(a, k), scale(gp(I, a), k * b / (2 * n[0])));
}

// ---- low-level access ------------------------------------------------------
Algebra::MV Algebra::blade_product(unsigned a, unsigned b) const { return gp(basis_blade(a), basis_blade(b)); }

Algebra::MV Algebra::blade_to_words(unsigned bitmap) const {
  basis_blade(bitmap);  // range check
  const std::size_t N = static_cast<std::size_t>(size_);
  MV r = zero();
  for (std::size_t word = 0; word < N; ++word) r[word] = cache_->W[word * N + bitmap];
  return r;
}

Algebra::MV Algebra::word_to_blades(unsigned bitmap) const {
  basis_blade(bitmap);  // range check
  const std::size_t N = static_cast<std::size_t>(size_);
  MV r = zero();
  for (std::size_t blade = 0; blade < N; ++blade) r[blade] = cache_->Winv[blade * N + bitmap];
  return r;
}

}  // namespace gaigen_ref
