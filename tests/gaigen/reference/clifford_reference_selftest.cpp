// Self-tests of the brute-force Clifford reference (gaigen_ref::Algebra).
#include "clifford_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using gaigen_ref::Algebra;
using MV = Algebra::MV;
using Metric = std::vector<std::vector<double>>;

constexpr double kPi = 3.14159265358979323846;

Metric diagonal(const std::vector<double>& d) {
  Metric g(d.size(), std::vector<double>(d.size(), 0.0));
  for (std::size_t i = 0; i < d.size(); ++i) g[i][i] = d[i];
  return g;
}

Metric euclidean(int n) { return diagonal(std::vector<double>(static_cast<std::size_t>(n), 1.0)); }

// Minkowski R(1,3): e0^2 = +1, e1^2 = e2^2 = e3^2 = -1.
Metric minkowski() { return diagonal({1.0, -1.0, -1.0, -1.0}); }

// Conformal model, basis (no, e1, e2, e3, ni): no.ni = -1, no^2 = ni^2 = 0.
constexpr unsigned kNo = 1u << 0, kNi = 1u << 4;
Metric conformal() {
  Metric g = diagonal({0.0, 1.0, 1.0, 1.0, 0.0});
  g[0][4] = g[4][0] = -1.0;
  return g;
}

// Random symmetric, non-diagonal 5x5 metric (fixed seed).
Metric random_metric() {
  std::mt19937 rng(20240611u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Metric g(5, std::vector<double>(5, 0.0));
  for (int i = 0; i < 5; ++i)
    for (int j = i; j < 5; ++j) g[i][j] = g[j][i] = u(rng);
  return g;
}

struct NamedMetric {
  std::string name;
  Metric g;
};

std::vector<NamedMetric> all_metrics() {
  return {{"euclidean3", euclidean(3)},
          {"euclidean5", euclidean(5)},
          {"minkowski", minkowski()},
          {"conformal", conformal()},
          {"random", random_metric()}};
}

MV random_mv(const Algebra& A, std::mt19937& rng, double range = 1.0) {
  std::uniform_real_distribution<double> u(-range, range);
  MV m(static_cast<std::size_t>(A.size()));
  for (double& x : m) x = u(rng);
  return m;
}

MV random_vector(const Algebra& A, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> c(static_cast<std::size_t>(A.dimension()));
  for (double& x : c) x = u(rng);
  return A.vector(c);
}

double max_abs(const MV& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

// max |a_i - b_i| <= tol * max(1, max|a|, max|b|)
::testing::AssertionResult mv_near(const MV& a, const MV& b, double tol) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "size mismatch";
  const double scale = std::max({1.0, max_abs(a), max_abs(b)});
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(std::abs(a[i] - b[i]) <= tol * scale))
      return ::testing::AssertionFailure()
             << "coordinate " << i << ": " << a[i] << " vs " << b[i] << " (scale " << scale << ")";
  return ::testing::AssertionSuccess();
}

double dot(const Metric& g, const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j) s += a[i] * g[i][j] * b[j];
  return s;
}

// ---------------------------------------------------------------------------
TEST(CliffordReference, Euclidean3DBasics) {
  Algebra A(euclidean(3));
  EXPECT_EQ(A.dimension(), 3);
  EXPECT_EQ(A.size(), 8);
  const MV e1 = A.basis_blade(1), e2 = A.basis_blade(2), e3 = A.basis_blade(4);
  const MV e12 = A.basis_blade(3), I = A.pseudoscalar();

  EXPECT_TRUE(mv_near(A.gp(e1, e2), e12, 0.0));
  EXPECT_TRUE(mv_near(A.gp(e2, e1), A.neg(e12), 0.0));
  EXPECT_TRUE(mv_near(A.outer(e1, e2), e12, 0.0));
  EXPECT_TRUE(mv_near(A.gp(e1, e1), A.scalar(1.0), 0.0));
  EXPECT_TRUE(mv_near(A.gp(e12, e12), A.scalar(-1.0), 0.0));
  EXPECT_TRUE(mv_near(A.gp(A.gp(e1, e2), e3), I, 0.0));
  EXPECT_TRUE(mv_near(A.gp(I, I), A.scalar(-1.0), 0.0));
  // I commutes with everything in 3D.
  std::mt19937 rng(1);
  const MV x = random_mv(A, rng);
  EXPECT_TRUE(mv_near(A.gp(I, x), A.gp(x, I), 1e-14));
}

