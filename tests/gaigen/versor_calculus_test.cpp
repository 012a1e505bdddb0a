// exp, log, sqrt and normalize (docs/spec-format.md) by their edge cases,
// each by name, and by the properties they must have on random inputs with
// fixed seeds: exp(log(M)) = M, log(exp(B)) = B inside the principal branch,
// sqrt(V) sqrt(V) = V; exp against the products of the two commuting parts'
// exponentials, computed here from cos, sin, cosh and sinh; and pgau, the
// issue's PGA spec, without a fallback.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "generated_checks.hpp"
#include "h3ga.hpp"
#include "pgau_testing.hpp"
#include "run_command.hpp"
#include "sta.hpp"

namespace {

using checks::RMV;

const checks::Ref& pga_reference() {
  static const checks::Ref ref({{0, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}});
  return ref;
}

template <class T>
RMV ref_of(const T& x) {
  return checks::to_ref(to_mv(x), 16);
}
RMV ref_of(const pgau::f64::mv& x) { return checks::to_ref(x, 16); }

double max_difference(const RMV& a, const RMV& b) {
  double m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

// A random line: a rotation axis of angle up to 'angle' and a translation.
pgau::f64::line random_line(std::mt19937& rng, double angle) {
  std::uniform_real_distribution<double> u(-1, 1);
  double d[3] = {u(rng), u(rng), u(rng)};
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), scale = angle * std::abs(u(rng)) / n;
  return {u(rng), u(rng), u(rng), d[0] * scale, d[1] * scale, d[2] * scale};
}

// ---- pgau: the spec ----

TEST(pgau, SummaryShowsNoFallback) {
  const Outcome r =
      run_command(std::string(GAIGEN_EXE) + " " + PGAU_SPEC + " --out " + TEST_TMP_DIR + "/pgau_summary --summary");
  ASSERT_EQ(r.status, 0) << r.output;
  for (const char* f : {"exp(line)", "log(motor)", "sqrt(motor)", "normalize(motor)", "cp(line, line)",
                        "rp(point, point)", "complement(point)"})
    EXPECT_NE(r.output.find(f), std::string::npos) << f << " is not in the summary:\n" << r.output;
  EXPECT_EQ(r.output.find("not specialized"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("falls back"), std::string::npos) << r.output;
}

// ---- exp: the closed form against the two commuting parts' exponentials ----

// exp(a e0^e1 + b e2^e3) in h3ga (4D Euclidean, generic) is
// (cos a + sin a e0^e1)(cos b + sin b e2^e3): isoclinic (a = b), nearly so,
// one plane, and both angles near 0, where the coefficients' divided
// differences and sin(x) / x would cancel if taken naively.
TEST(versor_calculus, ExpOfA4DRotationInTwoPlanes) {
  using h3ga::f64::mv;
  const double cases[][2] = {{0.7, 0.7},   {0.7, 0.7 + 1e-9}, {0.7, 0.7 + 1e-5}, {1.3, 0.2}, {2.9, 0},
                             {1e-9, 3e-9}, {1e-5, 1e-5},      {3.0, 3.0},        {0, 0}};
  for (const auto& [a, b] : cases) {
    SCOPED_TRACE(std::to_string(a) + ", " + std::to_string(b));
    const mv e01 = to_mv(h3ga::f64::line{1, 0, 0, 0, 0, 0}), e23 = to_mv(h3ga::f64::line{0, 0, 0, 1, 0, 0});
    const mv B = add(scale(e01, a), scale(e23, b));
    const mv expected =
        gp(add(mv(std::cos(a)), scale(e01, std::sin(a))), add(mv(std::cos(b)), scale(e23, std::sin(b))));
    EXPECT_LE(max_difference(checks::to_ref(exp(B), 16), checks::to_ref(expected, 16)), 4e-16);
  }
}

// exp(a t^x + b y^z) in sta (specialized): (cosh a + sinh a t^x)(cos b + sin b y^z),
// u and v = s +- sqrt(w2) complex conjugates.
TEST(versor_calculus, ExpOfALorentzBivector) {
  using namespace sta::f64;
  const double cases[][2] = {{0.5, 0.7}, {2.0, 3.0}, {1e-8, 2e-8}, {0.3, 0}, {0, 0.3}, {1.0, 1.0}};
  for (const auto& [a, b] : cases) {
    SCOPED_TRACE(std::to_string(a) + ", " + std::to_string(b));
    const mv tx = to_mv(bivector{1, 0, 0, 0, 0, 0}), yz = to_mv(bivector{0, 0, 0, 1, 0, 0});
    const mv expected =
        gp(add(mv(std::cosh(a)), scale(tx, std::sinh(a))), add(mv(std::cos(b)), scale(yz, std::sin(b))));
    const double size = 1 + std::cosh(a);
    EXPECT_LE(max_difference(checks::to_ref(to_mv(exp(bivector{a, 0, 0, b, 0, 0})), 16), checks::to_ref(expected, 16)),
              4e-16 * size);
    EXPECT_LE(max_difference(checks::to_ref(exp(add(scale(tx, a), scale(yz, b))), 16), checks::to_ref(expected, 16)),
              4e-16 * size);
  }
}

// The screw motion exp(line) near 0: 1 + L + L L / 2 to round-off, and no
// cancellation in its coefficients (the rotation angle 1e-9).
TEST(versor_calculus, ExpOfALineNearZero) {
  using namespace pgau::f64;
  const line L{1e-9, -2e-9, 3e-9, 0.5e-9, 1e-9, -1e-9};
  const RMV l = ref_of(L), expected = pga_reference().add(pga_reference().add(pga_reference().scalar(1), l),
                                                          pga_reference().scale(pga_reference().gp(l, l), 0.5));
  EXPECT_LE(max_difference(ref_of(exp(L)), expected), 1e-24 + 2e-16 * 1e-9);
  EXPECT_LE(max_difference(ref_of(exp(to_mv(L))), expected), 1e-24 + 2e-16 * 1e-9);
}

// ---- log: the edge cases by name ----

TEST(versor_calculus, LogOfTheIdentityIsZero) {
  using namespace pgau::f64;
  const motor one{1, 0, 0, 0, 0, 0, 0, 0};
  for (const RMV& x : {ref_of(log(one)), ref_of(log(to_mv(one)))})
    for (double c : x) EXPECT_EQ(c, 0.0);
}

// A pure translation, 1 + d e0^e1 + ..., has the ideal line d as its log.
TEST(versor_calculus, LogOfATranslationIsItsIdealLine) {
  using namespace pgau::f64;
  const motor t{1, 0.5, -2, 3, 0, 0, 0, 0};
  const RMV expected = ref_of(line{0.5, -2, 3, 0, 0, 0});
  EXPECT_LE(max_difference(ref_of(log(t)), expected), 1e-15);
  EXPECT_LE(max_difference(ref_of(log(to_mv(t))), expected), 1e-15);
}

// V = -1 = exp(pi P) for every unit plane P: log returns pi e1^e2, the first
// basis 2-blade (in bitmap order) whose square is -1; sqrt returns e1^e2.
TEST(versor_calculus, LogOfARotationByPiIsPiE12) {
  using namespace pgau::f64;
  const motor minus_one{-1, 0, 0, 0, 0, 0, 0, 0};
  const RMV expected = ref_of(line{0, 0, 0, 0, 0, std::numbers::pi});
  EXPECT_LE(max_difference(ref_of(log(minus_one)), expected), 1e-15);
  EXPECT_LE(max_difference(ref_of(log(to_mv(minus_one))), expected), 1e-15);
  const RMV root = ref_of(motor{0, 0, 0, 0, 0, 0, 1, 0});
  EXPECT_LE(max_difference(ref_of(sqrt(minus_one)), root), 1e-15);
  EXPECT_LE(max_difference(ref_of(sqrt(to_mv(minus_one))), root), 1e-15);
}

// Angles near 0: log(exp(L)) = L to a relative 1e-15, where sin(x) / x taken
// as written would lose every digit.
TEST(versor_calculus, LogAtAnglesNearZero) {
  using namespace pgau::f64;
  for (double size : {1e-4, 1e-8, 1e-12, 1e-160}) {
    SCOPED_TRACE(size);
    const line L{size, -2 * size, 3 * size, 0.5 * size, size, -size};
    EXPECT_LE(max_difference(ref_of(log(exp(L))), ref_of(L)), 2e-15 * size);
    EXPECT_LE(max_difference(ref_of(log(exp(to_mv(L)))), ref_of(L)), 2e-15 * size);
  }
}

// A value that is not an even versor: the generic log and sqrt return NaN;
// the specialized ones do not check (docs/spec-format.md).
TEST(versor_calculus, LogOfANonVersorIsNaNInTheGeneric) {
  using namespace pgau::f64;
  const mv odd = to_mv(point{1, 2, 3, 1});
  const mv not_versor =
      add(to_mv(motor{1, 0, 0, 0, 0.5, 0, 0, 0}), to_mv(motor{0, 0, 0, 0, 0, 0, 0, 0.7}));  // ~V V = 1.25 + 1.4 I
  for (const mv& x : {odd, add(odd, mv(1.0))}) {
    EXPECT_TRUE(std::isnan(log(x).get(0)));
    EXPECT_TRUE(std::isnan(sqrt(x).get(0)));
  }
  EXPECT_TRUE(std::isnan(log(not_versor).get(0)));
  EXPECT_TRUE(std::isnan(sqrt(not_versor).get(0)));
  EXPECT_FALSE(std::isnan(log(normalize(not_versor)).get(0))) << "normalize makes it a motor";
}

// ---- the properties on random inputs ----

// log(exp(B)) = B inside the principal branch: PGA lines with a rotation
// angle below pi (the motor's rotor angle), in both implementations.
TEST(versor_calculus, LogOfExpIsTheLineInThePrincipalBranch) {
  using namespace pgau::f64;
  std::mt19937 rng(29);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE(trial);
    const line L = random_line(rng, 3.0);
    EXPECT_LE(max_difference(ref_of(log(exp(L))), ref_of(L)), 1e-13);
    EXPECT_LE(max_difference(ref_of(log(exp(to_mv(L)))), ref_of(L)), 1e-13);
  }
}

// exp(log(M)) = M and sqrt(M) sqrt(M) = M for random motors, M = exp(L1) exp(L2)
// (any angle), both implementations; normalize(M) ~normalize(M) = 1 for
// any even M (a dual-number norm).
TEST(versor_calculus, ExpOfLogAndSquareOfSqrtAreTheMotor) {
  using namespace pgau::f64;
  const checks::Ref& ref = pga_reference();
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 200; ++trial) {
    SCOPED_TRACE(trial);
    const motor M = gp(exp(random_line(rng, 3.0)), exp(random_line(rng, 3.0)));
    EXPECT_LE(max_difference(ref_of(exp(log(M))), ref_of(M)), 1e-12);
    EXPECT_LE(max_difference(ref_of(exp(log(to_mv(M)))), ref_of(M)), 1e-12);
    const motor R = sqrt(M);
    EXPECT_LE(max_difference(ref_of(gp(R, R)), ref_of(M)), 1e-12);
    EXPECT_LE(max_difference(ref.gp(ref_of(sqrt(to_mv(M))), ref_of(sqrt(to_mv(M)))), ref_of(M)), 1e-12);
    const motor any{u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng), u(rng)};
    const RMV n = ref_of(normalize(any));
    EXPECT_LE(max_difference(ref.gp(n, ref.reverse(n)), ref.scalar(1)), 1e-12);
  }
}

