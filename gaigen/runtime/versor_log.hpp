// Fixed runtime code of every generated header (each float namespace, after
// bivector_exp.hpp): the coefficients of the closed-form log and sqrt of an
// even versor up to 5 dimensions, which the specialized and the generic log
// and sqrt both call. Embedded verbatim (gaigen/CMakeLists.txt,
// runtime_text.hpp); compiled and tested in tests/gaigen/versor_calculus_test.cpp.
#include <cmath>
#include <complex>
#include <limits>

// gaigen-embed-begin
// log V = a V2 + x <V2 V4>_2 + pi E for an even versor V = V0 + V2 + V4 (its
// grade parts), from V0, p = <V2 V2>_0 and q = V4 V4, all of V / rho with
// rho = sqrt|<V ~V>_0| = sqrt|V0^2 - p + q| (versor_norm2_). V / rho = (C1 + b1)(C2 + b2), two
// commuting simple factors with b_i b_i = beta_i = C_i^2 - 1: the beta_i are
// the roots of t^2 - (p - 2q) t + q (accurate near the identity, where they
// are small), C1 = sqrt(1 + beta1) for the root of the larger |1 + beta|,
// C2 = +-sqrt(1 + beta2) with C1 C2 = V0, and each factor's bivector is
// log(C_i + sqrt(beta_i)) b_i / sqrt(beta_i), so its square is
// l_i = log(C_i + sqrt(beta_i))^2. Then B = a V2 + x <V2 V4>_2 inverts
// V2 = cb B + cbw B W, V4 = cw W with exp's coefficients of s = l1 + l2 and
// w2 = 4 l1 l2: a = cb / d, x = -cbw / (cw d), d = cb^2 - w2 cbw^2
// = S(u) S(v). The principal branch: the two angles (or rapidities) of the
// factors with theta1 + theta2 < pi. V0 < 0 with p = q = 0 exactly (V = -1,
// a rotation by pi in every plane at once) has no unique plane: E, the
// first basis 2-blade (in bitmap order) whose square is -1, with pi_e = pi.
// rho^2 = |V0^2 - p + q|, taken as 1 where it is 1 to within its round-off
// (which cancels V0^2 against p or q for a large boost or rapidity).
inline F versor_norm2_(F v0, F p, F q) {
  const F rho2 = std::abs(v0 * v0 - p + q);
  const F bound = F(64) * std::numeric_limits<F>::epsilon() * (v0 * v0 + std::abs(p) + std::abs(q));
  return std::abs(rho2 - F(1)) <= bound ? F(1) : rho2;
}
struct log_terms_ {
  F a, x, pi_e;
};
// log(1 + z) for a complex z, without cancellation for small z.
inline std::complex<F> log1p_complex_(std::complex<F> z) {
  if (std::abs(z) > F(0.25)) return std::log(F(1) + z);
  std::complex<F> sum = F(0), power = F(1);
  for (int k = 1; k <= 30; ++k) {
    power *= z;
    sum += power / F(k % 2 ? k : -k);
  }
  return sum;
}
inline log_terms_ log_coefficients_(F v0, F p, F q) {
  using C = std::complex<F>;
  const F rho2 = versor_norm2_(v0, p, q), rho = std::sqrt(rho2);
  v0 /= rho, p /= rho2, q /= rho2;  // p and q are quadratic in V
  if (v0 < F(0) && p == F(0) && q == F(0)) return {F(0), F(0), F(3.14159265358979323846264338327950288L)};
  const C half = C(p - F(2) * q) / F(2);
  C root = std::sqrt(half * half - q);
  if (std::abs(half + root) < std::abs(half - root)) root = -root;
  C beta1 = half + root, beta2 = beta1 == C(F(0)) ? C(F(0)) : q / beta1;
  const F m1 = std::abs(F(1) + beta1),
          m2 = std::abs(F(1) + beta2);  // a tie: the smaller beta (0: no plane) gets C = +1
  if (m1 < m2 || (m1 == m2 && std::abs(beta1) > std::abs(beta2))) std::swap(beta1, beta2);
  const C c1 = std::sqrt(F(1) + beta1);
  C c2 = std::sqrt(F(1) + beta2);
  if (std::abs(c1 * c2 - v0) > std::abs(c1 * c2 + v0)) c2 = -c2;
  // log(C + sqrt(beta)), by log1p where C is near 1: C - 1 = beta / (C + 1).
  auto angle = [](C c, C beta) {
    const C r = std::sqrt(beta);
    return std::real(c) > F(0) ? log1p_complex_(beta / (c + F(1)) + r) : std::log(c + r);
  };
  const C x1 = angle(c1, beta1), x2 = angle(c2, beta2), l1 = x1 * x1, l2 = x2 * x2;
  const F s = std::real(l1 + l2), w2 = std::real(F(4) * l1 * l2);
  const exp_terms_ k = exp_coefficients_(s, w2, F(0));
  const F d = k.cb * k.cb - w2 * k.cbw * k.cbw;
  return {k.cb / (d * rho), -k.cbw / (k.cw * d * rho2), F(0)};  // <V2 V4>_2 scales as rho^2
}