// For a diagonal metric, e_A e_B = (reordering sign) * prod_{i in A&B} g_ii e_{A^B}.
TEST(CliffordReference, DiagonalMetricBladeProductsMatchReorderingSign) {
  const std::vector<double> d = {1.0, -1.0, 0.0, 2.0, -0.5};
  Algebra A(diagonal(d));
  for (unsigned a = 0; a < 32; ++a)
    for (unsigned b = 0; b < 32; ++b) {
      int swaps = 0;
      for (unsigned x = a >> 1; x != 0; x >>= 1) swaps += __builtin_popcount(x & b);
      double coef = (swaps % 2 == 0) ? 1.0 : -1.0;
      for (int i = 0; i < 5; ++i)
        if ((a & b) & (1u << i)) coef *= d[static_cast<std::size_t>(i)];
      MV expected = A.zero();
      expected[a ^ b] = coef;
      EXPECT_TRUE(mv_near(A.blade_product(a, b), expected, 0.0)) << a << " * " << b;
    }
}

TEST(CliffordReference, GradesAndSignOperators) {
  Algebra A(euclidean(5));
  const std::vector<int> gr = A.grades();
  ASSERT_EQ(gr.size(), 32u);
  const MV ones(32, 1.0);
  const MV rev = A.reverse(ones), inv = A.involution(ones), conj = A.conjugate(ones);
  const double rev_sign[] = {1, 1, -1, -1, 1, 1};
  const double inv_sign[] = {1, -1, 1, -1, 1, -1};
  for (unsigned b = 0; b < 32; ++b) {
    const int k = gr[b];
    EXPECT_EQ(k, __builtin_popcount(b));
    EXPECT_EQ(rev[b], rev_sign[k]);
    EXPECT_EQ(inv[b], inv_sign[k]);
    EXPECT_EQ(conj[b], rev_sign[k] * inv_sign[k]);
    for (int j = -1; j <= 6; ++j) EXPECT_EQ(A.grade(ones, j)[b], j == k ? 1.0 : 0.0);
  }
  std::mt19937 rng(2);
  const MV x = random_mv(A, rng);
  MV sum = A.zero();
  for (int k = 0; k <= 5; ++k) sum = A.add(sum, A.grade(x, k));
  EXPECT_TRUE(mv_near(sum, x, 0.0));
  EXPECT_TRUE(mv_near(A.sub(A.add(x, x), x), x, 1e-15));
  EXPECT_TRUE(mv_near(A.scale(x, -1.0), A.neg(x), 0.0));
}

TEST(CliffordReference, BladeWordConversionIsInverse) {
  for (const auto& [name, g] : all_metrics()) {
    SCOPED_TRACE(name);
    Algebra A(g);
    for (unsigned b = 0; b < static_cast<unsigned>(A.size()); ++b) {
      // W has unit diagonal.
      EXPECT_EQ(A.blade_to_words(b)[b], 1.0);
      // W^-1 W e_b = e_b.
      const MV w = A.blade_to_words(b);
      MV back = A.zero();
      for (unsigned u = 0; u < static_cast<unsigned>(A.size()); ++u)
        if (w[u] != 0.0) back = A.add(back, A.scale(A.word_to_blades(u), w[u]));
      EXPECT_TRUE(mv_near(back, A.basis_blade(b), 1e-14));
    }
  }
}

TEST(CliffordReference, Associativity) {
  std::mt19937 rng(12345);
  for (const auto& [name, g] : all_metrics()) {
    SCOPED_TRACE(name);
    Algebra A(g);
    for (int trial = 0; trial < 5; ++trial) {
      const MV a = random_mv(A, rng), b = random_mv(A, rng), c = random_mv(A, rng);
      EXPECT_TRUE(mv_near(A.gp(A.gp(a, b), c), A.gp(a, A.gp(b, c)), 1e-12));
      // outer product is associative too
      EXPECT_TRUE(mv_near(A.outer(A.outer(a, b), c), A.outer(a, A.outer(b, c)), 1e-12));
    }
  }
}

