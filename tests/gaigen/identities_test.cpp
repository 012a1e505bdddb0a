// Algebraic identities on the generated code, and the ties between the
// specialized and generic implementations (conversions, fallbacks).
#include <gtest/gtest.h>

#include <random>

#include "c3ga.hpp"
#include "e3ga.hpp"
#include "h3ga.hpp"

namespace {

template <class MV>
MV random_full(std::mt19937& rng, unsigned grades) {
  std::uniform_real_distribution<double> u(-1, 1);
  using F = std::remove_reference_t<decltype(MV().c[0])>;
  F full[std::size(MV().c)];
  for (auto& x : full) x = F(u(rng));
  return MV::from_full(full, grades);
}

template <class MV>
double distance(const MV& a, const MV& b) {
  double d = 0;
  for (unsigned blade = 0; blade < std::size(MV().c); ++blade)
    d = std::max(d, std::abs(double(a.get(blade) - b.get(blade))));
  return d;
}

template <class MV>
void check_identities(int dimension) {
  std::mt19937 rng(42);
  const unsigned all = (1u << (dimension + 1)) - 1;
  for (int t = 0; t < 20; ++t) {
    MV a = random_full<MV>(rng, all), b = random_full<MV>(rng, all), c = random_full<MV>(rng, all);
    EXPECT_LT(distance(gp(gp(a, b), c), gp(a, gp(b, c))), 1e-12) << "associativity";
    EXPECT_LT(distance(reverse(gp(a, b)), gp(reverse(b), reverse(a))), 1e-12) << "reverse of a product";
    EXPECT_LT(distance(undual(dual(a)), a), 1e-12) << "undual(dual(x))";
    EXPECT_LT(distance(dual(undual(a)), a), 1e-12) << "dual(undual(x))";
    MV u = random_full<MV>(rng, 2u), v = random_full<MV>(rng, 2u);
    MV uv = gp(u, v), vu = gp(v, u);
    EXPECT_LT(distance(op(u, v), scale(sub(uv, vu), 0.5)), 1e-12) << "u ^ v = (uv - vu)/2";
    EXPECT_LT(distance(lc(u, v), scale(add(uv, vu), 0.5)), 1e-12) << "u . v = (uv + vu)/2";
    EXPECT_LT(distance(gp(u, versor_inverse(u)), MV(1.0)), 1e-10) << "u u^-1 = 1";
    EXPECT_LT(distance(gp(a, inverse(a)), MV(1.0)), 1e-8) << "a a^-1 = 1 (general inverse)";
  }
}

TEST(Identities, E3ga) { check_identities<e3ga::f64::mv>(3); }
TEST(Identities, H3ga) { check_identities<h3ga::f64::mv>(4); }
TEST(Identities, C3ga) { check_identities<c3ga::f64::mv>(5); }

using namespace c3ga::f64;

normalizedPoint point(double x, double y, double z) { return normalizedPoint{x, y, z, 0.5 * (x * x + y * y + z * z)}; }

TEST(Conformal, PointsAreNullAndTheirInnerProductIsMinusHalfSquaredDistance) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int t = 0; t < 50; ++t) {
    double p[3] = {u(rng), u(rng), u(rng)}, q[3] = {u(rng), u(rng), u(rng)};
    normalizedPoint P = point(p[0], p[1], p[2]), Q = point(q[0], q[1], q[2]);
    double d2 = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
    EXPECT_NEAR(double(lc(P, P)), 0.0, 1e-12 * (1 + d2));  // a fallback: lc(normalizedPoint, normalizedPoint)
    EXPECT_NEAR(double(lc(P, Q)), -0.5 * d2, 1e-12 * (1 + d2));
    EXPECT_NEAR(lc(vector{1, p[0], p[1], p[2], P.ni}, vector{1, q[0], q[1], q[2], Q.ni}), -0.5 * d2, 1e-12 * (1 + d2));
  }
}

TEST(Fallbacks, AreCorrectAndCounted) {
  c3ga::reset_fallbacks();
  normalizedPoint P = point(1, 2, 3), Q = point(-1, 0, 2);
  mv generic = lc(P, Q);  // no specialization for this pair
  EXPECT_DOUBLE_EQ(double(generic), -0.5 * (4 + 4 + 1));
  bool found = false;
  for (const auto& r : c3ga::fallback_report())
    if (r.function == "lc" && r.arguments == "normalizedPoint, normalizedPoint") found = r.count == 1;
  EXPECT_TRUE(found);
  EXPECT_EQ(c3ga::fallback_total(), 1u);
  (void)lc(vector{1, 0, 0, 0, 0}, vector{0, 0, 0, 0, 1});  // specialized: not counted
  EXPECT_EQ(c3ga::fallback_total(), 1u);
}

TEST(Conversions, RoundTripAndConstantCoordinates) {
  versor V = from_mv<versor>(
      gp(exp(dualLine{0.1, 0.2, -0.3, 0, 0, 0}), translator{0.5, -1, 2}));  // a fallback: gp(versor, translator)
  mv m = to_mv(V);
  versor back = from_mv<versor>(m);
  for (unsigned b : versor::blades) EXPECT_EQ(back.get(b), V.get(b));
  mv p = to_mv(point(1, 2, 3));
  EXPECT_EQ(p.get(c3ga::blade::no), 1.0);  // the constant coordinate reaches the generic form
}

TEST(Versors, TimesInverseIsOneAndApplicationMatchesGeneric) {
  versor V = from_mv<versor>(
      gp(exp(dualLine{0.3, -0.2, 0.5, 0, 0, 0}), translator{1.5, -0.5, 2}));  // a fallback: gp(versor, translator)
  mv one = gp(to_mv(V), to_mv(versor_inverse(V)));
  EXPECT_NEAR(one.get(0), 1.0, 1e-12);
  for (unsigned b = 1; b < 32; ++b) EXPECT_NEAR(one.get(b), 0.0, 1e-12);
  line l = op(op(point(1, 2, 3), point(-2, 0, 1)), niType{});
  line specialized = apply_versor(V, l);
  mv generic = apply_versor(to_mv(V), to_mv(l));
  for (unsigned b = 0; b < 32; ++b) EXPECT_NEAR(specialized.get(b), generic.get(b), 1e-12);
}

TEST(Listing, SpecializedFunctionsAreListed) {
  EXPECT_GT(std::size(c3ga::f64::specialized_functions), 40u);
  EXPECT_STREQ(e3ga::f64::specialized_functions[0].signature, "apply_versor(rotor, vector)");
}

}  // namespace

namespace {

// A computation written once against the implementation traits runs in both.
template <class A>
typename A::F point_distance_squared(typename A::F x, typename A::F y, typename A::F z) {
  using F = typename A::F;
  using P = typename A::typed::normalizedPoint;
  auto p = A::from(P{x, y, z, F(0.5) * (x * x + y * y + z * z)});
  auto o = A::from(P{0, 0, 0, 0});
  return F(-2) * F(lc(p, o));
}

TEST(Traits, OneComputationInBothImplementations) {
  EXPECT_DOUBLE_EQ((point_distance_squared<c3ga::impl<double>::specialized>(1, 2, 2)), 9.0);
  EXPECT_DOUBLE_EQ((point_distance_squared<c3ga::impl<double>::generic>(1, 2, 2)), 9.0);
  EXPECT_FLOAT_EQ(point_distance_squared<c3ga::impl<float>::generic>(1, 2, 2), 9.0f);
  EXPECT_EQ(c3ga::impl<double>::generic::ni().get(c3ga::blade::ni), 1.0);
}

}  // namespace
