// Fixed runtime code of the generic source (each float namespace, after
// exp.hpp): normalize, log and sqrt of a generic multivector. They need the
// algebra's mv, gp, add, sub, scale, reverse, grade, exp, largest_coordinate_,
// the tables and the constants null_pseudoscalar_ (I I = 0) and pi_plane_ (the
// blade of log(-1), 0 if none) in the including scope; compiled and tested in
// every generated algebra (tests/gaigen).
#include <cmath>
#include <limits>

// gaigen-embed-begin
// The basis blade b as a multivector.
mv blade_mv_(unsigned b) {
  F full_[1u << dimension] = {};
  full_[grade_start[grade_of_blade[b]] + index_in_grade[b]] = F(1);
  return mv::from_full(full_, 1u << grade_of_blade[b]);
}
// k (1 - b I / (2 a)) V with V ~V = a + b I + ..., k = 1 / sqrt|a|: the
// dual-number square root where I I = 0, else V / sqrt|<V ~V>_0|.
mv normalize(const mv& a) {
  const mv n = gp(a, reverse(a));
  const unsigned top = (1u << dimension) - 1;
  const F a0 = n.get(0), k = F(1) / std::sqrt(std::abs(a0)), b = null_pseudoscalar_ ? n.get(top) : F(0);
  if (b == F(0)) return scale(a, k);
  return sub(scale(a, k), scale(gp(blade_mv_(top), a), k * b / (F(2) * a0)));
}
// Whether a is an even versor up to round-off: grades 0, 2, 4 only, up to 5
// dimensions, and a ~a a scalar.
bool even_versor_(const mv& a) {
  if (dimension > 5 || (a.gu & ~21u)) return false;
  const mv n = gp(a, reverse(a));
  const F size = largest_coordinate_(a);
  return largest_coordinate_(sub(n, mv(n.get(0)))) <=
         F(256) * std::numeric_limits<F>::epsilon() * std::max(size * size, std::abs(n.get(0)));
}
// The principal log of an even versor (log_coefficients_), NaN for any other
// value.
mv log(const mv& a) {
  if (!even_versor_(a)) return mv(std::numeric_limits<F>::quiet_NaN());
  const mv v2 = grade(a, 2), v4 = grade(a, 4);
  const log_terms_ k = log_coefficients_(a.get(0), gp(v2, v2).get(0), gp(v4, v4).get(0));
  if (k.pi_e != F(0)) return pi_plane_ ? scale(blade_mv_(pi_plane_), k.pi_e) : mv(std::numeric_limits<F>::quiet_NaN());
  return add(scale(v2, k.a), scale(grade(gp(v2, v4), 2), k.x));
}
// sqrt of an even versor: sqrt(rho) normalize(rho + V) where that holds (no
// 4-vector part, or only b I with I I = 0), else sqrt(rho) exp(log(V) / 2);
// NaN for any other value.
mv sqrt(const mv& a) {
  if (!even_versor_(a)) return mv(std::numeric_limits<F>::quiet_NaN());
  const unsigned top = (1u << dimension) - 1;
  const mv v2 = grade(a, 2), v4 = grade(a, 4);
  const F q = gp(v4, v4).get(0);
  if ((a.gu & 16u) && !(dimension == 4 && null_pseudoscalar_)) {
    const F rho = std::sqrt(versor_norm2_(a.get(0), gp(v2, v2).get(0), q));
    return scale(exp(scale(log(a), F(0.5))), std::sqrt(rho));
  }
  const sqrt_terms_ k = sqrt_coefficients_(a.get(0), gp(v2, v2).get(0), q, v4.get(top));
  if (k.e != F(0)) return pi_plane_ ? scale(blade_mv_(pi_plane_), k.e) : mv(std::numeric_limits<F>::quiet_NaN());
  const mv v = add(v2, v4), iv = gp(blade_mv_(top), v);
  return sub(add(mv(k.s0), scale(v, k.f)), add(scale(iv, k.g), scale(blade_mv_(top), k.h)));
}

// gaigen-embed-end
