// Checks every generated function of an algebra, in both implementations,
// against the brute-force reference built from the metric alone.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "clifford_reference.hpp"

namespace checks {

using Ref = gaigen_ref::Algebra;
using RMV = Ref::MV;

// Blade-bitmap coordinates of a generated multivector, and back.
template <class MV>
RMV to_ref(const MV& m, int size) {
  RMV r(size);
  for (int b = 0; b < size; ++b) r[b] = double(m.get(unsigned(b)));
  return r;
}
template <class MV, class Alg>
MV from_ref(const RMV& r) {
  using F = std::remove_reference_t<decltype(MV().c[0])>;
  F full[std::size(MV().c)];
  for (size_t i = 0; i < std::size(full); ++i) full[i] = F(r[Alg::blade_at[i]]);
  return MV::from_full(full, (1u << (Alg::dimension + 1)) - 1);
}

inline double max_abs(const RMV& a) {
  double m = 0;
  for (double x : a) m = std::max(m, std::abs(x));
  return m;
}

// |x - expected| <= tol (1 + max|expected|), coordinate by coordinate.
inline ::testing::AssertionResult close(const RMV& x, const RMV& expected, double tol) {
  double scale = 1 + max_abs(expected);
  for (size_t b = 0; b < x.size(); ++b)
    if (!(std::abs(x[b] - expected[b]) <= tol * scale))
      return ::testing::AssertionFailure() << "blade " << b << ": got " << x[b] << ", expected " << expected[b]
                                           << " (tolerance " << tol * scale << ")";
  return ::testing::AssertionSuccess();
}

inline RMV random_mv(const Ref& ref, std::mt19937& rng, const unsigned* blades = nullptr, int count = -1) {
  std::uniform_real_distribution<double> u(-1, 1);
  RMV r(ref.size(), 0.0);
  if (!blades) {
    for (double& x : r) x = u(rng);
  } else {
    for (int i = 0; i < count; ++i) r[blades[i]] = u(rng);
  }
  return r;
}

// A random value in the span of the blades whose inverse has a condition
// (the reference's, inverse_condition) of at most max_condition, the argument
// of the inverse's checks, since any inverse's error grows with it: the first
// of up to 100 draws that has it. Above 6 dimensions, where the condition
// costs a 2^n x 2^n inversion per draw, the first draw.
inline RMV random_invertible(const Ref& ref, std::mt19937& rng, const unsigned* blades, int count,
                             double max_condition) {
  RMV a = random_mv(ref, rng, blades, count);
  if (ref.dimension() > 6) return a;
  for (int draw = 1; draw < 100 && !(ref.inverse_condition(a) <= max_condition); ++draw)
    a = random_mv(ref, rng, blades, count);
  return a;
}
// For float type F: values of condition at most 0.01 / epsilon (float keeps
// two digits), compared within 64 epsilon times the condition, or tol if that
// is larger (and tol alone above 6 dimensions).
template <class F>
double inverse_max_condition() {
  return 0.01 / std::numeric_limits<F>::epsilon();
}
template <class F>
double inverse_tolerance(const Ref& ref, const RMV& a, double tol) {
  if (ref.dimension() > 6) return tol;
  return std::max(tol, 64 * std::numeric_limits<F>::epsilon() * ref.inverse_condition(a));
}

inline bool in_blades(const RMV& x, const unsigned* blades, int count) {
  for (size_t b = 0; b < x.size(); ++b) {
    bool listed = false;
    for (int i = 0; i < count; ++i) listed |= blades[i] == b;
    if (!listed && std::abs(x[b]) > 1e-12) return false;
  }
  return true;
}

// A random versor in the span of a type's blades: for a type of one grade k,
// a k-blade (the outer product of k random vectors in the span of its basis
// vectors); else a product of exponentials of random bivectors in its grade-2
// blades, or of random vectors in its grade-1 blades.
inline RMV random_versor(const Ref& ref, std::mt19937& rng, const unsigned* blades, int count) {
  std::vector<unsigned> two, one;
  unsigned grades = 0, vectors = 0;
  for (int i = 0; i < count; ++i) {
    if (__builtin_popcount(blades[i]) == 2) two.push_back(blades[i]);
    if (__builtin_popcount(blades[i]) == 1) one.push_back(blades[i]);
    grades |= 1u << __builtin_popcount(blades[i]);
    vectors |= blades[i];
  }
  RMV v = ref.scalar(1);
  if (__builtin_popcount(grades) == 1 && grades > 1) {
    // A blade: the basis vectors every blade of the type shares (e0 in
    // e0^e1 e0^e2 e0^e3), then random vectors in the span of the others.
    unsigned common = vectors;
    for (int i = 0; i < count; ++i) common &= blades[i];
    std::vector<unsigned> span;
    for (int i = 0; i < ref.dimension(); ++i) {
      if (common & (1u << i))
        v = ref.outer(v, ref.basis_blade(1u << i));
      else if (vectors & (1u << i))
        span.push_back(1u << i);
    }
    for (int k = __builtin_popcount(common); k < __builtin_ctz(grades); ++k)
      v = ref.outer(v, random_mv(ref, rng, span.data(), int(span.size())));
  } else if (!two.empty()) {
    for (int k = 0; k < 2; ++k)
      v = ref.gp(v, ref.exp(ref.scale(random_mv(ref, rng, two.data(), int(two.size())), 0.8)));
  } else {
    int factors = 1;
    for (int i = 0; i < count; ++i) factors = std::max(factors, __builtin_popcount(blades[i]));
    for (int k = 0; k < factors; ++k) v = ref.gp(v, random_mv(ref, rng, one.data(), int(one.size())));
  }
  return v;
}

// A random bivector in a type's grade-2 blades well inside log's principal
// branch: its two commuting parts' angles (|Im sqrt(l)| for the squares l =
// (s +- sqrt(s^2 - w2)) / 2, s = <B B>_0, w2 = W W, W = <B B>_4) sum to at
// most 2.5 (< pi, where the principal log jumps), and exp(B) within 20.
inline RMV principal_bivector(const Ref& ref, std::mt19937& rng, const unsigned* blades, int count) {
  std::vector<unsigned> two;
  for (int i = 0; i < count; ++i)
    if (__builtin_popcount(blades[i]) == 2) two.push_back(blades[i]);
  RMV b = ref.zero();
  for (int tries = 0; tries < 1000; ++tries) {
    b = ref.scale(random_mv(ref, rng, two.data(), int(two.size())), 0.8);
    const RMV square = ref.gp(b, b), w = ref.grade(square, 4);
    const std::complex<double> s = square[0], w2 = ref.gp(w, w)[0], root = std::sqrt(s * s - w2);
    const double angles = std::abs(std::sqrt((s + root) / 2.0).imag()) + std::abs(std::sqrt((s - root) / 2.0).imag());
    if (angles <= 2.5 && max_abs(ref.exp(b)) <= 20) break;  // and no large boost: its log is conditioned like e^(2r)
  }
  return b;
}
inline RMV reference_call(const Ref& ref, const std::string& kind, int grade, const RMV* a, double s) {
  if (kind == "gp") return ref.gp(a[0], a[1]);
  if (kind == "op") return ref.outer(a[0], a[1]);
  if (kind == "lc") return ref.lc(a[0], a[1]);
  if (kind == "rc") return ref.rc(a[0], a[1]);
  if (kind == "sp") return ref.scalar(ref.scalar_product(a[0], a[1]));
  if (kind == "hip") return ref.hestenes_inner(a[0], a[1]);
  if (kind == "add") return ref.add(a[0], a[1]);
  if (kind == "sub") return ref.sub(a[0], a[1]);
  if (kind == "neg") return ref.neg(a[0]);
  if (kind == "scale") return ref.scale(a[0], s);
  if (kind == "reverse") return ref.reverse(a[0]);
  if (kind == "involution") return ref.involution(a[0]);
  if (kind == "conjugate") return ref.conjugate(a[0]);
  if (kind == "grade") return ref.grade(a[0], grade);
  if (kind == "dual") return ref.dual(a[0]);
  if (kind == "undual") return ref.undual(a[0]);
  if (kind == "complement") return ref.complement(a[0]);
  if (kind == "uncomplement") return ref.uncomplement(a[0]);
  if (kind == "rp") return ref.regressive(a[0], a[1]);
  if (kind == "cp") return ref.commutator(a[0], a[1]);
  if (kind == "norm") return ref.scalar(ref.norm(a[0]));
  if (kind == "norm2") return ref.scalar(ref.norm2(a[0]));
  if (kind == "inverse") return ref.inverse_general(a[0]);
  if (kind == "versor_inverse") return ref.versor_inverse(a[0]);
  if (kind == "apply_versor") return ref.apply_versor(a[0], a[1]);
  // V X ~V = (V ~V) V X V^-1 for every versor (for a unit one, V X V^-1).
  if (kind == "apply_unit_versor") return ref.scale(ref.apply_versor(a[0], a[1]), ref.norm2(a[0]));
  if (kind == "exp") return ref.exp(a[0]);
  if (kind == "normalize") return ref.normalize(a[0]);
  // log and sqrt by what they invert: exp(log V) = V / sqrt|<V ~V>_0| and
  // sqrt(V) sqrt(V) = V (compared_value maps their results so).
  if (kind == "log") return ref.scale(a[0], 1 / ref.norm(a[0]));
  if (kind == "sqrt") return a[0];
  ADD_FAILURE() << "no reference for " << kind;
  return ref.zero();
}

// A result as reference_call gives it: exp of a log, the square of a sqrt.
inline RMV compared_value(const Ref& ref, const std::string& kind, const RMV& result) {
  if (kind == "log") return ref.exp(result);
  if (kind == "sqrt") return ref.gp(result, result);
  return result;
}

// The generic implementation of the same function, on generic multivectors.
template <class MV, class F>
MV generic_call(const std::string& kind, int grade_index, const MV* a, F s) {
  if (kind == "gp") return gp(a[0], a[1]);
  if (kind == "op") return op(a[0], a[1]);
  if (kind == "lc") return lc(a[0], a[1]);
  if (kind == "rc") return rc(a[0], a[1]);
  if (kind == "sp") return MV(sp(a[0], a[1]));
  if (kind == "hip") return hip(a[0], a[1]);
  if (kind == "add") return add(a[0], a[1]);
  if (kind == "sub") return sub(a[0], a[1]);
  if (kind == "neg") return neg(a[0]);
  if (kind == "scale") return scale(a[0], s);
  if (kind == "reverse") return reverse(a[0]);
  if (kind == "involution") return involution(a[0]);
  if (kind == "conjugate") return conjugate(a[0]);
  if (kind == "grade") return grade(a[0], grade_index);
  if (kind == "dual") return dual(a[0]);
  if (kind == "undual") return undual(a[0]);
  if (kind == "complement") return complement(a[0]);
  if (kind == "uncomplement") return uncomplement(a[0]);
  if (kind == "rp") return rp(a[0], a[1]);
  if (kind == "cp") return cp(a[0], a[1]);
  if (kind == "norm") return MV(norm(a[0]));
  if (kind == "norm2") return MV(norm2(a[0]));
  if (kind == "inverse") return inverse(a[0]);
  if (kind == "versor_inverse") return versor_inverse(a[0]);
  if (kind == "apply_versor") return apply_versor(a[0], a[1]);
  if (kind == "apply_unit_versor") return apply_unit_versor(a[0], a[1]);
  if (kind == "exp") return exp(a[0]);
  if (kind == "normalize") return normalize(a[0]);
  if (kind == "log") return log(a[0]);
  if (kind == "sqrt") return sqrt(a[0]);
  ADD_FAILURE() << "no generic function " << kind;
  return MV();
}

// The outermorphism of the linear map m (m[i][j] = coordinate i of f(e_j))
// applied to x, from outer products of the images of the basis vectors.
inline RMV reference_outermorphism(const Ref& ref, const std::vector<std::vector<double>>& m, const RMV& x) {
  RMV out = ref.zero();
  for (int b = 0; b < ref.size(); ++b) {
    if (x[b] == 0) continue;
    RMV image = ref.scalar(x[b]);
    for (int j = 0; j < ref.dimension(); ++j)
      if (b & (1 << j)) {
        std::vector<double> column(ref.dimension());
        for (int i = 0; i < ref.dimension(); ++i) column[i] = m[i][j];
        image = ref.outer(image, ref.vector(column));
      }
    out = ref.add(out, image);
  }
  return out;
}

// Alg: the algebra's namespace tables (dimension, blade_at); Entries: its
// testing::entries for one float type. For apply_om entries, om_matrix is the
// map the testing header applies, and generic_om applies it generically.
template <class Alg, class MV, class F, class Entries>
void check_all_functions(const Ref& ref, const Entries& entries, double tol, int trials = 20,
                         const std::vector<std::vector<double>>& om_matrix = {},
                         MV (*generic_om)(const MV&) = nullptr) {
  std::mt19937 rng(20031);
  int checked = 0;
  for (const auto& e : entries) {
    SCOPED_TRACE(e.signature);
    std::string kind = e.kind;
    for (int t = 0; t < trials; ++t) {
      RMV in[2];
      for (int k = 0; k < e.arity; ++k) {
        bool versor_argument =
            k == 0 && (kind == "apply_versor" || kind == "apply_unit_versor" || kind == "versor_inverse");
        if (kind == "log" || kind == "sqrt") {
          in[k] = ref.exp(principal_bivector(ref, rng, e.blades[k], e.blade_count[k]));
          ASSERT_TRUE(in_blades(in[k], e.blades[k], e.blade_count[k]))
              << "exp of the random bivector is not in the argument type";
        } else if (versor_argument) {
          in[k] = random_versor(ref, rng, e.blades[k], e.blade_count[k]);
          ASSERT_TRUE(in_blades(in[k], e.blades[k], e.blade_count[k]))
              << "the random versor is not in the argument type";
        } else if (kind == "inverse") {
          in[k] = random_invertible(ref, rng, e.blades[k], e.blade_count[k], inverse_max_condition<F>());
        } else if (kind == "exp") {  // any value of the type: exp is specialized only where its closed form holds
          in[k] = ref.scale(random_mv(ref, rng, e.blades[k], e.blade_count[k]), 1.5);
        } else {
          in[k] = random_mv(ref, rng, e.blades[k], e.blade_count[k]);
        }
      }
      MV args[2] = {from_ref<MV, Alg>(in[0]), e.arity > 1 ? from_ref<MV, Alg>(in[1]) : MV()};
      F s = F(0.75);
      MV specialized = e.call(args, s);  // args now hold the inputs as the type sees them
      RMV effective[2] = {to_ref(args[0], ref.size()), e.arity > 1 ? to_ref(args[1], ref.size()) : RMV()};
      if (kind == "apply_om") {
        ASSERT_TRUE(generic_om) << "no outermorphism given for apply_om";
      }
      RMV expected = kind == "apply_om" ? reference_outermorphism(ref, om_matrix, effective[0])
                                        : reference_call(ref, kind, e.grade, effective, double(s));
      const double within = kind == "inverse" ? inverse_tolerance<F>(ref, effective[0], tol) : tol;
      EXPECT_TRUE(close(compared_value(ref, kind, to_ref(specialized, ref.size())), expected, within))
          << "specialized, trial " << t;
      MV generic = kind == "apply_om" ? generic_om(args[0]) : generic_call<MV, F>(kind, e.grade, args, s);
      EXPECT_TRUE(close(compared_value(ref, kind, to_ref(generic, ref.size())), expected, within))
          << "generic, trial " << t;
    }
    ++checked;
  }
  EXPECT_EQ(checked, int(std::size(entries)));
  EXPECT_GT(checked, 10);
}

// The generic implementation on random full multivectors (all grades), for
// every function that is defined on them. Where the reference finds no value
// (dual or undual in a degenerate metric, a singular inverse), the generic
// implementation must throw std::domain_error too.
template <class Alg, class MV, class F>
void check_generic_on_full(const Ref& ref, double tol) {
  std::mt19937 rng(7);
  const char* kinds[] = {"gp",      "op",    "lc",         "rc",           "sp",        "hip",  "add",      "sub",
                         "neg",     "scale", "reverse",    "involution",   "conjugate", "dual", "undual",   "norm2",
                         "inverse", "exp",   "complement", "uncomplement", "rp",        "cp",   "normalize"};
  const bool degenerate = [&] {  // no I^-1: undual, like dual, is refused (docs/spec-format.md)
    try {
      ref.dual(ref.scalar(1));
      return false;
    } catch (const std::domain_error&) {
      return true;
    }
  }();
  for (const char* kind : kinds) {
    SCOPED_TRACE(kind);
    const std::string k = kind;
    for (int t = 0; t < 10; ++t) {
      RMV in[2] = {random_mv(ref, rng), random_mv(ref, rng)};
      if (k == "exp") in[0] = ref.scale(in[0], 0.2);  // exp grows fast: keep its value well within float
      if (k == "inverse") in[0] = random_invertible(ref, rng, nullptr, -1, inverse_max_condition<F>());
      MV args[2] = {from_ref<MV, Alg>(in[0]), from_ref<MV, Alg>(in[1])};
      RMV expected;
      if (degenerate && k == "undual") {
        EXPECT_THROW((generic_call<MV, F>(kind, -1, args, F(0.5))), std::domain_error) << "trial " << t;
        continue;
      }
      try {
        expected = reference_call(ref, kind, -1, in, 0.5);
      } catch (const std::domain_error&) {
        EXPECT_THROW((generic_call<MV, F>(kind, -1, args, F(0.5))), std::domain_error) << "trial " << t;
        continue;
      }
      const double within = k == "inverse" ? inverse_tolerance<F>(ref, in[0], tol * 100) : k == "exp" ? tol * 100 : tol;
      EXPECT_TRUE(close(to_ref(generic_call<MV, F>(kind, -1, args, F(0.5)), ref.size()), expected, within))
          << "trial " << t;
    }
    for (int g = 0; g <= Alg::dimension; ++g) {
      RMV in[1] = {random_mv(ref, rng)};
      MV a[1] = {from_ref<MV, Alg>(in[0])};
      EXPECT_TRUE(close(to_ref(generic_call<MV, F>("grade", g, a, F(0)), ref.size()), ref.grade(in[0], g), tol));
    }
  }
}

// A copy, by construction and by assignment, of values with every subset of
// the grades (each grade's coordinates random, or all +-0, which from_full
// drops): the same grade usage and every stored coordinate, bit for bit.
// (Above 16 coordinates a copy copies the stored grades only.)
template <class Alg, class MV, class F>
void check_copies(const Ref& ref) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-2, 2);
  const unsigned all = (1u << (Alg::dimension + 1)) - 1;
  for (unsigned grades = 1; grades <= all; grades += 1 + all / 64) {
    F full[std::size(MV().c)];
    for (size_t i = 0; i < std::size(full); ++i) full[i] = F(u(rng));
    full[0] = -F(0);  // the scalar part, when kept, is -0: not stored
    const MV a = MV::from_full(full, grades);
    const MV b(a);
    MV c(F(1));
    c = a;
    const MV* copies[] = {&b, &c};
    for (const MV* x : copies) {
      EXPECT_EQ(x->gu, a.gu) << "grades " << grades;
      const RMV ra = to_ref(a, ref.size()), rx = to_ref(*x, ref.size());
      for (size_t k = 0; k < ra.size(); ++k) EXPECT_EQ(rx[k], ra[k]) << "grades " << grades << ", blade " << k;
    }
  }
}

