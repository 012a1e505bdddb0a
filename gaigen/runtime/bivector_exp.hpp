// Fixed runtime code of every generated header (each float namespace, F
// given): the four coefficients of the closed-form exp of a bivector up to 5
// dimensions, which the specialized exp and the generic exp both call.
// Embedded verbatim (gaigen/CMakeLists.txt, runtime_text.hpp); compiled and
// tested in every generated algebra (tests/gaigen, versor_calculus_test.cpp).
#include <cmath>
#include <complex>
#include <limits>

// gaigen-embed-begin
// exp(B) = c0 + cb B + cbw B W + cw W for a bivector B with W = <B B>_4 whose
// square W W = w2 is a scalar (every bivector up to 5 dimensions) and
// s = <B B>_0. B is the sum of two commuting simple bivectors with squares
// l1, l2 = (s +- sqrt(s^2 - w2)) / 2 (Roelfs and De Keninck 2021): so B
// satisfies (B B - s)^2 = w2, and exp(B) is the cubic in B that interpolates
// exp at the roots +-sqrt(u), +-sqrt(v), u, v = s +- sqrt(w2). With
// C(l) = cosh(sqrt l) and S(l) = sinh(sqrt l) / sqrt l (cos, sin(x) / x for
// l < 0; both entire in l):
//   c0 = (C(u) + C(v)) / 2,  cb = (S(u) + S(v)) / 2,
//   cw = (C(u) - C(v)) / (u - v) = S(l1) S(l2) / 2,
//   cbw = (S(u) - S(v)) / (u - v) = (C(l1) S(l2) - S(l1) C(l2)) / (2 (l1 - l2)),
// each a symmetric function of u, v, so real even where they are complex
// conjugates (Cl(1,3), Cl(2,2)). Every divided difference is taken where its
// points are far apart (at least |s| / 2 for the larger of |u - v| and
// |l1 - l2|), and near 0 the series in u + v and u v is summed instead.
struct exp_terms_ {
  F c0, cb, cbw, cw;
};
// C(z) and S(z) for a complex z: the series up to |z| = 1, where sin(x) / x
// would cancel.
inline std::complex<F> cosh_sqrt_(std::complex<F> z) {
  if (std::abs(z) > F(1)) return std::cosh(std::sqrt(z));
  std::complex<F> sum = F(1), term = F(1);
  for (int k = 1; k <= 12; ++k) sum += term *= z / F((2 * k - 1) * (2 * k));
  return sum;
}
inline std::complex<F> sinhc_sqrt_(std::complex<F> z) {
  if (std::abs(z) > F(1)) {
    const std::complex<F> x = std::sqrt(z);
    return std::sinh(x) / x;
  }
  std::complex<F> sum = F(1), term = F(1);
  for (int k = 1; k <= 12; ++k) sum += term *= z / F((2 * k) * (2 * k + 1));
  return sum;
}
// The series of C(s) = sum s^k / (2k)!, S(s) = sum s^k / (2k+1)! and
// S'(s) = sum (k+1) s^k / (2k+3)! up to |s| = 1, to the float type's
// precision (the first term left out below epsilon / 2 there): their
// coefficients, computed once at compile time, for Horner's rule.
inline constexpr int exp_series_terms_ = std::numeric_limits<F>::digits > 24 ? 10 : 6;
struct exp_series_ {
  F c[exp_series_terms_], s[exp_series_terms_], d[exp_series_terms_];
};
constexpr exp_series_ make_exp_series_() {
  exp_series_ t{};
  long double factorial = 1;  // (2k)!
  for (int k = 0; k < exp_series_terms_; ++k) {
    if (k > 0) factorial *= (2 * k - 1) * (2 * k);
    t.c[k] = F(1 / factorial);
    t.s[k] = F(1 / (factorial * (2 * k + 1)));
    t.d[k] = F((k + 1) / (factorial * (2 * k + 1) * (2 * k + 2) * (2 * k + 3)));
  }
  return t;
}
inline constexpr exp_series_ exp_series_coefficients_ = make_exp_series_();
// The coefficients where w2 = 0 (a simple bivector; every bivector of a
// degenerate metric whose pseudoscalar squares to 0, such as PGA's lines):
// l2 = 0, u = v = s, so cw = S(s) / 2 and cbw = S'(s) = (C(s) - S(s)) / (2 s),
// by the series up to |s| = 1, where that difference would cancel.
inline exp_terms_ exp_coefficients_w2_zero_(F s, F a0) {
  F c = F(0), sn = F(0), d = F(0);
  if (std::abs(s) <= F(1)) {
    const exp_series_& t = exp_series_coefficients_;
    for (int k = exp_series_terms_ - 1; k >= 0; --k) c = c * s + t.c[k], sn = sn * s + t.s[k], d = d * s + t.d[k];
  } else {
    const F x = std::sqrt(std::abs(s));
    if (s < F(0))
      c = std::cos(x), sn = std::sin(x) / x;
    else
      c = std::cosh(x), sn = std::sinh(x) / x;
    d = (c - sn) / (F(2) * s);
  }
  const F e = a0 == F(0) ? F(1) : std::exp(a0);
  return {e * c, e * sn, e * d, e * sn / F(2)};
}
inline exp_terms_ exp_coefficients_(F s, F w2, F a0) {
  if (w2 == F(0)) return exp_coefficients_w2_zero_(s, a0);
  const F e = a0 == F(0) ? F(1) : std::exp(a0);
  if (std::max(std::abs(s), std::sqrt(std::abs(w2))) <= F(1)) {
    // The series: with P_k = u^k + v^k and H_k = (u^(k+1) - v^(k+1)) / (u - v),
    // both from u + v = 2 s and u v = s^2 - w2 by the same recurrence,
    // c0 = sum P_k / (2 (2k)!), cb = sum P_k / (2 (2k+1)!),
    // cw = sum H_(k-1) / (2k)!, cbw = sum H_(k-1) / (2k+1)!.
    const F e1 = F(2) * s, e2 = s * s - w2;
    F p0 = F(2), p1 = e1, h0 = F(0), h1 = F(1), fact = F(1);
    F c0 = F(1), cb = F(1), cw = F(0), cbw = F(0);
    for (int k = 1; k <= 14; ++k) {
      fact *= F(2 * k - 1) * F(2 * k);
      c0 += p1 / (F(2) * fact);
      cb += p1 / (F(2) * fact * F(2 * k + 1));
      cw += h1 / fact;
      cbw += h1 / (fact * F(2 * k + 1));
      const F p2 = e1 * p1 - e2 * p0, h2 = e1 * h1 - e2 * h0;
      p0 = p1, p1 = p2, h0 = h1, h1 = h2;
    }
    return {e * c0, e * cb, e * cbw, e * cw};
  }
  using C = std::complex<F>;
  const C root_w2 = std::sqrt(C(w2)), u = s + root_w2, v = s - root_w2;
  C d = std::sqrt(C(s * s - w2));
  if (std::abs(s + d) < std::abs(s - d)) d = -d;  // l1 the larger, l2 = (w2 / 4) / l1 without cancellation
  const C l1 = (s + d) / F(2), l2 = w2 / (F(4) * l1);
  const C cu = cosh_sqrt_(u), cv = cosh_sqrt_(v), su = sinhc_sqrt_(u), sv = sinhc_sqrt_(v);
  F cw, cbw;
  if (std::abs(root_w2) >= std::abs(d) / F(2)) {  // u - v = 2 sqrt(w2) is the larger difference
    cw = std::real((cu - cv) / (F(2) * root_w2));
    cbw = std::real((su - sv) / (F(2) * root_w2));
  } else {  // l1 - l2 = d
    const C c1 = cosh_sqrt_(l1), c2 = cosh_sqrt_(l2), s1 = sinhc_sqrt_(l1), s2 = sinhc_sqrt_(l2);
    cw = std::real(s1 * s2) / F(2);
    cbw = std::real((c1 * s2 - s1 * c2) / (F(2) * d));
  }
  return {e * std::real(cu + cv) / F(2), e * std::real(su + sv) / F(2), e * cbw, e * cw};
}

// gaigen-embed-end