// The specialized log of a motor is the real closed form (V4 V4 = 0: a
// Study number, atan2 and its dual-number derivative); the generic log is
// the general decomposition in complex arithmetic. They agree on random
// motors of every size of angle: near 0 on both sides of the closed form's
// series (r = 1/16), near pi, and scaled by rho (log(rho M) = log(M)); in
// float, the closed form against the double generic, to float's rounding of
// the input times the log's condition.
TEST(versor_calculus, ClosedFormLogOfAMotorIsTheGeneralLog) {
  std::mt19937 rng(37);
  std::uniform_real_distribution<double> u(-1, 1);
  for (double angle : {1e-9, 1e-3, 0.12, 0.13, 1.0, 3.0, 3.14}) {
    SCOPED_TRACE(angle);
    for (int trial = 0; trial < 50; ++trial) {
      const pgau::f64::motor unit = pgau::f64::exp(random_line(rng, angle));
      const double rho = trial % 2 ? 1.0 : 0.25 + 4 * std::abs(u(rng));
      const pgau::f64::mv M = pgau::f64::scale(to_mv(unit), rho);
      const RMV general = ref_of(log(M)), size = ref_of(log(unit));
      const double tolerance = 1e-12 * (1 + max_difference(size, RMV(size.size(), 0.0)));
      EXPECT_LE(max_difference(ref_of(log(pgau::f64::from_mv<pgau::f64::motor>(M))), general), tolerance);
      // float: to the float rounding of M times the log's condition, theta / sin theta
      const double theta = std::atan2(std::hypot(unit.e2_e3, unit.e3_e1, unit.e1_e2), unit.scalar),
                   condition = theta > 0 ? theta / std::max(std::sin(theta), 1e-3 * theta) : 1;
      const pgau::f64::motor m = pgau::f64::from_mv<pgau::f64::motor>(M);
      const pgau::f32::line l =
          log(pgau::f32::motor{float(m.scalar), float(m.e0_e1), float(m.e0_e2), float(m.e0_e3), float(m.e2_e3),
                               float(m.e3_e1), float(m.e1_e2), float(m.e0_e1_e2_e3)});
      EXPECT_LE(max_difference(ref_of(pgau::f64::line{l.e0_e1, l.e0_e2, l.e0_e3, l.e2_e3, l.e3_e1, l.e1_e2}), general),
                1e6 * tolerance * condition);
    }
  }
}