// The products of single grade parts (every pair of grades, the cases a
// product computes straight into its result), of two random parts and of a
// part with itself (where x ^ x and the like come out exactly zero): every
// grade in the result's usage has a stored coordinate that is not +-0 (the
// generic drops the grades that come out zero; that it keeps the others, the
// comparisons with the reference check).
template <class Alg, class MV, class F>
void check_products_drop_zero_grades(const Ref& ref) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-2, 2);
  const char* kinds[] = {"gp", "op", "lc", "rc", "hip"};
  for (int r = 0; r <= Alg::dimension; ++r)
    for (int s = 0; s <= Alg::dimension; ++s) {
      F fa[std::size(MV().c)], fb[std::size(MV().c)];
      for (size_t i = 0; i < std::size(fa); ++i) fa[i] = F(u(rng)), fb[i] = F(u(rng));
      const MV a = MV::from_full(fa, 1u << r), b = MV::from_full(fb, 1u << s), a2 = MV::from_full(fa, 1u << s);
      const MV* pairs[][2] = {{&a, &b}, {&a, &a2}};
      for (const auto& pair : pairs)
        for (const char* kind : kinds) {
          const MV args[2] = {*pair[0], *pair[1]};
          const MV x = generic_call<MV, F>(kind, -1, args, F(0));
          unsigned nonzero = 0;
          for (int blade = 0; blade < ref.size(); ++blade)
            if (x.get(unsigned(blade)) != F(0)) nonzero |= 1u << std::popcount(unsigned(blade));
          EXPECT_EQ(x.gu & ~nonzero, 0u) << kind << " of grades " << r << " and " << s << ": a grade of zeros kept";
        }
    }
}