TEST(CliffordReference, VectorProducts) {
  std::mt19937 rng(777);
  for (const auto& [name, g] : all_metrics()) {
    SCOPED_TRACE(name);
    Algebra A(g);
    const int n = A.dimension();
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<double> ca(static_cast<std::size_t>(n)), cb(static_cast<std::size_t>(n));
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      for (int i = 0; i < n; ++i) ca[i] = u(rng), cb[i] = u(rng);
      const MV a = A.vector(ca), b = A.vector(cb);
      const double ab = dot(g, ca, cb);
      EXPECT_TRUE(mv_near(A.gp(a, b), A.add(A.lc(a, b), A.outer(a, b)), 1e-14));
      EXPECT_TRUE(mv_near(A.lc(a, b), A.scalar(ab), 1e-14));
      EXPECT_TRUE(mv_near(A.rc(a, b), A.scalar(ab), 1e-14));
      EXPECT_TRUE(mv_near(A.hestenes_inner(a, b), A.scalar(ab), 1e-14));
      EXPECT_NEAR(A.scalar_product(a, b), ab, 1e-14);
      EXPECT_TRUE(mv_near(A.gp(a, a), A.scalar(dot(g, ca, ca)), 1e-14));
      EXPECT_TRUE(mv_near(A.outer(a, b), A.neg(A.outer(b, a)), 1e-15));
      // a.b = (ab + ba)/2, a^b = (ab - ba)/2
      EXPECT_TRUE(mv_near(A.scale(A.add(A.gp(a, b), A.gp(b, a)), 0.5), A.scalar(ab), 1e-14));
      EXPECT_TRUE(mv_near(A.scale(A.sub(A.gp(a, b), A.gp(b, a)), 0.5), A.outer(a, b), 1e-14));
    }
  }
}

TEST(CliffordReference, NonOrthogonalWedgeOfBasisVectors) {
  const Metric g = random_metric();
  Algebra A(g);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      if (i == j) continue;
      const MV ei = A.basis_blade(1u << i), ej = A.basis_blade(1u << j);
      const MV expected = A.sub(A.gp(ei, ej), A.scalar(g[i][j]));
      EXPECT_TRUE(mv_near(A.outer(ei, ej), expected, 1e-15));
      const MV blade = A.basis_blade((1u << i) | (1u << j));
      EXPECT_TRUE(mv_near(i < j ? blade : A.neg(blade), expected, 1e-15));
    }
  // Trivector: e0^e1^e2 (basis blade 7) equals the antisymmetrised product.
  const MV e0 = A.basis_blade(1), e1 = A.basis_blade(2), e2 = A.basis_blade(4);
  auto p3 = [&](const MV& x, const MV& y, const MV& z) { return A.gp(A.gp(x, y), z); };
  MV anti = A.zero();
  anti = A.add(anti, p3(e0, e1, e2));
  anti = A.add(anti, p3(e1, e2, e0));
  anti = A.add(anti, p3(e2, e0, e1));
  anti = A.sub(anti, p3(e1, e0, e2));
  anti = A.sub(anti, p3(e0, e2, e1));
  anti = A.sub(anti, p3(e2, e1, e0));
  EXPECT_TRUE(mv_near(A.scale(anti, 1.0 / 6.0), A.basis_blade(7), 1e-14));
}

TEST(CliffordReference, ContractionIdentities) {
  std::mt19937 rng(99);
  for (const auto& [name, g] : all_metrics()) {
    SCOPED_TRACE(name);
    Algebra A(g);
    for (int trial = 0; trial < 3; ++trial) {
      const MV x = random_mv(A, rng), y = random_mv(A, rng), z = random_mv(A, rng);
      const MV a = random_vector(A, rng);
      // rc(x, y) = reverse(lc(reverse(y), reverse(x)))
      EXPECT_TRUE(mv_near(A.rc(x, y), A.reverse(A.lc(A.reverse(y), A.reverse(x))), 1e-13));
      // (x ^ y) _| z = x _| (y _| z)
      EXPECT_TRUE(mv_near(A.lc(A.outer(x, y), z), A.lc(x, A.lc(y, z)), 1e-12));
      // a x = a _| x + a ^ x for a vector a
      EXPECT_TRUE(mv_near(A.gp(a, x), A.add(A.lc(a, x), A.outer(a, x)), 1e-13));
      EXPECT_TRUE(mv_near(A.gp(x, a), A.add(A.rc(x, a), A.outer(x, a)), 1e-13));
      // <xy>_0 is symmetric
      EXPECT_NEAR(A.scalar_product(x, y), A.scalar_product(y, x), 1e-13);
      EXPECT_NEAR(A.scalar_product(x, y), A.gp(x, y)[0], 1e-13);
      // scalars: lc(s, x) = s x, Hestenes inner with a scalar vanishes
      EXPECT_TRUE(mv_near(A.lc(A.scalar(2.0), x), A.scale(x, 2.0), 1e-15));
      EXPECT_TRUE(mv_near(A.hestenes_inner(A.scalar(2.0), x), A.zero(), 0.0));
      EXPECT_TRUE(mv_near(A.hestenes_inner(x, A.scalar(2.0)), A.zero(), 0.0));
      // Without scalar parts, Hestenes inner = lc + rc minus the equal-grade
      // (grade-0) terms, which both contractions contain.
      const MV x0 = A.sub(x, A.grade(x, 0)), y0 = A.sub(y, A.grade(y, 0));
      MV expect = A.add(A.lc(x0, y0), A.rc(x0, y0));
      expect[0] -= A.scalar_product(x0, y0);
      EXPECT_TRUE(mv_near(A.hestenes_inner(x0, y0), expect, 1e-13));
    }
  }
  // Euclidean example: e1 _| (e1^e2) = e2, (e1^e2) |_ e2 = e1, e2 _| e1 = 0.
  Algebra E(euclidean(3));
  EXPECT_TRUE(mv_near(E.lc(E.basis_blade(1), E.basis_blade(3)), E.basis_blade(2), 0.0));
  EXPECT_TRUE(mv_near(E.rc(E.basis_blade(3), E.basis_blade(2)), E.basis_blade(1), 0.0));
  EXPECT_TRUE(mv_near(E.lc(E.basis_blade(3), E.basis_blade(1)), E.zero(), 0.0));
}

