// Fixed runtime code of the generic source (each float namespace): exp of a
// generic multivector. Embedded as ratio.hpp is, once per float type, after
// the algebra's mv, gp, add, sub, scale, lowest_grade_ and grade tables,
// which it needs in the including scope (so it has no include guard); it is
// compiled and tested in every generated algebra (tests/gaigen).
#include <algorithm>
#include <cmath>
#include <limits>

// gaigen-embed-begin
// exp(a0 + A) = e^a0 exp(A), the scalar part a0 commuting with all. A
// bivector up to 5 dimensions takes the closed form of the specialized exp,
// c0 + cb A + cbw A W + cw W with W = <A A>_4 (exp_coefficients_). Elsewhere,
// where A A is a scalar s2 (up to round-off), the closed form cos/sin,
// cosh/sinh or 1 + A; otherwise the Taylor series of x = A / 2^k, with x and
// x x at most 1/2 and 1/4, squared k times.
F largest_coordinate_(const mv& a) {
  F m_ = F(0);
  for (unsigned x_ = a.gu; x_; x_ &= x_ - 1) {
    const int g_ = lowest_grade_(x_);
    for (int i_ = grade_start[g_]; i_ < grade_start[g_] + grade_size[g_]; ++i_) m_ = std::max(m_, std::abs(a.c[i_]));
  }
  return m_;
}
mv exp(const mv& a) {
  const F a0 = a.get(0);
  const mv A = a0 == F(0) ? a : sub(a, mv(a0));
  const mv square = gp(A, A);
  if (dimension <= 5 && A.gu == 4u) {
    const mv W = grade(square, 4);
    const exp_terms_ k = exp_coefficients_(square.get(0), gp(W, W).get(0), a0);
    return add(add(mv(k.c0), scale(A, k.cb)), add(scale(grade(gp(A, W), 2), k.cbw), scale(W, k.cw)));
  }
  const F s2 = square.get(0), size = largest_coordinate_(A);
  const F rest = largest_coordinate_(sub(square, mv(s2)));
  mv e;
  if (rest <= F(64) * std::numeric_limits<F>::epsilon() * std::max(size * size, std::abs(s2))) {
    F c, sn;
    if (s2 < F(0)) {
      const F alpha = std::sqrt(-s2);
      c = std::cos(alpha);
      sn = std::sin(alpha) / alpha;
    } else if (s2 > F(0)) {
      const F alpha = std::sqrt(s2);
      c = std::cosh(alpha);
      sn = std::sinh(alpha) / alpha;
    } else {
      c = F(1);
      sn = F(1);
    }
    e = add(mv(c), scale(A, sn));
  } else {
    int halvings = 0;
    F factor = F(1);
    const F square_size = largest_coordinate_(square);
    while (size * factor > F(0.5) || square_size * factor * factor > F(0.25)) {
      factor /= F(2);
      ++halvings;
    }
    const mv x = scale(A, factor);
    mv term(F(1));
    e = term;
    for (int n = 1; n <= 40 && largest_coordinate_(term) > std::numeric_limits<F>::epsilon() * largest_coordinate_(e);
         ++n) {
      term = scale(gp(term, x), F(1) / F(n));
      e = add(e, term);
    }
    for (int k = 0; k < halvings; ++k) e = gp(e, e);
  }
  return a0 == F(0) ? e : scale(e, std::exp(a0));
}

// gaigen-embed-end
