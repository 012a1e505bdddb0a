// pga2_demo: intersects lines and rotates points in 2D projective geometric
// algebra (pga2.gaspec), once on the specialized implementation and once on
// the generic one, from the same code; then lists the calls that the
// specialized implementation had no function for (its fallbacks).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "pga2.hpp"

// The computations, written once against an implementation A:
// pga2::impl<double>::specialized or pga2::impl<double>::generic.
template <class A>
struct Geometry {
  using F = typename A::F;
  using typed = typename A::typed;  // the spec's types as structs, in either implementation

  // The line a x + b y + c = 0, and the point (x, y).
  static typename A::line line(F a, F b, F c) { return A::from(typename typed::line{c, a, b}); }
  static typename A::point point(F x, F y) { return A::from(typename typed::point{x, y, 1}); }

  // Two lines meet in their outer product.
  static typename A::point meet(const typename A::line& l, const typename A::line& m) { return op(l, m); }

  // A rotation by phi about the origin: R = exp(-phi/2 e1^e2), P -> R P ~R.
  static typename A::point rotate(const typename A::point& p, F phi) {
    typename A::rotor r = exp(A::from(typename typed::bivector{-phi / 2}));
    return apply_unit_versor(r, p);
  }

  // Not in the spec: the specialized implementation falls back to the generic one.
  static F cos_angle(const typename A::line& l, const typename A::line& m) {
    return F(lc(l, m)) / (F(norm(l)) * F(norm(m)));
  }
};

static double tidy(double v) { return std::fabs(v) < 5e-7 ? 0.0 : v; }  // no "-0.000000"

template <class A>
static void print_point(const char* what, const typename A::point& p) {
  typename A::typed::point q = p;  // an mv converts to the struct, a struct is itself
  std::printf("  %s: (%.6f, %.6f)\n", what, tidy(q.e2_e0 / q.e1_e2), tidy(q.e0_e1 / q.e1_e2));
}

template <class A>
static void demo() {
  using G = Geometry<A>;
  std::printf("%s\n", A::name);
  auto l = G::line(1, 1, -2);  // x + y = 2
  auto m = G::line(1, -1, 0);  // x = y
  print_point<A>("x + y = 2 meets x = y at", G::meet(l, m));
  print_point<A>("(1, 0) rotated by 90 degrees", G::rotate(G::point(1, 0), std::numbers::pi / 2));
  print_point<A>("(2, 1) rotated by 180 degrees", G::rotate(G::point(2, 1), std::numbers::pi));
  print_point<A>("(3, 4) rotated by 30 degrees", G::rotate(G::point(3, 4), std::numbers::pi / 6));
  std::printf("  cos of the angle between the lines: %.6f\n", tidy(G::cos_angle(l, G::line(1, 0, 0))));
}

int main() {
  demo<pga2::impl<double>::specialized>();
  demo<pga2::impl<double>::generic>();
  auto report = pga2::fallback_report();
  std::sort(report.begin(), report.end(), [](const auto& a, const auto& b) { return a.spec_line < b.spec_line; });
  std::printf("fallbacks: %llu\n", static_cast<unsigned long long>(pga2::fallback_total()));
  for (const auto& r : report)
    if (r.count > 0)
      std::printf("  function %s   # %llu call(s)\n", r.spec_line.c_str(), static_cast<unsigned long long>(r.count));
  return 0;
}