TEST(CliffordReference, ConformalPoints) {
  const Metric g = conformal();
  Algebra A(g);
  auto point = [&](double x, double y, double z) { return A.vector({1.0, x, y, z, 0.5 * (x * x + y * y + z * z)}); };
  const MV no = A.basis_blade(kNo), ni = A.basis_blade(kNi);
  EXPECT_TRUE(mv_near(A.gp(no, no), A.zero(), 0.0));
  EXPECT_TRUE(mv_near(A.gp(ni, ni), A.zero(), 0.0));
  EXPECT_NEAR(A.scalar_product(no, ni), -1.0, 0.0);
  // no ni + ni no = -2
  EXPECT_TRUE(mv_near(A.add(A.gp(no, ni), A.gp(ni, no)), A.scalar(-2.0), 0.0));

  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 10; ++trial) {
    const double x[3] = {u(rng), u(rng), u(rng)}, y[3] = {u(rng), u(rng), u(rng)};
    const MV P = point(x[0], x[1], x[2]), Q = point(y[0], y[1], y[2]);
    EXPECT_TRUE(mv_near(A.gp(P, P), A.zero(), 1e-14));
    double d2 = 0.0;
    for (int i = 0; i < 3; ++i) d2 += (x[i] - y[i]) * (x[i] - y[i]);
    EXPECT_NEAR(A.scalar_product(P, Q), -0.5 * d2, 1e-13);
    EXPECT_TRUE(mv_near(A.lc(P, Q), A.scalar(-0.5 * d2), 1e-13));
    // P . ni = -1 (normalised point)
    EXPECT_NEAR(A.scalar_product(P, ni), -1.0, 1e-15);
  }
}

TEST(CliffordReference, GeneralInverse) {
  std::mt19937 rng(31337);
  for (const auto& [name, g] : all_metrics()) {
    SCOPED_TRACE(name);
    Algebra A(g);
    for (int trial = 0; trial < 3; ++trial) {
      const MV a = random_mv(A, rng);
      const MV ai = A.inverse_general(a);
      EXPECT_TRUE(mv_near(A.gp(ai, a), A.scalar(1.0), 1e-10));
      EXPECT_TRUE(mv_near(A.gp(a, ai), A.scalar(1.0), 1e-10));
    }
    // For a non-null vector the inverse is a / a^2 = versor_inverse(a).
    MV v = random_vector(A, rng);
    if (std::abs(A.norm2(v)) > 1e-3) {
      EXPECT_TRUE(mv_near(A.inverse_general(v), A.versor_inverse(v), 1e-12));
      EXPECT_TRUE(mv_near(A.inverse_general(v), A.scale(v, 1.0 / A.gp(v, v)[0]), 1e-12));
    }
  }
  // Singular elements throw.
  Algebra E(euclidean(3));
  EXPECT_THROW(E.inverse_general(E.add(E.scalar(1.0), E.basis_blade(1))), std::domain_error);
  EXPECT_THROW(E.inverse_general(E.zero()), std::domain_error);
  Algebra C(conformal());
  EXPECT_THROW(C.inverse_general(C.basis_blade(kNi)), std::domain_error);
  EXPECT_THROW(C.versor_inverse(C.basis_blade(kNo)), std::domain_error);
}