// apply_versor and apply_unit_versor of one grade part by one grade part
// (every pair of grades: the sandwich kernels) against the reference's
// V X ~V (/ <V ~V>_0) on the grade of X, and against the two general products
// they replace, value for value; every grade kept is not all +-0.
template <class Alg, class MV, class F>
void check_single_grade_sandwiches(const Ref& ref, double tol) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int r = 0; r <= Alg::dimension; ++r)
    for (int s = 0; s <= Alg::dimension; ++s) {
      F fv[std::size(MV().c)], fx[std::size(MV().c)];
      for (size_t i = 0; i < std::size(fv); ++i) fv[i] = F(u(rng)), fx[i] = F(u(rng));
      const MV v = MV::from_full(fv, 1u << r), x = MV::from_full(fx, 1u << s);
      const RMV rv = to_ref(v, ref.size()), rx = to_ref(x, ref.size());
      const bool invertible = ref.norm2(rv) != 0;
      for (bool unit : {false, true}) {
        SCOPED_TRACE(std::string(unit ? "apply_unit_versor" : "apply_versor") + " of grades " + std::to_string(r) +
                     " and " + std::to_string(s));
        if (!unit && !invertible) continue;
        const MV got = unit ? apply_unit_versor(v, x) : apply_versor(v, x);
        const MV two = gp(gp(v, x), unit ? reverse(v) : versor_inverse(v));  // on grade s below
        for (int blade = 0; blade < ref.size(); ++blade)
          EXPECT_EQ(got.get(unsigned(blade)), std::popcount(unsigned(blade)) == s ? two.get(unsigned(blade)) : F(0))
              << "blade " << blade;
        // V X ~V (/ <V ~V>_0) on grade s: v is any grade part, not only a versor
        const RMV vxw = ref.gp(ref.gp(rv, rx), ref.reverse(rv));
        const RMV expected = ref.grade(unit ? vxw : ref.scale(vxw, 1 / ref.norm2(rv)), s);
        EXPECT_TRUE(close(to_ref(got, ref.size()), expected, tol));
        unsigned nonzero = 0;
        for (int blade = 0; blade < ref.size(); ++blade)
          if (got.get(unsigned(blade)) != F(0)) nonzero |= 1u << std::popcount(unsigned(blade));
        EXPECT_EQ(got.gu & ~nonzero, 0u) << "a grade of zeros kept";
      }
    }
}

}  // namespace checks

