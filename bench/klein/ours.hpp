// Our side of bench_klein: each operation it compares with klein, written on
// the specialized float types of bench/klein/pga_klein.gaspec as a klein
// user writes it in klein (the comment is klein's expression). The ctest
// tests/bench/klein_ours_test.cpp checks these against the brute-force
// reference, without klein.
#pragma once
#include "pga_klein.hpp"

namespace klein_bench::ours {

using namespace pga_klein::f32;

inline motor compose(const motor& a, const motor& b) { return gp(a, b); }                      // a * b
inline rotor compose(const rotor& a, const rotor& b) { return gp(a, b); }                      // a * b
inline point move(const motor& m, const point& x) { return apply_unit_versor(m, x); }          // m(x)
inline plane move(const motor& m, const plane& x) { return apply_unit_versor(m, x); }          // m(x)
inline line move(const motor& m, const line& x) { return apply_unit_versor(m, x); }            // m(x)
inline motor exp_line(const line& l) { return exp(l); }                                        // exp(l)
inline line log_motor(const motor& m) { return log(m); }                                       // log(m)
inline motor sqrt_motor(const motor& m) { return sqrt(m); }                                    // sqrt(m)
inline line join(const point& a, const point& b) { return rp(a, b); }                          // a & b
inline point meet(const plane& a, const plane& b, const plane& c) { return op(op(a, b), c); }  // a ^ b ^ c
// The point of plane p nearest to x: the line through x normal to p, met with p.
inline point project(const point& x, const plane& p) { return op(rc(x, p), p); }  // project(x, p) = (x | p) ^ p

}  // namespace klein_bench::ours