// log(rho V) = log(V) for a versor of any norm rho: the 4-vector term's
// coefficient x scales as 1 / rho^2. PGA motors (generic) and 4D rotations
// in two planes (h3ga, generic, V4 V4 != 0).
TEST(versor_calculus, LogOfAScaledVersorIsTheLogOfItsUnit) {
  std::mt19937 rng(41);
  for (double rho : {0.1, 3.0, 1e3}) {
    SCOPED_TRACE(rho);
    for (int trial = 0; trial < 20; ++trial) {
      const pgau::f64::motor M = gp(pgau::f64::exp(random_line(rng, 3.0)), pgau::f64::exp(random_line(rng, 3.0)));
      EXPECT_LE(max_difference(ref_of(log(pgau::f64::scale(to_mv(M), rho))), ref_of(log(to_mv(M)))), 1e-12);
    }
    using h3ga::f64::mv;
    const mv V = exp(to_mv(h3ga::f64::line{0.7, 0.1, -0.3, 0.4, 0.2, 0.5}));
    EXPECT_LE(max_difference(checks::to_ref(log(scale(V, rho)), 16), checks::to_ref(log(V), 16)), 1e-13);
  }
}

// Near V = -1: sqrt(exp(t e1^e2)) = exp(t / 2 e1^e2) for t up to pi - 1e-12,
// without the cancellation of 1 + cos t.
TEST(versor_calculus, SqrtNearARotationByPi) {
  using namespace pgau::f64;
  for (double t : {3.0, std::numbers::pi - 1e-6, std::numbers::pi - 1e-12}) {
    SCOPED_TRACE(t);
    const motor V = exp(line{0, 0, 0, 0, 0, t}), expected = exp(line{0, 0, 0, 0, 0, t / 2});
    EXPECT_LE(max_difference(ref_of(sqrt(V)), ref_of(expected)), 1e-15);
    EXPECT_LE(max_difference(ref_of(sqrt(to_mv(V))), ref_of(expected)), 1e-15);
    EXPECT_LE(max_difference(ref_of(log(V)), ref_of(line{0, 0, 0, 0, 0, t})), 1e-14);
  }
}

