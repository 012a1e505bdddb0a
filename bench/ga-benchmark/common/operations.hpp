// ga-benchmark's operations on a gaigen algebra, one expression each, for
// both implementations: A is NAME::impl<double>::specialized (every type its
// struct: the Gaigen solution) or ::generic (every type mv: GaigenGeneric).
// The suite's adapter headers call these, and tests/ga-benchmark checks each
// against the brute-force reference, so the benchmark times what is tested.
// The definitions are GATL's (the suite's reference solution): DotProduct is
// the grade |r - s| part of the geometric product (the Hestenes inner product
// where neither grade is 0, the geometric product where one is), Inversion
// and the inverse in InverseGeometricProduct are ~B / <B ~B>_0 (exact for the
// suite's blades), Normalization is A / sqrt(|<A ~A>_0|), Dualization A I^-1
// and Undualization A I.
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>
#include <vector>

namespace gaigen_gabm {

template <std::size_t N>
using factors = std::vector<std::array<double, N>>;

// A value of the algebra from a plain F (a function whose value is a scalar
// returns F), so that it can enter the next product.
template <class A, class T>
auto lift(const T& x) {
  if constexpr (std::is_arithmetic_v<T>)
    return A::from(typename A::typed::kvector0{typename A::F(x)});
  else
    return x;
}

template <class A, std::size_t N>
auto make_vector(const std::array<double, N>& c) {
  return [&]<std::size_t... I>(std::index_sequence<I...>) { return A::from(typename A::typed::kvector1{c[I]...}); }
  (std::make_index_sequence<N>{});
}

template <class A, std::size_t J, std::size_t K, class B, std::size_t N>
auto outer_of_factors(const B& b, const factors<N>& f) {
  if constexpr (J == K)
    return b;
  else
    return outer_of_factors<A, J + 1, K>(op(b, make_vector<A>(f[J])), f);
}

// The suite's MakeBlade: f1 ^ f2 ^ ... ^ fK ^ scalar (GATL's order), the
// factors' coordinates in basis order.
template <class A, int K, std::size_t N>
auto make_blade(double scalar, const factors<N>& f) {
  const auto s = A::from(typename A::typed::kvector0{scalar});
  if constexpr (K == 0)
    return s;
  else
    return op(outer_of_factors<A, 1, K>(make_vector<A>(f[0]), f), s);
}

// Binary operations: LeftGrade and RightGrade are the arguments' grades.
template <int LeftGrade, int RightGrade>
struct binary {
  static auto Addition(const auto& a, const auto& b) { return add(a, b); }
  static auto CommutatorProduct(const auto& a, const auto& b) { return cp(a, b); }
  static auto DotProduct(const auto& a, const auto& b) {
    if constexpr (LeftGrade == 0 || RightGrade == 0)
      return gp(a, b);
    else
      return hip(a, b);
  }
  static auto GeometricProduct(const auto& a, const auto& b) { return gp(a, b); }
  static auto HestenesInnerProduct(const auto& a, const auto& b) { return hip(a, b); }
  template <class A>
  static auto InverseGeometricProduct(const auto& a, const auto& b) {
    return gp(a, lift<A>(versor_inverse(b)));
  }
  static auto LeftContraction(const auto& a, const auto& b) { return lc(a, b); }
  static auto OuterProduct(const auto& a, const auto& b) { return op(a, b); }
  static auto RegressiveProduct(const auto& a, const auto& b) { return rp(a, b); }
  static auto RightContraction(const auto& a, const auto& b) { return rc(a, b); }
  static auto ScalarProduct(const auto& a, const auto& b) { return sp(a, b); }
  static auto Subtraction(const auto& a, const auto& b) { return sub(a, b); }
};

// Unary operations.
inline auto CliffordConjugation(const auto& a) { return conjugate(a); }
inline auto Dualization(const auto& a) { return dual(a); }
inline auto GradeInvolution(const auto& a) { return involution(a); }
inline auto Inversion(const auto& a) { return versor_inverse(a); }
inline auto Normalization(const auto& a) { return normalize(a); }
inline auto Reversion(const auto& a) { return reverse(a); }
inline auto SquaredReverseNorm(const auto& a) { return norm2(a); }
inline auto UnaryMinus(const auto& a) { return neg(a); }
inline const auto& UnaryPlus(const auto& a) { return a; }  // by reference, as GATL's adapter returns it
inline auto Undualization(const auto& a) { return undual(a); }

}  // namespace gaigen_gabm
