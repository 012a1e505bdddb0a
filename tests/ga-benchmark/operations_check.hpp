// Checks ga-benchmark's operations on gaigen (bench/ga-benchmark/common/
// operations.hpp), as the suite calls them, against the brute-force
// reference built from the metric alone: every operation, every grade and
// pair of grades, on random blades made as the suite makes them.
#pragma once
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "generated_checks.hpp"
#include "operations.hpp"

namespace gabm_check {

using checks::Ref;
using checks::RMV;

// The suite's metrics, basis e1 .. eD then the model's extra vectors
// (bench/ga-benchmark/write_specs.py): 'e' Euclidean, 'c' conformal (no ni,
// no.ni = -1), 'm' Minkowski (ep em), 'h' homogeneous (e0).
inline std::vector<std::vector<double>> metric(char kind, int d) {
  const int n = d + (kind == 'e' ? 0 : kind == 'h' ? 1 : 2);
  std::vector<std::vector<double>> g(n, std::vector<double>(n, 0.0));
  for (int i = 0; i < n; ++i) g[i][i] = 1;
  if (kind == 'c') g[d][d] = g[d + 1][d + 1] = 0, g[d][d + 1] = g[d + 1][d] = -1;
  if (kind == 'm') g[d + 1][d + 1] = -1;
  return g;
}

template <class T>
RMV to_ref(const T& x, int size) {
  if constexpr (std::is_arithmetic_v<T>) {
    RMV r(size, 0.0);
    r[0] = x;
    return r;
  } else {
    return checks::to_ref(x, size);
  }
}

// The suite's random blade: a scalar in [-1, 1] and K factors, factor i
// being e_i plus random coordinates on e_K .. e_N.
template <std::size_t N>
struct random_blade {
  double scalar;
  gaigen_gabm::factors<N> factors;
  RMV reference(const Ref& ref) const {
    RMV r = ref.scalar(scalar);
    for (auto f = factors.rbegin(); f != factors.rend(); ++f)  // f1 ^ (f2 ^ ... (fK ^ s))
      r = ref.outer(ref.vector(std::vector<double>(f->begin(), f->end())), r);
    return r;
  }
};

template <std::size_t N>
random_blade<N> make_random_blade(int grade, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  random_blade<N> b{u(rng), {}};
  for (int i = 0; i < grade; ++i) {
    std::array<double, N> f{};
    f[i] = 1;
    for (std::size_t j = grade; j < N; ++j) f[j] = u(rng);
    b.factors.push_back(f);
  }
  return b;
}

constexpr double tolerance = 1e-12;
constexpr int samples = 8;

// Every binary operation on a and b (their references ra, rb, grades r, s)
// through Binary (gaigen_gabm::binary<R, S>, which needs only whether a
// grade is 0), and the unary ones on a where s is 0.
template <class A, class Binary, class V, class W>
void check_values(const Ref& ref, const V& a, const W& b, const RMV& ra, const RMV& rb, int r, int s,
                  const std::string& at) {
  using Bin = Binary;
  auto expect = [&](const char* what, const auto& got, const RMV& expected) {
    EXPECT_TRUE(checks::close(to_ref(got, ref.size()), expected, tolerance)) << what << ", " << at;
  };
  expect("Addition", Bin::Addition(a, b), ref.add(ra, rb));
  expect("CommutatorProduct", Bin::CommutatorProduct(a, b), ref.commutator(ra, rb));
  expect("DotProduct", Bin::DotProduct(a, b), r == 0 || s == 0 ? ref.gp(ra, rb) : ref.hestenes_inner(ra, rb));
  expect("GeometricProduct", Bin::GeometricProduct(a, b), ref.gp(ra, rb));
  expect("HestenesInnerProduct", Bin::HestenesInnerProduct(a, b), ref.hestenes_inner(ra, rb));
  if (std::abs(ref.norm2(rb)) > 1e-3)
    expect("InverseGeometricProduct", Bin::template InverseGeometricProduct<A>(a, b),
           ref.gp(ra, ref.versor_inverse(rb)));
  expect("LeftContraction", Bin::LeftContraction(a, b), ref.lc(ra, rb));
  expect("OuterProduct", Bin::OuterProduct(a, b), ref.outer(ra, rb));
  expect("RegressiveProduct", Bin::RegressiveProduct(a, b), ref.regressive(ra, rb));
  expect("RightContraction", Bin::RightContraction(a, b), ref.rc(ra, rb));
  expect("ScalarProduct", Bin::ScalarProduct(a, b), ref.scalar(ref.scalar_product(ra, rb)));
  expect("Subtraction", Bin::Subtraction(a, b), ref.sub(ra, rb));
  if (s != 0) return;  // the unary operations once per grade of a
  using namespace gaigen_gabm;
  expect("CliffordConjugation", CliffordConjugation(a), ref.conjugate(ra));
  expect("Dualization", Dualization(a), ref.dual(ra));
  expect("GradeInvolution", GradeInvolution(a), ref.involution(ra));
  if (std::abs(ref.norm2(ra)) > 1e-3) {
    expect("Inversion", Inversion(a), ref.versor_inverse(ra));
    expect("Normalization", Normalization(a), ref.scale(ra, 1 / ref.norm(ra)));
  }
  expect("Reversion", Reversion(a), ref.reverse(ra));
  expect("SquaredReverseNorm", SquaredReverseNorm(a), ref.scalar(ref.norm2(ra)));
  expect("UnaryMinus", UnaryMinus(a), ref.neg(ra));
  expect("UnaryPlus", UnaryPlus(a), ra);
  expect("Undualization", Undualization(a), ref.undual(ra));
}

// The blade made by the adapter, checked against its reference.
template <class A, int K, std::size_t N>
auto checked_blade(const Ref& ref, const random_blade<N>& b, const std::string& at) {
  const auto x = gaigen_gabm::make_blade<A, K>(b.scalar, b.factors);
  EXPECT_TRUE(checks::close(to_ref(x, ref.size()), b.reference(ref), tolerance)) << "MakeBlade, " << at;
  return x;
}

inline std::string where(const char* impl, int r, int s) {
  return std::string(impl) + ", grades " + std::to_string(r) + " and " + std::to_string(s);
}

// The specialized types: every grade pair is its own instance, as in the suite.
template <class A, std::size_t N>
void check_specialized(const Ref& ref, std::mt19937& rng) {
  [&]<std::size_t... P>(std::index_sequence<P...>) {
    (
        [&] {
          constexpr int r = int(P / (N + 1)), s = int(P % (N + 1));
          for (int k = 0; k < samples; ++k) {
            const auto ba = make_random_blade<N>(r, rng), bb = make_random_blade<N>(s, rng);
            const std::string at = where(A::name, r, s);
            const auto a = checked_blade<A, r>(ref, ba, at);
            const auto b = checked_blade<A, s>(ref, bb, at);
            check_values<A, gaigen_gabm::binary<r, s>>(ref, a, b, ba.reference(ref), bb.reference(ref), r, s, at);
          }
        }(),
        ...);
  }
  (std::make_index_sequence<(N + 1) * (N + 1)>{});
}

// The generic mv: one type for every grade, so one instance of each
// operation (two of DotProduct's, which depends on whether a grade is 0).
template <class A, std::size_t N>
void check_generic(const Ref& ref, std::mt19937& rng) {
  using mv = typename A::kvector0;
  auto blade = [&]<std::size_t... K>(std::index_sequence<K...>, int grade, const random_blade<N>& b,
                                     const std::string& at) {
    mv x;
    ((grade == int(K) ? void(x = checked_blade<A, int(K)>(ref, b, at)) : void()), ...);
    return x;
  };
  for (int r = 0; r <= int(N); ++r)
    for (int s = 0; s <= int(N); ++s)
      for (int k = 0; k < samples; ++k) {
        const auto ba = make_random_blade<N>(r, rng), bb = make_random_blade<N>(s, rng);
        const std::string at = where(A::name, r, s);
        const mv a = blade(std::make_index_sequence<N + 1>{}, r, ba, at);
        const mv b = blade(std::make_index_sequence<N + 1>{}, s, bb, at);
        if (r == 0 || s == 0)
          check_values<A, gaigen_gabm::binary<0, 0>>(ref, a, b, ba.reference(ref), bb.reference(ref), r, s, at);
        else
          check_values<A, gaigen_gabm::binary<1, 1>>(ref, a, b, ba.reference(ref), bb.reference(ref), r, s, at);
      }
}

enum impls { generic_only, both };

// Every operation in the generic implementation, and in the specialized one
// where asked (the specialized instances of the larger models take minutes
// to compile).
template <class I, std::size_t N, impls which>
void check_model(const std::vector<std::vector<double>>& metric) {
  const Ref ref(metric);
  std::mt19937 rng(31);
  check_generic<typename I::generic, N>(ref, rng);
  if constexpr (which == both) check_specialized<typename I::specialized, N>(ref, rng);
}

}  // namespace gabm_check