TEST(CliffordReference, DualUndual) {
  std::mt19937 rng(4242);
  for (const auto& [name, g] : all_metrics()) {
    SCOPED_TRACE(name);
    Algebra A(g);
    const MV I = A.pseudoscalar();
    const MV Ii = A.inverse_general(I);
    EXPECT_TRUE(mv_near(A.gp(I, Ii), A.scalar(1.0), 1e-12));
    EXPECT_TRUE(mv_near(A.dual(A.scalar(1.0)), Ii, 1e-14));
    for (int trial = 0; trial < 3; ++trial) {
      const MV x = random_mv(A, rng);
      EXPECT_TRUE(mv_near(A.undual(A.dual(x)), x, 1e-11));
      EXPECT_TRUE(mv_near(A.dual(A.undual(x)), x, 1e-11));
      // contraction onto the pseudoscalar is the geometric product
      EXPECT_TRUE(mv_near(A.dual(x), A.gp(x, Ii), 1e-12));
    }
  }
  // Euclidean 3D: dual(e1) = e1 I^-1 = -e2^e3 (I^-1 = -I)
  Algebra E(euclidean(3));
  EXPECT_TRUE(mv_near(E.dual(E.basis_blade(1)), E.neg(E.basis_blade(6)), 1e-15));
  EXPECT_TRUE(mv_near(E.undual(E.basis_blade(1)), E.basis_blade(6), 0.0));
}

// The complement needs no metric: the same in every metric, degenerate
// (projective) included, with B ^ complement(B) = I blade by blade.
TEST(CliffordReference, Complement) {
  std::mt19937 rng(4343);
  std::vector<NamedMetric> metrics = all_metrics();
  metrics.push_back({"pga3", diagonal({0.0, 1.0, 1.0, 1.0})});
  for (const auto& [name, g] : metrics) {
    SCOPED_TRACE(name);
    Algebra A(g);
    for (unsigned b = 0; b < unsigned(A.size()); ++b)
      EXPECT_TRUE(mv_near(A.outer(A.basis_blade(b), A.complement(A.basis_blade(b))), A.pseudoscalar(), 0.0))
          << "blade " << b;
    for (int trial = 0; trial < 3; ++trial) {
      const MV x = random_mv(A, rng), y = random_mv(A, rng);
      EXPECT_TRUE(mv_near(A.uncomplement(A.complement(x)), x, 0.0));
      EXPECT_TRUE(mv_near(A.complement(A.uncomplement(x)), x, 0.0));
      EXPECT_TRUE(mv_near(A.commutator(x, y), A.neg(A.commutator(y, x)), 1e-12));
    }
    EXPECT_TRUE(mv_near(A.regressive(A.pseudoscalar(), A.pseudoscalar()), A.pseudoscalar(), 0.0));
  }
  // Euclidean 3D: complement(e1) = e2^e3, complement(e2) = e3^e1 = -e1^e3.
  Algebra E(euclidean(3));
  EXPECT_TRUE(mv_near(E.complement(E.basis_blade(1)), E.basis_blade(6), 0.0));
  EXPECT_TRUE(mv_near(E.complement(E.basis_blade(2)), E.neg(E.basis_blade(5)), 0.0));
  EXPECT_TRUE(mv_near(E.complement(E.scalar(1.0)), E.pseudoscalar(), 0.0));
  // The meet of the planes e1^e2 and e2^e3 in 3D is their common line e2 (up to sign: here +).
  EXPECT_TRUE(mv_near(E.regressive(E.basis_blade(3), E.basis_blade(6)), E.basis_blade(2), 0.0));
}

TEST(CliffordReference, NormsAndVersors) {
  Algebra E(euclidean(3));
  const MV v = E.vector({3.0, 4.0, 0.0});
  EXPECT_NEAR(E.norm2(v), 25.0, 1e-14);
  EXPECT_NEAR(E.norm(v), 5.0, 1e-14);
  EXPECT_NEAR(E.norm2(E.basis_blade(3)), 1.0, 0.0);  // e12 ~e12 = 1
  // Reflection in the plane orthogonal to e1: -e1 x e1^-1 negates e1 only.
  const MV e1 = E.basis_blade(1);
  const MV x = E.vector({1.0, 2.0, 3.0});
  EXPECT_TRUE(mv_near(E.neg(E.apply_versor(e1, x)), E.vector({-1.0, 2.0, 3.0}), 1e-14));

  Algebra M(minkowski());
  const MV t = M.basis_blade(1), s = M.basis_blade(2);
  EXPECT_NEAR(M.norm2(t), 1.0, 0.0);
  EXPECT_NEAR(M.norm2(s), -1.0, 0.0);
  EXPECT_NEAR(M.norm(s), 1.0, 0.0);
  EXPECT_TRUE(mv_near(M.versor_inverse(s), M.neg(s), 0.0));
}