namespace checks {

// Fills the testing header's outermorphism matrix with a fixed well-conditioned
// map, and returns the same numbers for the reference.
template <class F, size_t N>
std::vector<std::vector<double>> set_om_matrix(F (&m)[N][N]) {
  std::mt19937 rng(34);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<std::vector<double>> out(N, std::vector<double>(N));
  for (size_t i = 0; i < N; ++i)
    for (size_t j = 0; j < N; ++j) {
      m[i][j] = F((i == j ? 1.0 : 0.0) + u(rng));
      out[i][j] = double(m[i][j]);
    }
  return out;
}

}  // namespace checks

// The checks of one generated algebra NAME (its NAME_testing.hpp included),
// against the reference for the metric given last, written in the test and
// not read from the spec; FLOAT_TOLERANCE for the float implementations.
#define GENERATED_ALGEBRA_TESTS(NAME, FLOAT_TOLERANCE, ...)                                                          \
  namespace {                                                                                                        \
  struct NAME##_tables {                                                                                             \
    static constexpr int dimension = NAME::dimension;                                                                \
    static constexpr const int* blade_at = NAME::blade_at;                                                           \
  };                                                                                                                 \
  const checks::Ref& NAME##_reference() {                                                                            \
    static const checks::Ref ref(std::vector<std::vector<double>> __VA_ARGS__);                                      \
    return ref;                                                                                                      \
  }                                                                                                                  \
  TEST(NAME, SpecializedAndGenericDoubleMatchReference) {                                                            \
    using NAME::f64::mv;                                                                                             \
    auto m = checks::set_om_matrix(NAME::f64::testing::om_matrix);                                                   \
    checks::check_all_functions<NAME##_tables, mv, double>(                                                          \
        NAME##_reference(), NAME::f64::testing::entries, 1e-10, 20, m,                                               \
        +[](const mv& x) { return apply_om(NAME::f64::make_om(NAME::f64::testing::om_matrix), x); });                \
  }                                                                                                                  \
  TEST(NAME, SpecializedAndGenericFloatMatchReference) {                                                             \
    using NAME::f32::mv;                                                                                             \
    auto m = checks::set_om_matrix(NAME::f32::testing::om_matrix);                                                   \
    checks::check_all_functions<NAME##_tables, mv, float>(                                                           \
        NAME##_reference(), NAME::f32::testing::entries, FLOAT_TOLERANCE, 20, m,                                     \
        +[](const mv& x) { return apply_om(NAME::f32::make_om(NAME::f32::testing::om_matrix), x); });                \
  }                                                                                                                  \
  TEST(NAME, GenericOnFullMultivectorsDouble) {                                                                      \
    checks::check_generic_on_full<NAME##_tables, NAME::f64::mv, double>(NAME##_reference(), 1e-10);                  \
  }                                                                                                                  \
  TEST(NAME, GenericOnFullMultivectorsFloat) {                                                                       \
    checks::check_generic_on_full<NAME##_tables, NAME::f32::mv, float>(NAME##_reference(), FLOAT_TOLERANCE);         \
  }                                                                                                                  \
  TEST(NAME, GenericProductsDropTheGradesThatComeOutZero) {                                                          \
    checks::check_products_drop_zero_grades<NAME##_tables, NAME::f64::mv, double>(NAME##_reference());               \
    checks::check_products_drop_zero_grades<NAME##_tables, NAME::f32::mv, float>(NAME##_reference());                \
  }                                                                                                                  \
  TEST(NAME, GenericSingleGradeSandwiches) {                                                                         \
    checks::check_single_grade_sandwiches<NAME##_tables, NAME::f64::mv, double>(NAME##_reference(), 1e-10);          \
    checks::check_single_grade_sandwiches<NAME##_tables, NAME::f32::mv, float>(NAME##_reference(), FLOAT_TOLERANCE); \
  }                                                                                                                  \
  TEST(NAME, GenericCopiesKeepEveryStoredGrade) {                                                                    \
    checks::check_copies<NAME##_tables, NAME::f64::mv, double>(NAME##_reference());                                  \
    checks::check_copies<NAME##_tables, NAME::f32::mv, float>(NAME##_reference());                                   \
  }                                                                                                                  \
  }
