#include "congruence.hpp"

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <stdexcept>

namespace gaigen {

namespace {

using Vector = std::vector<Rational>;

Rational dot(const Matrix& g, const Vector& u, const Vector& v) {
  Rational s;
  for (size_t i = 0; i < u.size(); ++i)
    for (size_t j = 0; j < v.size(); ++j)
      if (!u[i].is_zero() && !v[j].is_zero() && !g[i][j].is_zero()) s += u[i] * g[i][j] * v[j];
  return s;
}

// v scaled so that its own basis vector's coordinate is 1 (T unit triangular
// in pivot order, as in LDL^T: det T = 1 and D holds the ratios of leading
// minors, no larger than they must be); primitive integers if that is zero.
Vector normalized(const Vector& v, size_t own) {
  Rational scale = v[own];
  if (scale.is_zero()) {
    std::int64_t lcm = 1, gcd = 0;
    for (const Rational& x : v) {
      if (x.is_zero()) continue;
      lcm = (Rational(lcm) * Rational(x.den()) / Rational(std::gcd(lcm, x.den()))).num();
      gcd = std::gcd(gcd, std::llabs(x.num()));
    }
    scale = Rational(gcd, lcm);
  }
  Vector out;
  for (const Rational& x : v) out.push_back(x / scale);
  return out;
}

Matrix inverse(Matrix m) {
  size_t n = m.size();
  Matrix inv(n, Vector(n));
  for (size_t i = 0; i < n; ++i) inv[i][i] = Rational(1);
  for (size_t c = 0; c < n; ++c) {
    size_t p = c;
    while (m[p][c].is_zero()) ++p;  // T is invertible: a pivot exists
    std::swap(m[p], m[c]);
    std::swap(inv[p], inv[c]);
    Rational scale = Rational(1) / m[c][c];
    for (size_t j = 0; j < n; ++j) {
      m[c][j] *= scale;
      inv[c][j] *= scale;
    }
    for (size_t i = 0; i < n; ++i) {
      if (i == c || m[i][c].is_zero()) continue;
      Rational f = m[i][c];
      for (size_t j = 0; j < n; ++j) {
        m[i][j] += -(f * m[c][j]);
        inv[i][j] += -(f * inv[c][j]);
      }
    }
  }
  return inv;
}

}  // namespace

size_t nonzeros(const Matrix& m) {
  size_t k = 0;
  for (const auto& row : m)
    for (const Rational& x : row) k += !x.is_zero();
  return k;
}

// Gram-Schmidt by congruence: pick the first remaining vector p with p.p != 0
// (in basis order: LDL^T, whose factors are ratios of leading minors and stay
// far smaller than greedy choices by size), make every other one orthogonal to it, v <- (p.p) v - (v.p) p, then
// normalized. When every remaining vector is null but two, u and w, are not orthogonal, u + w has (u+w).(u+w) = 2 u.w
// != 0 and is the pivot (no.ni = -1: no + ni). Vectors left over are null and orthogonal to all: the degenerate
// directions, D = 0. f_k stays in slot k, so a diagonal metric gives T = 1.
Congruence diagonalize(const Matrix& g, const std::vector<std::string>& names) {
  size_t n = g.size();
  Matrix v(n, Vector(n));
  for (size_t i = 0; i < n; ++i) v[i][i] = Rational(1);
  std::vector<bool> done(n, false);
  Congruence out;
  out.squares.assign(n, Rational(0));
  size_t p = 0;
  try {
    for (size_t step = 0; step < n; ++step) {
      p = n;
      for (size_t i = 0; i < n && p == n; ++i)
        if (!done[i] && !dot(g, v[i], v[i]).is_zero()) p = i;
      if (p < n) out.squares[p] = dot(g, v[p], v[p]);
      for (size_t i = 0; i < n && p == n; ++i)
        for (size_t j = i + 1; j < n && p == n; ++j)
          if (!done[i] && !done[j] && !dot(g, v[i], v[j]).is_zero()) {
            for (size_t k = 0; k < n; ++k) v[i][k] += v[j][k];
            p = i;
            out.squares[p] = dot(g, v[p], v[p]);
          }
      if (p == n) break;
      done[p] = true;
      for (size_t i = 0; i < n; ++i) {
        if (done[i]) continue;
        Rational c = dot(g, v[i], v[p]);
        if (c.is_zero()) continue;
        for (size_t k = 0; k < n; ++k) v[i][k] = out.squares[p] * v[i][k] - c * v[p][k];
        v[i] = normalized(v[i], i);
      }
    }
    out.to_user.assign(n, Vector(n));
    for (size_t i = 0; i < n; ++i)
      for (size_t k = 0; k < n; ++k) out.to_user[i][k] = v[k][i];
    p = n;
    out.to_orthogonal = inverse(out.to_user);
  } catch (const std::overflow_error&) {
    throw std::overflow_error("diagonalizing the metric by congruence overflows 64-bit rationals " +
                              (p < n ? "at basis vector " + names[p] : std::string("inverting the change of basis")));
  }
  return out;
}

// f(e_j ^ B) = f(e_j) ^ f(B) for B the blade's factors after its first, and
// e_i ^ e_B = ± e_{B+i}, the sign counting the factors of B that e_i passes.
std::vector<Matrix> outermorphism(const Algebra& alg, const Matrix& m) {
  int n = alg.dimension();
  std::vector<BladeSum> image(alg.size());
  image[0][0] = Rational(1);
  std::vector<Matrix> out(n + 1);
  out[0] = {{Rational(1)}};
  for (int g = 1; g <= n; ++g) {
    std::vector<Blade> blades = alg.blades_of_grade(g);
    std::vector<int> row(alg.size());
    for (size_t r = 0; r < blades.size(); ++r) row[blades[r]] = int(r);
    out[g].assign(blades.size(), Vector(blades.size()));
    for (size_t c = 0; c < blades.size(); ++c) {
      int j = __builtin_ctz(blades[c]);
      Blade rest = blades[c] & ~(1u << j);
      BladeSum& result = image[blades[c]];
      for (int i = 0; i < n; ++i) {
        if (m[i][j].is_zero()) continue;
        for (const auto& [b, x] : image[rest]) {
          if (b & (1u << i)) continue;
          Rational term = grade_of(b & ((1u << i) - 1)) % 2 ? -(m[i][j] * x) : m[i][j] * x;
          Rational& slot = result[b | (1u << i)];
          slot += term;
          if (slot.is_zero()) result.erase(b | (1u << i));
        }
      }
      for (const auto& [b, x] : result) out[g][row[b]][c] = x;
    }
  }
  return out;
}

// Compares the geometric products of grade parts, lowest grade sums first: in
// the user basis (its terms) against the orthogonal basis (one term per pair
// of blades, plus the changes of basis in and out, the outermorphism
// matrices' nonzeros). A blade product in a non-diagonal metric has more
// terms the higher its grades, so once the user basis costs more (summed over
// the grade pairs so far) it stays behind, and the products of the higher
// grades need not be computed in it.
static int crossover(const Algebra& alg, const OrthogonalBasis& o) {
  int n = alg.dimension();
  size_t user = 0, orthogonal = 0;
  for (int sum = 0; sum <= 2 * n; ++sum) {
    for (int r = std::max(0, sum - n); r <= std::min(sum, n); ++r) {
      int s = sum - r;
      orthogonal += nonzeros(o.to_orthogonal[r]) + nonzeros(o.to_orthogonal[s]);
      for (int t : product_grades(Product::geometric, r, s, n)) orthogonal += nonzeros(o.to_user[t]);
      for (Blade a : alg.blades_of_grade(r))
        for (Blade b : alg.blades_of_grade(s)) {
          user += alg.geometric(a, b).size();
          orthogonal += orthogonal_blade_product(o, Product::geometric, a, b).has_value();
        }
    }
    if (user > orthogonal) return sum;
  }
  return 2 * n + 1;
}

std::shared_ptr<const OrthogonalBasis> make_orthogonal_basis(const Algebra& alg) {
  int n = alg.dimension();
  Matrix metric(n, Vector(n));
  bool diagonal = true;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      metric[i][j] = alg.metric(i, j);
      diagonal = diagonal && (i == j || metric[i][j].is_zero());
    }
  if (diagonal) return nullptr;
  Congruence c = diagonalize(metric, alg.basis_names());
  try {
    auto to_user = outermorphism(alg, c.to_user), to_orthogonal = outermorphism(alg, c.to_orthogonal);
    auto o = std::make_shared<OrthogonalBasis>(OrthogonalBasis{c, to_user, to_orthogonal});
    o->crossover = crossover(alg, *o);
    return o;
  } catch (const std::overflow_error&) {
    throw std::overflow_error("the change of basis to the orthogonal basis overflows 64-bit rationals");
  }
}

// Orthogonal vectors: f_a f_b = reordering_sign(a, b) (product of f_i f_i
// over the common i) f_{a^b}, and the other products are its grade parts.
std::optional<BladeTerm> orthogonal_blade_product(const OrthogonalBasis& o, Product p, Blade a, Blade b) {
  int n = int(o.congruence.squares.size());
  std::vector<int> grades = product_grades(p, grade_of(a), grade_of(b), n);
  if (std::find(grades.begin(), grades.end(), grade_of(a ^ b)) == grades.end()) return std::nullopt;
  BladeTerm t{a ^ b, {Rational(reordering_sign(a, b))}};
  for (Blade common = a & b; common; common &= common - 1) {
    const Rational& d = o.congruence.squares[__builtin_ctz(common)];
    if (d.is_zero()) return std::nullopt;
    try {
      t.factors.back() *= d;
    } catch (const std::overflow_error&) {
      t.factors.push_back(d);
    }
  }
  return t;
}

}  // namespace gaigen