// 4D rotations in two planes (h3ga, generic): log(exp(B)) = B for angles
// with theta1 + theta2 < pi, isoclinic ones too, and sqrt through exp(log / 2).
TEST(versor_calculus, LogAndSqrtOfA4DRotationInTwoPlanes) {
  using h3ga::f64::mv;
  const double cases[][2] = {{0.7, 0.7}, {0.7, 0.7 + 1e-9}, {1.3, 0.2}, {2.9, 0.1}, {1e-9, 3e-9}, {0.4, 2.6}};
  const checks::Ref ref({{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}});
  for (const auto& [a, b] : cases) {
    SCOPED_TRACE(std::to_string(a) + ", " + std::to_string(b));
    const mv e01 = to_mv(h3ga::f64::line{1, 0, 0, 0, 0, 0}), e23 = to_mv(h3ga::f64::line{0, 0, 0, 1, 0, 0}),
             e02 = to_mv(h3ga::f64::line{0, 1, 0, 0, 0, 0}), e13 = to_mv(h3ga::f64::line{0, 0, 0, 0, 1, 0});
    // the two planes turned off the basis planes by a fixed rotation
    const mv turn = exp(scale(add(e02, e13), 0.3));
    const mv B = gp(gp(turn, add(scale(e01, a), scale(e23, b))), reverse(turn));
    const mv V = exp(B);
    EXPECT_LE(max_difference(checks::to_ref(log(V), 16), checks::to_ref(B, 16)), 1e-13);
    const mv R = sqrt(V);
    EXPECT_LE(max_difference(checks::to_ref(gp(R, R), 16), checks::to_ref(V, 16)), 1e-13);
  }
}

}  // namespace

GENERATED_ALGEBRA_TESTS(pgau, 5e-4, {{0, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}})