TEST(CliffordReference, ExpOfEuclideanBivectorIsRotor) {
  Algebra A(euclidean(3));
  const MV e1 = A.basis_blade(1), e2 = A.basis_blade(2), e3 = A.basis_blade(4);
  const MV e12 = A.basis_blade(3);
  for (double theta : {0.0, 0.1, 0.7, 1.0, kPi / 2, 2.0, 3.0, kPi, 4.5, 6.0}) {
    SCOPED_TRACE(theta);
    const MV R = A.exp(A.scale(e12, theta / 2));
    MV expected = A.scalar(std::cos(theta / 2));
    expected[3] = std::sin(theta / 2);
    EXPECT_TRUE(mv_near(R, expected, 1e-13));
    EXPECT_NEAR(A.norm2(R), 1.0, 1e-13);
    EXPECT_TRUE(mv_near(A.versor_inverse(R), A.reverse(R), 1e-13));
    // R = exp(theta/2 e12): R e1 R^-1 = cos(theta) e1 - sin(theta) e2, i.e.
    // rotation by theta in the e2 -> e1 sense; exp(-theta/2 e12) rotates e1
    // towards e2.
    EXPECT_TRUE(mv_near(A.apply_versor(R, e1), A.vector({std::cos(theta), -std::sin(theta), 0.0}), 1e-13));
    const MV Rm = A.exp(A.scale(e12, -theta / 2));
    EXPECT_TRUE(mv_near(A.apply_versor(Rm, e1), A.vector({std::cos(theta), std::sin(theta), 0.0}), 1e-13));
    EXPECT_TRUE(mv_near(A.apply_versor(R, e3), e3, 1e-13));
  }
  (void)e2;
}

TEST(CliffordReference, ExpOtherCases) {
  // Minkowski boost: (e0 e1)^2 = +1, exp(phi e0e1) = cosh(phi) + sinh(phi) e0e1.
  Algebra M(minkowski());
  for (double phi : {0.3, 1.0, 2.5}) {
    MV expected = M.scalar(std::cosh(phi));
    expected[3] = std::sinh(phi);
    EXPECT_TRUE(mv_near(M.exp(M.scale(M.basis_blade(3), phi)), expected, 1e-13));
  }
  // Null bivector-like element in the conformal model: (e1 ni)^2 = 0, so
  // exp(e1 ni t/2) = 1 + t/2 e1 ni (a translator).
  Algebra C(conformal());
  const MV t = C.scale(C.gp(C.basis_blade(2), C.basis_blade(kNi)), 0.5 * 1.7);
  EXPECT_TRUE(mv_near(C.exp(t), C.add(C.scalar(1.0), t), 1e-14));
  // exp(0) = 1 and exp of a scalar.
  EXPECT_TRUE(mv_near(C.exp(C.zero()), C.scalar(1.0), 0.0));
  EXPECT_TRUE(mv_near(C.exp(C.scalar(2.0)), C.scalar(std::exp(2.0)), 1e-14));
  // exp(x) exp(-x) = 1 for a random element of a random metric.
  Algebra R(random_metric());
  std::mt19937 rng(8);
  const MV x = random_mv(R, rng, 0.1);
  EXPECT_TRUE(mv_near(R.gp(R.exp(x), R.exp(R.neg(x))), R.scalar(1.0), 1e-12));
}

TEST(CliffordReference, RejectsBadMetrics) {
  EXPECT_THROW(Algebra(Metric{{1.0, 0.5}, {0.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(Algebra(Metric{{1.0, 0.0}, {0.0}}), std::invalid_argument);
  EXPECT_THROW(Algebra(euclidean(9)), std::invalid_argument);
  Algebra A(euclidean(2));
  EXPECT_THROW(A.gp(MV(3, 0.0), A.zero()), std::invalid_argument);
  EXPECT_THROW(A.basis_blade(4), std::out_of_range);
}

}  // namespace