// The same coefficients where V4 V4 is identically 0 (no 4-vector part, or
// PGA's b I with I I = 0), V = rho (cos t + sin t P) (1 + e I) with P P = -1:
// a Study number, whose log is real. With sigma = sqrt(-p) = rho sin t and
// t = atan2(sigma, V0), the dual-number derivative of t / sin t gives
// a = t / sigma, x = (t V0 - sigma) / sigma^3, both of V alone (no rho).
// Near t = 0, with r = sigma / V0 <= 1/16: a = (1 + r^2 c) / V0 and
// x = c / V0^2, c = (atan r - r) / r^3 by its series. p > 0 (a boost) is
// the general form's.
inline log_terms_ log_coefficients_q_zero_(F v0, F p) {
  if (p > F(0)) return log_coefficients_(v0, p, F(0));
  const F sigma = std::sqrt(-p);
  if (v0 > F(0) && sigma <= v0 / F(16)) {
    const F inv = F(1) / v0, r = sigma * inv, r2 = r * r;
    F c = F(0);  // Horner: the terms (-1)^(k+1) r^(2k) / (2k + 3) down to 2^-(8k) < epsilon
    for (int k = std::numeric_limits<F>::digits / 8; k >= 0; --k) c = c * r2 + F(k % 2 ? 1 : -1) / F(2 * k + 3);
    return {(F(1) + r2 * c) * inv, c * inv * inv, F(0)};
  }
  if (sigma == F(0))  // V0 < 0: V = -rho, no unique plane; V0 = 0: V = 0, no log
    return v0 < F(0) ? log_terms_{F(0), F(0), F(3.14159265358979323846264338327950288L)}
                     : log_terms_{std::numeric_limits<F>::quiet_NaN(), std::numeric_limits<F>::quiet_NaN(), F(0)};
  const F t = std::atan2(sigma, v0), inv = F(1) / sigma;  // one division
  return {t * inv, (t * v0 - sigma) * (inv * inv * inv), F(0)};
}

// sqrt V = sqrt(rho) normalize(rho + V) for an even versor with no 4-vector
// part, or one whose 4-vector part is b I with I I = 0 (PGA's motors), where
// (rho + V) ~(rho + V) = 2 rho (rho + V0) + 2 rho b I is a dual number: with
// its square root, sqrt V = s0 + f (V2 + V4) - g I (V2 + V4) - h I (g = h = 0
// without a dual part). rho + V0 is taken as (q - p) / (rho - V0) where
// V0 < 0, without cancellation near V = -rho; at V = -rho exactly (p = q = 0)
// it is exp(log(V) / 2) = sqrt(rho) E: s0 = f = g = h = 0, e = sqrt(rho).
struct sqrt_terms_ {
  F s0, f, g, h, e;
};
// From rho and rho + V0 (0: V = -rho): sqrt(rho) / sqrt(a) (1 - 2 rho b I / (2 a))
// (rho + V), a = 2 rho (rho + V0), so k = sqrt(rho / a) = 1 / sqrt(2 (rho + V0))
// and g = k rho b / a = k^3 b.
inline sqrt_terms_ sqrt_terms_of_(F rho, F sum, F b) {
  if (sum == F(0)) return {F(0), F(0), F(0), F(0), std::sqrt(rho)};
  const F k = F(1) / std::sqrt(F(2) * sum), g = k * k * k * b;
  return {k * sum, k, g, g * sum, F(0)};
}
inline sqrt_terms_ sqrt_coefficients_(F v0, F p, F q, F b) {
  const F rho2 = versor_norm2_(v0, p, q), rho = std::sqrt(rho2);
  return sqrt_terms_of_(rho, v0 >= F(0) ? rho + v0 : (q - p) / (rho - v0), b);  // rho + V0
}
// The same where V4 V4 is identically 0 and p <= 0 (PGA's motors, rotors):
// rho^2 = V0^2 - p is a sum of squares, with no cancellation to take care of.
inline sqrt_terms_ sqrt_coefficients_q_zero_(F v0, F p, F b) {
  if (p > F(0)) return sqrt_coefficients_(v0, p, F(0), b);
  const F rho = std::sqrt(v0 * v0 - p);
  return sqrt_terms_of_(rho, v0 >= F(0) ? rho + v0 : -p / (rho - v0), b);
}

// gaigen-embed-end
