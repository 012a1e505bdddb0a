#include "expand.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <set>

#include "orthogonal_product.hpp"
#include "term_order.hpp"

namespace gaigen {

Algebra make_algebra(const Spec& spec) { return Algebra(spec.basis, spec.metric); }

BladeSum pseudoscalar(const Algebra& alg) { return BladeSum{{alg.size() - 1, Rational(1)}}; }

// I^-1 = I / (I I), where I I is a scalar because I is a blade.
BladeSum pseudoscalar_inverse(const Algebra& alg) {
  Blade top = alg.size() - 1;
  const BladeSum& square = alg.geometric(top, top);
  auto it = square.find(0);
  if (it == square.end() || it->second.is_zero()) return {};
  return BladeSum{{top, Rational(1) / it->second}};
}

BladeSum complement_of_blade(const Algebra& alg, Blade b) {
  const Blade c = (alg.size() - 1) & ~b;
  return BladeSum{{c, Rational(reordering_sign(b, c))}};  // e_b ^ e_c = reordering_sign(b, c) I
}

// uncomplement(X) ^ X = I, so that uncomplement(complement(B)) = B.
BladeSum uncomplement_of_blade(const Algebra& alg, Blade b) {
  const Blade c = (alg.size() - 1) & ~b;
  return BladeSum{{c, Rational(reordering_sign(c, b))}};
}

SymMV symbolic_argument(const TypeSpec& type, const std::string& prefix, Variables& vars) {
  SymMV out;
  for (const Slot& s : type.slots) {
    if (s.constant) {
      if (!s.constant->is_zero()) out[s.blade] = constant_poly(*s.constant * Rational(s.sign));
    } else {
      out[s.blade] = variable_poly(vars.add(prefix + "." + s.identifier), Rational(s.sign));
    }
  }
  return out;
}

std::vector<int> reads(const Statement& s) {
  std::vector<int> ids;
  for (const Poly& p : s.values)
    for (const auto& [m, c] : p) ids.insert(ids.end(), m.begin(), m.end());
  return ids;
}

namespace {

// A linear map of basis blades applied to a symbolic multivector.
SymMV map_blades(const Algebra& alg, const SymMV& a, BladeSum (*image)(const Algebra&, Blade)) {
  SymMV r;
  for (const auto& [blade, p] : a)
    for (const auto& [b, c] : image(alg, blade)) add_to(r[b], p, c);
  return r;
}

Statement define(int local, Poly value, Op op = Op::value) {
  return Statement{Statement::Kind::define, local, op, "", 0, {}, {std::move(value)}};
}

// The rational q >= 0 with q q = c, where c is the square of one.
std::optional<Rational> exact_sqrt(Rational c) {
  auto root = [](std::int64_t n) -> std::optional<std::int64_t> {
    if (n < 0) return {};
    auto r = std::int64_t(std::sqrt(double(n)));
    while (r > 0 && __int128(r) * r > n) --r;
    while (__int128(r + 1) * (r + 1) <= n) ++r;
    if (__int128(r) * r != n) return {};
    return r;
  };
  const auto n = root(c.num()), d = root(c.den());
  if (!n || !d) return {};
  return Rational(*n, *d);
}

// x and q where p = c x x for one variable x, with |c| = q q for a rational
// q: then sqrt|p| = q |x| exactly (a one-coordinate value's <X ~X>_0).
std::optional<std::pair<int, Rational>> one_square(const Poly& p) {
  if (p.size() != 1) return {};
  const auto& [m, c] = *p.begin();
  if (m.size() != 2 || m[0] != m[1]) return {};
  const auto q = exact_sqrt(c < Rational(0) ? -c : c);
  if (!q) return {};
  return std::pair{m[0], *q};
}

int count_multiplications(const Poly& p) {
  int n = 0;
  for (const auto& [m, c] : p) n += int(m.size()) - 1 + (m.empty() || c == Rational(1) || c == Rational(-1) ? 0 : 1);
  return std::max(n, 0);
}

class Expander {
 public:
  Expander(const Spec& spec, const Algebra& alg) : spec_(spec), alg_(alg) { out_.types = spec.types; }

  Expansion run() {
    for (const FunctionSpec& f : spec_.functions) function(f);
    for (const ConstantSpec& c : spec_.constants) {
      SymMV value = constant_mv(c.value);
      out_.constant_types.push_back({c.name, fit_type(value, false)});
    }
    return std::move(out_);
  }

 private:
  const TypeSpec& type(const std::string& name) const {
    for (const auto& t : out_.types)
      if (t.name == name) return t;
    throw std::logic_error("undeclared type " + name);
  }

  // Replaces every non-trivial coordinate by a named intermediate, so that a
  // following product multiplies numbers rather than expanded polynomials.
  SymMV stage(const SymMV& value, const std::string& prefix, ExpandedFunction& f) {
    SymMV out;
    for (const auto& [blade, p] : value) {
      bool trivial = is_constant(p) || (p.size() == 1 && p.begin()->first.size() == 1 &&
                                        (p.begin()->second == Rational(1) || p.begin()->second == Rational(-1)));
      if (trivial) {
        out[blade] = p;
        continue;
      }
      const int local = vars_.add(prefix + "_" + alg_.blade_identifier(blade) + "_");
      f.body.push_back(define(local, p));
      f.multiplications += count_multiplications(p);
      out[blade] = variable_poly(local);
    }
    return out;
  }

  Poly scalar_statement(const std::string& name, const Poly& p, ExpandedFunction& f) {
    if (is_constant(p)) return p;
    const int local = vars_.add(name);
    f.body.push_back(define(local, p));
    f.multiplications += count_multiplications(p);
    return variable_poly(local);
  }

  // Multiplies the result by 1 / <V ~V>_0: folded when that is a constant,
  // else applied once per result coordinate as a common factor.
  SymMV divide_by_norm2(const SymMV& r, const SymMV& v, ExpandedFunction& f, const FunctionSpec& at) {
    const Poly n2 = scalar_part(product(alg_, Product::scalar, v, sign_by_grade(v, reverse_sign)));
    if (auto one = divided_by_one_square(r, n2, f, at)) return *one;
    Poly inv = reciprocal(n2, "n2_", "<X ~X>", f, at);
    if (is_constant(inv)) return times(r, inv);
    f.result_factor = inv;
    return r;
  }

  // Where <V ~V>_0 = c x x for one variable x and every coordinate of r is
  // k x (V has one coordinate, r is ~V): r / (c x x) = (k / c) / x, one
  // division and no product, with no overflow or underflow of x x.
  std::optional<SymMV> divided_by_one_square(const SymMV& r, const Poly& n2, ExpandedFunction& f,
                                             const FunctionSpec& at) {
    if (n2.size() != 1 || n2.begin()->first.size() != 2 || n2.begin()->first[0] != n2.begin()->first[1]) return {};
    const int x = n2.begin()->first[0];
    const Rational c = n2.begin()->second;
    for (const auto& [blade, p] : r)
      if (p.size() != 1 || p.begin()->first != Monomial{x}) return {};
    const Poly inv = reciprocal(variable_poly(x), "x_", "<X ~X>", f, at);
    SymMV out;
    for (const auto& [blade, p] : r) out[blade] = constant_poly(p.begin()->second / c) * inv;
    return out;
  }

  static Poly scalar_part(const SymMV& x) {
    auto it = x.find(0);
    return it == x.end() ? Poly{} : it->second;
  }

  // 1 / d as a polynomial: folded when d is constant, else the intermediates
  // 'name' (d) and "inv_" 'name' (its reciprocal).
  Poly reciprocal(const Poly& d, const std::string& name, const std::string& what, ExpandedFunction& f,
                  const FunctionSpec& at) {
    if (d.empty())
      throw SpecError(at.where, "the argument of '" + std::string(info(at.kind).name) + "' has " + what +
                                    " identically zero: it has no inverse");
    if (is_constant(d)) return constant_poly(Rational(1) / constant_value(d));
    Poly named = scalar_statement(name, d, f);
    const int local = vars_.add("inv_" + name);
    f.body.push_back(define(local, named, Op::reciprocal));
    return variable_poly(local);
  }

  // exp of a bivector B (plus the scalar a0) whose W = <B B>_4 squares to a
  // scalar (every bivector up to 5 dimensions): c0 + cb B + cbw B W + cw W,
  // the coefficients from s = <B B>_0 and w2 = W W at run time
  // (gaigen/runtime/bivector_exp.hpp); w2 identically 0 (PGA) calls the
  // simpler form. False where W W is not a scalar.
  bool exp_of_bivector(const SymMV& B, const Poly& a0, const SymMV& square, ExpandedFunction& f, SymMV& r) {
    const SymMV w_value = select_grades(square, 16u);
    if (grade_mask(product(alg_, Product::geometric, w_value, w_value)) & ~1u) return false;
    const SymMV W = stage(w_value, "w", f);
    SymMV ww = product(alg_, Product::geometric, W, W);
    const Poly s = scalar_statement("s_", square.count(0) ? square.at(0) : Poly{}, f);
    const Poly w2 = scalar_statement("w2_", ww.count(0) ? ww[0] : Poly{}, f);
    const std::vector<Poly> k =
        w2.empty() ? coefficients(f, "exp_terms_", "exp_coefficients_w2_zero_", {s, a0}, {"c0", "cb", "cbw", "cw"})
                   : coefficients(f, "exp_terms_", "exp_coefficients_", {s, w2, a0}, {"c0", "cb", "cbw", "cw"});
    r = times(B, k[1]);
    add_scaled(r, product(alg_, Product::geometric, B, W), k[2]);
    add_scaled(r, W, k[3]);
    add_to(r[0], k[0]);
    return true;
  }

  // A runtime function's coefficients (const TYPE k_ = FUNCTION(values...)),
  // as the variables k_.FIELD.
  std::vector<Poly> coefficients(ExpandedFunction& f, const char* type, const char* function, std::vector<Poly> values,
                                 std::initializer_list<const char*> fields) {
    f.body.push_back(
        Statement{Statement::Kind::coefficients, vars_.add("k_"), Op::value, function, 0, {type}, std::move(values)});
    std::vector<Poly> out;
    for (const char* field : fields) out.push_back(variable_poly(vars_.add(std::string("k_.") + field)));
    return out;
  }

  // normalize(V) = k V - k b / (2 a) I V with V ~V = a + b I + ..., k = 1 / sqrt|a|;
  // b only where I I = 0 (the dual-number square root).
  SymMV normalized(const SymMV& v, ExpandedFunction& f, const FunctionSpec& at) {
    SymMV n = product(alg_, Product::geometric, v, sign_by_grade(v, reverse_sign));
    if (!n.count(0))
      throw SpecError(at.where, "the argument of 'normalize' has <X ~X> identically zero: it has no norm");
    const Blade top = alg_.size() - 1;
    const bool dual_number = null_pseudoscalar(alg_) && n.count(top);
    if (!dual_number)
      if (auto r = normalized_one_coordinate(v, n[0], f)) return *r;
    const Poly n2 = scalar_statement("n2_", n[0], f);
    const int k = vars_.add("k_");
    f.body.push_back(define(k, n2, Op::inverse_sqrt_abs));
    SymMV r = times(v, variable_poly(k));
    if (!dual_number) return r;
    const Poly b = scalar_statement("b_", n[top], f);
    const int inv = vars_.add("inv_n2_");
    f.body.push_back(define(inv, n2, Op::reciprocal));
    const Poly t =
        scalar_statement("t_", variable_poly(k) * b * variable_poly(inv) * constant_poly(Rational(-1, 2)), f);
    add_scaled(r, product(alg_, Product::geometric, constant_mv(pseudoscalar(alg_)), v), t);
    return r;
  }

  // Where <V ~V>_0 = c x x with |c| = q q (one_square) and every coordinate
  // of V a multiple of x (V has one coordinate): V / sqrt|<V ~V>_0| =
  // (V / x) (x / |x|) / q, with no square root and exactly +-1 / q per blade.
  std::optional<SymMV> normalized_one_coordinate(const SymMV& v, const Poly& n2, ExpandedFunction& f) {
    const auto square = one_square(n2);
    if (!square) return {};
    const auto [x, q] = *square;
    for (const auto& [blade, p] : v)
      if (p.size() != 1 || p.begin()->first != Monomial{x}) return {};
    const int u = vars_.add("u_");
    f.body.push_back(define(u, variable_poly(x), Op::over_abs));
    SymMV r;
    for (const auto& [blade, p] : v) r[blade] = variable_poly(u, p.begin()->second / q);
    return r;
  }

  // log and sqrt of an even versor V0 + V2 + V4 up to 5 dimensions, from the
  // runtime coefficients of V0, p = <V2 V2>_0, q = V4 V4 (versor_log.hpp);
  // q identically 0 (PGA's motors, rotors) calls the real closed-form log and
  // the simpler sqrt.
  // False where V has other grades or V4 V4 is not a scalar.
  bool versor_function(FunctionKind kind, const SymMV& v, ExpandedFunction& f, SymMV& r) {
    if ((grade_mask(v) & ~21u) || alg_.dimension() > 5) return false;
    const SymMV v2 = select_grades(v, 4u), v4 = select_grades(v, 16u);
    SymMV q4 = product(alg_, Product::geometric, v4, v4);
    if (grade_mask(q4) & ~1u) return false;
    const Blade top = alg_.size() - 1;
    const bool dual = alg_.dimension() == 4 && null_pseudoscalar(alg_);
    if (kind == FunctionKind::sqrt && !v4.empty() && !dual) return false;
    SymMV p2 = product(alg_, Product::scalar, v2, v2);
    const Poly v0 = v.count(0) ? v.at(0) : Poly{};
    const Poly p = scalar_statement("p_", p2.count(0) ? p2[0] : Poly{}, f);
    const Poly q = scalar_statement("q_", q4.count(0) ? q4[0] : Poly{}, f);
    const Blade pi = pi_plane(alg_);
    if (kind == FunctionKind::log) {
      const std::vector<Poly> k =
          q.empty() ? coefficients(f, "log_terms_", "log_coefficients_q_zero_", {v0, p}, {"a", "x", "pi_e"})
                    : coefficients(f, "log_terms_", "log_coefficients_", {v0, p, q}, {"a", "x", "pi_e"});
      r = times(v2, k[0]);
      add_scaled(r, select_grades(product(alg_, Product::geometric, v2, v4), 4u), k[1]);
      if (pi) add_to(r[pi], k[2]);
    } else {
      const Poly b = v4.count(top) ? v4.at(top) : Poly{};
      const std::vector<Poly> k =
          q.empty()
              ? coefficients(f, "sqrt_terms_", "sqrt_coefficients_q_zero_", {v0, p, b}, {"s0", "f", "g", "h", "e"})
              : coefficients(f, "sqrt_terms_", "sqrt_coefficients_", {v0, p, q, b}, {"s0", "f", "g", "h", "e"});
      const SymMV parts = linear_combination(v2, 1, v4, 1);
      r = times(parts, k[1]);
      add_to(r[0], k[0]);
      if (!v4.empty()) {
        add_scaled(r, product(alg_, Product::geometric, constant_mv(pseudoscalar(alg_)), parts),
                   k[2] * constant_poly(-1));
        add_to(r[top], k[3], Rational(-1));
      }
      if (pi) add_to(r[pi], k[4]);
    }
    return true;
  }

  static void add_scaled(SymMV& r, const SymMV& x, const Poly& factor) {
    for (const auto& [blade, p] : x) add_to(r[blade], p * factor);
  }

  // The inverse of any value of A's type in closed form (Hitzer and Sangwine,
  // "Multivector and multivector matrix inverses in real Clifford algebras",
  // 2017), with A-bar the Clifford conjugate, A-hat the grade involution and
  // m_[i,j] the negation of grades i and j: the cheapest of
  //   ~A / <A ~A>_0                    where A ~A is a scalar (blades, versors)
  //   A-bar / (A A-bar)                where A A-bar is a scalar (n <= 2)
  //   A-bar P-hat / (P P-hat)          P = A A-bar, where P P-hat is a scalar (n <= 3)
  //   A-bar m_[3,4](P) / (P m_[3,4](P))   where that is a scalar (n <= 4)
  //   A-bar P-hat m_[1,4](B) / <B m_[1,4](B)>_0   B = P P-hat, for n <= 5
  // (A-hat ~A = P-hat.) Each of the first four is used only where its
  // denominator comes out a scalar symbolically, which proves A N = d, so
  // that N / d is the inverse; the last is Hitzer and Sangwine's theorem for
  // n = 5, which holds for n < 5 too. Staged between products, so that each
  // multiplies numbers, not polynomials. Returns false beyond 5 dimensions
  // where no form applies.
  bool inverse_in_closed_form(const SymMV& a, ExpandedFunction& f, const FunctionSpec& fs, SymMV& r) {
    auto scalar_only = [](const SymMV& x) { return (grade_mask(x) & ~1u) == 0; };
    const SymMV rev = sign_by_grade(a, reverse_sign);
    if (scalar_only(product(alg_, Product::geometric, a, rev))) {
      r = divide_by_norm2(rev, a, f, fs);
      return true;
    }
    const SymMV bar = sign_by_grade(a, conjugate_sign);
    const SymMV a_bar = product(alg_, Product::geometric, a, bar);
    SymMV numerator;
    Poly d;
    if (scalar_only(a_bar)) {
      numerator = bar, d = scalar_part(a_bar);
    } else {
      const SymMV p = stage(a_bar, "p", f), p_hat = sign_by_grade(p, involution_sign), p34 = negate_grades(p, 3, 4);
      const SymMV d3 = product(alg_, Product::geometric, p, p_hat), d4 = product(alg_, Product::geometric, p, p34);
      if (scalar_only(d3)) {
        numerator = product(alg_, Product::geometric, bar, p_hat), d = scalar_part(d3);
      } else if (scalar_only(d4)) {
        numerator = product(alg_, Product::geometric, bar, p34), d = scalar_part(d4);
      } else if (alg_.dimension() <= 5) {
        const SymMV b = stage(d3, "b", f), b14 = negate_grades(b, 1, 4);
        numerator =
            product(alg_, Product::geometric, stage(product(alg_, Product::geometric, bar, p_hat), "n", f), b14);
        d = scalar_part(product(alg_, Product::scalar, b, b14));
      } else {
        return false;
      }
    }
    Poly inv = reciprocal(d, "d_", "the closed form's denominator A N", f, fs);
    if (is_constant(inv))
      r = times(numerator, inv);
    else
      r = numerator, f.result_factor = inv;
    return true;
  }

  static SymMV negate_grades(const SymMV& x, int g1, int g2) {
    SymMV out = x;
    for (auto& [blade, p] : out)
      if (grade_of(blade) == g1 || grade_of(blade) == g2) p = p * constant_poly(-1);
    return out;
  }

  void function(const FunctionSpec& fs) {
    try {
      expand_function(fs);
    } catch (const std::overflow_error&) {
      throw SpecError(fs.where,
                      "the expansion of '" + std::string(info(fs.kind).name) +
                          "' on these types overflows gaigen's 64-bit rationals: the metric's entries are too large "
                          "for it (see docs/spec-format.md, Limits)");
    }
  }

  void expand_function(const FunctionSpec& fs) {
    vars_ = Variables();
    ExpandedFunction f;
    f.kind = fs.kind;
    const FunctionInfo& kind = info(fs.kind);
    f.grade = kind.signature == Signature::grade ? fs.grade : -1;
    f.name = kind.signature == Signature::grade ? kind.name + std::to_string(f.grade) : kind.name;
    f.scalar_argument = kind.signature == Signature::scalar;
    f.om_argument = kind.signature == Signature::outermorphism;
    f.argument_types = fs.argument_types;
    std::vector<SymMV> args;
    const char* prefixes[] = {"a_", "b_"};        // the generated code's own names end in '_'; no user name does
    std::map<std::string, Coordinate> locations;  // argument coordinates by name, for order_terms
    for (size_t i = 0; i < fs.argument_types.size(); ++i) {
      const TypeSpec& t = type(fs.argument_types[i]);
      args.push_back(symbolic_argument(t, prefixes[i], vars_));
      int member = 0;
      for (const Slot& s : t.slots)
        if (!s.constant) locations[prefixes[i] + std::string(".") + s.identifier] = Coordinate{int(i), member++};
    }
    auto where = [&](int id) {
      auto it = locations.find(vars_.name(id));
      return it == locations.end() ? Coordinate{} : it->second;
    };
    const SymMV& a = args[0];
    SymMV r;
    std::optional<Poly> scalar;  // for functions whose value is a number
    auto need_dual = [&](const BladeSum& value) {
      if (pseudoscalar_inverse(alg_).empty())
        throw SpecError(fs.where, "'" + std::string(info(fs.kind).name) +
                                      "' needs an invertible pseudoscalar, and this metric is degenerate (I I = 0); '" +
                                      (fs.kind == FunctionKind::dual ? "complement" : "uncomplement") +
                                      "' is the metric-free alternative");
      return constant_mv(value);
    };
    switch (fs.kind) {
      case FunctionKind::gp:
      case FunctionKind::op:
      case FunctionKind::lc:
      case FunctionKind::rc:
      case FunctionKind::sp:
      case FunctionKind::hip:
        r = shortest_product(alg_, *kind.product, a, args[1], vars_, f.body, f.multiplications);
        break;
      case FunctionKind::add:
        r = linear_combination(a, 1, args[1], 1);
        break;
      case FunctionKind::sub:
        r = linear_combination(a, 1, args[1], -1);
        break;
      case FunctionKind::neg:
        r = times(a, constant_poly(-1));
        break;
      case FunctionKind::scale:
        r = times(a, variable_poly(vars_.add("s_")));
        break;
      case FunctionKind::reverse:
        r = sign_by_grade(a, reverse_sign);
        break;
      case FunctionKind::involution:
        r = sign_by_grade(a, involution_sign);
        break;
      case FunctionKind::conjugate:
        r = sign_by_grade(a, conjugate_sign);
        break;
      case FunctionKind::grade:
        r = select_grades(a, 1u << fs.grade);
        break;
      case FunctionKind::dual:
        r = product(alg_, Product::left_contraction, a, need_dual(pseudoscalar_inverse(alg_)));
        break;
      case FunctionKind::undual:
        r = product(alg_, Product::left_contraction, a, need_dual(pseudoscalar(alg_)));
        break;
      case FunctionKind::complement:
        r = map_blades(alg_, a, complement_of_blade);
        break;
      case FunctionKind::uncomplement:
        r = map_blades(alg_, a, uncomplement_of_blade);
        break;
      case FunctionKind::rp: {
        // Metric-free: the outer product of the complements, complemented back.
        SymMV ca = map_blades(alg_, a, complement_of_blade), cb = map_blades(alg_, args[1], complement_of_blade);
        r = map_blades(alg_, shortest_product(alg_, Product::outer, ca, cb, vars_, f.body, f.multiplications),
                       uncomplement_of_blade);
        break;
      }
      case FunctionKind::cp:
        r = linear_combination(product(alg_, Product::geometric, a, args[1]), Rational(1, 2),
                               product(alg_, Product::geometric, args[1], a), Rational(-1, 2));
        break;
      case FunctionKind::norm2:
      case FunctionKind::norm: {
        auto square = product(alg_, Product::scalar, a, sign_by_grade(a, reverse_sign));
        scalar = square.count(0) ? square[0] : Poly{};
        if (fs.kind != FunctionKind::norm) break;
        f.result_op = Op::sqrt_abs;
        if (const auto one = one_square(*scalar)) {  // sqrt(c x x) = q |x|, exactly
          scalar = variable_poly(one->first, one->second);
          f.result_op = Op::abs;
        }
        break;
      }
      case FunctionKind::inverse:
        if (!inverse_in_closed_form(a, f, fs, r)) {
          out_.not_specialized.push_back(
              "inverse(" + fs.argument_types[0] +
              "): no closed form beyond 5 dimensions; falls back to the generic general inverse");
          return;
        }
        break;
      case FunctionKind::versor_inverse:
        r = divide_by_norm2(sign_by_grade(a, reverse_sign), a, f, fs);
        break;
      case FunctionKind::apply_versor: {
        // V X V^-1 = (V X) ~V / <V ~V>_0, projected on the grades of X: a
        // versor preserves grade, and the projection drops the parts that
        // cancel only because V satisfies the versor constraints.
        SymMV vx = stage(product(alg_, Product::geometric, a, args[1]), "vx", f);
        unsigned grades = 0;
        for (const Slot& s : type(fs.argument_types[1]).slots) grades |= 1u << grade_of(s.blade);
        r = divide_by_norm2(
            select_grades(product(alg_, Product::geometric, vx, sign_by_grade(a, reverse_sign)), grades), a, f, fs);
        break;
      }
      case FunctionKind::apply_unit_versor: {
        // V X ~V for a unit versor (V ~V = 1, e.g. a rotor exp(B), a
        // translator, their products, a unit vector): V X V^-1 without the
        // division by <V ~V>_0 that apply_versor cannot fold (it does not
        // know that V is unit), projected on the grades of X as there.
        SymMV vx = stage(product(alg_, Product::geometric, a, args[1]), "vx", f);
        unsigned grades = 0;
        for (const Slot& s : type(fs.argument_types[1]).slots) grades |= 1u << grade_of(s.blade);
        r = select_grades(product(alg_, Product::geometric, vx, sign_by_grade(a, reverse_sign)), grades);
        break;
      }
      case FunctionKind::apply_om:
        break;  // expanded below, once the arguments are known
      case FunctionKind::normalize:
        r = normalized(a, f, fs);
        break;
      case FunctionKind::log:
      case FunctionKind::sqrt:
        if (versor_function(fs.kind, a, f, r)) break;
        out_.not_specialized.push_back(
            std::string(kind.name) + "(" + fs.argument_types[0] +
            (fs.kind == FunctionKind::log ? "): not an even type of at most 5 dimensions whose 4-vector part squares "
                                            "to a scalar; falls back to the generic log"
                                          : "): not an even type of at most 5 dimensions without a 4-vector part (or "
                                            "only I, with I I = 0); falls back to the generic sqrt, exp(log(V) / 2)"));
        return;
      case FunctionKind::exp: {
        // exp(a0 + A) = e^a0 exp(A), the scalar part a0 commuting with all. Where
        // A A = s2 is a scalar for every value of the type (2-blades, or a
        // vector and a bivector that anticommute), exp(A) = cos + sin A / alpha
        // (s2 = -alpha^2 < 0), cosh + sinh A / alpha (s2 = alpha^2 > 0), or 1 + A.
        // Elsewhere (a non-simple bivector: A A has a grade-4 part) no closed
        // form is emitted, and the call falls back to the generic series.
        SymMV A = a;
        Poly a0 = A.count(0) ? A[0] : Poly{};
        A.erase(0);
        SymMV square = product(alg_, Product::geometric, A, A);
        if (grade_mask(square) & ~1u) {
          if (grade_mask(A) == 4u && grade_mask(square) == (1u | 16u) && exp_of_bivector(A, a0, square, f, r)) break;
          out_.not_specialized.push_back("exp(" + fs.argument_types[0] +
                                         "): A A is not a scalar, nor A a bivector whose W = <A A>_4 squares to a "
                                         "scalar; falls back to the generic exp (scaling and squaring)");
          return;
        }
        Poly s2 = scalar_statement("s2_", square.count(0) ? square[0] : Poly{}, f);
        Statement e{Statement::Kind::exp_of_square, -1, Op::value, "", 0, {}, {s2}};
        if (!a0.empty()) e.values.push_back(a0);
        f.body.push_back(std::move(e));
        r = times(A, variable_poly(vars_.add("sn_")));
        r[0] = variable_poly(vars_.add("c_"));
        break;
      }
    }
    if (fs.kind == FunctionKind::exp || fs.kind == FunctionKind::log ||
        fs.kind == FunctionKind::sqrt)  // terms that cancelled
      for (auto it = r.begin(); it != r.end();) it = it->second.empty() ? r.erase(it) : std::next(it);
    if (fs.kind == FunctionKind::apply_om) {
      // f(X) = Σ x_B f(B): each coordinate times the column of B in the
      // matrix of its grade (M.g<k>[row][column], blades in bitmap order).
      r.clear();
      for (const auto& [blade, x] : a) {
        int g = grade_of(blade);
        if (g == 0) {
          add_to(r[0], x);
          continue;
        }
        std::vector<Blade> same = alg_.blades_of_grade(g);
        size_t column = std::find(same.begin(), same.end(), blade) - same.begin();
        for (size_t row = 0; row < same.size(); ++row) {
          std::string entry =
              "M_.g" + std::to_string(g) + "[" + std::to_string(row) + "][" + std::to_string(column) + "]";
          add_to(r[same[row]], x * variable_poly(vars_.add(entry)));
        }
      }
      for (auto it = r.begin(); it != r.end();) it = it->second.empty() ? r.erase(it) : std::next(it);
    }
    if (scalar) {
      f.result_type = "F";
      f.multiplications += count_multiplications(*scalar);
      f.result_fields = {Terms(scalar->begin(), scalar->end())};
    } else {
      f.result_type = fit_type(r, true);
      if (f.result_type == "F") {
        f.result_fields = {r.count(0) ? Terms(r[0].begin(), r[0].end()) : Terms{}};
        if (r.count(0)) f.multiplications += count_multiplications(r[0]);
      } else {
        std::vector<Poly> fields;
        for (const Slot& s : type(f.result_type).slots) {
          if (s.constant) continue;
          Poly p;
          if (r.count(s.blade)) add_to(p, r[s.blade], Rational(s.sign));
          f.multiplications += count_multiplications(p);
          fields.push_back(std::move(p));
        }
        f.result_fields = order_terms(fields, where);
      }
    }
    f.vars = std::move(vars_);
    drop_unread_locals(f);
    out_.functions.push_back(std::move(f));
  }

  // Removes the locals that no later statement and no result field reads (for
  // example staged blades that the final grade projection does not need),
  // last first, so that what only a dropped local read goes too.
  static void drop_unread_locals(ExpandedFunction& f) {
    std::set<int> read;
    for (const Terms& field : f.result_fields)
      for (const auto& [m, c] : field) read.insert(m.begin(), m.end());
    if (f.result_factor)
      for (const auto& [m, c] : *f.result_factor) read.insert(m.begin(), m.end());
    for (size_t i = f.body.size(); i-- > 0;) {
      const Statement& s = f.body[i];
      if (s.kind == Statement::Kind::define && !read.count(s.local)) {
        f.body.erase(f.body.begin() + long(i));
        continue;
      }
      for (int id : reads(s)) read.insert(id);
    }
  }

  // The tightest declared type that holds the value's blades (its constant
  // coordinates matching exactly), else the synthetic type of exactly those
  // blades: a synthetic type made for another function is reused only if it
  // has the same blades, never as a looser fit with fields always zero. A
  // function whose value is a scalar returns a plain number, "F".
  std::string fit_type(const SymMV& value, bool scalar_is_number) {
    bool scalar_only = true;
    for (const auto& [blade, p] : value) scalar_only &= blade == 0;
    if (scalar_only && scalar_is_number) return "F";
    const TypeSpec* best = nullptr;
    for (const TypeSpec& t : out_.types) {
      if (t.synthetic && t.slots.size() != value.size()) continue;
      bool fits = true;
      for (const auto& [blade, p] : value) {
        const Blade b = blade;  // a structured binding, which clang before 16 cannot capture
        auto slot = std::find_if(t.slots.begin(), t.slots.end(), [b](const Slot& s) { return s.blade == b; });
        if (slot == t.slots.end()) {
          fits = false;
          break;
        }
        if (slot->constant && !(is_constant(p) && constant_value(p) == *slot->constant * Rational(slot->sign)))
          fits = false;
      }
      for (const Slot& s : t.slots)
        if (s.constant && !s.constant->is_zero() && !value.count(s.blade)) fits = false;
      if (fits && (!best || t.slots.size() < best->slots.size())) best = &t;
    }
    if (best) return best->name;
    TypeSpec synthetic;
    synthetic.synthetic = true;
    std::vector<Blade> blades;
    for (const auto& [blade, p] : value) blades.push_back(blade);
    std::stable_sort(blades.begin(), blades.end(), [](Blade x, Blade y) { return grade_of(x) < grade_of(y); });
    synthetic.name = synthetic_type_name(alg_, blades);
    synthetic.slots = synthetic_type_slots(alg_, out_.types, blades);
    out_.types.push_back(synthetic);
    return synthetic.name;
  }

  const Spec& spec_;
  const Algebra& alg_;
  Expansion out_;
  Variables vars_;
};

}  // namespace

// Named by content, so that the name is the same in every generation and a
// profile can name it: whole grades "grades_0_2", else "synthetic_" and the
// hexadecimal bitmap of the blades (bit b for blade b).
std::string synthetic_type_name(const Algebra& alg, const std::vector<Blade>& blades) {
  unsigned grades = 0;
  for (Blade b : blades) grades |= 1u << grade_of(b);
  size_t full = 0;
  for (int g = 0; g <= alg.dimension(); ++g)
    if (grades & (1u << g)) full += alg.blades_of_grade(g).size();
  if (full == blades.size()) {
    std::string name = "grades";
    for (int g = 0; g <= alg.dimension(); ++g)
      if (grades & (1u << g)) name += "_" + std::to_string(g);
    return name;
  }
  std::string bits(alg.size() / 4 + (alg.size() < 4), '0');  // one hex digit per 4 blades, highest first
  for (Blade b : blades) {
    char& digit = bits[bits.size() - 1 - b / 4];
    int value = (digit <= '9' ? digit - '0' : digit - 'a' + 10) | (1 << (b % 4));
    digit = "0123456789abcdef"[value];
  }
  return "synthetic_" + bits;
}

// Grade by grade; inside a grade, like the first spec type whose slots are
// exactly that grade's blades (their order, signs and spellings), so that a
// sum of grade types into a synthetic type copies each in order; in bitmap
// order where no spec type holds the whole grade.
std::vector<Slot> synthetic_type_slots(const Algebra& alg, const std::vector<TypeSpec>& types,
                                       const std::vector<Blade>& blades) {
  std::vector<Slot> slots;
  for (int g = 0; g <= alg.dimension(); ++g) {
    const std::vector<Blade> grade = alg.blades_of_grade(g);
    std::vector<Slot> layout;
    for (Blade b : grade) layout.push_back(Slot{b, 1, alg.blade_identifier(b), std::nullopt});
    for (const TypeSpec& t : types) {
      bool whole_grade = !t.synthetic && t.slots.size() == grade.size();
      for (const Slot& s : t.slots) whole_grade &= grade_of(s.blade) == g && !s.constant;
      if (whole_grade) {
        layout = t.slots;
        break;
      }
    }
    for (const Slot& s : layout)
      if (std::find(blades.begin(), blades.end(), s.blade) != blades.end()) slots.push_back(s);
  }
  return slots;
}

std::optional<std::vector<Blade>> synthetic_type_blades(const Algebra& alg, const std::string& name) {
  std::vector<Blade> blades;
  if (name.rfind("grades_", 0) == 0) {
    unsigned grades = 0;
    for (size_t at = 6; at < name.size(); at += 2) {
      if (name[at] != '_' || at + 1 >= name.size() || !std::isdigit(static_cast<unsigned char>(name[at + 1])))
        return std::nullopt;
      int g = name[at + 1] - '0';
      if (g > alg.dimension() || (grades >> g & 1)) return std::nullopt;
      grades |= 1u << g;
    }
    for (int g = 0; g <= alg.dimension(); ++g)
      if (grades >> g & 1)
        for (Blade b : alg.blades_of_grade(g)) blades.push_back(b);
  } else if (name.rfind("synthetic_", 0) == 0) {
    std::string bits = name.substr(10);
    if (bits.size() != alg.size() / 4 + (alg.size() < 4)) return std::nullopt;
    for (size_t i = 0; i < bits.size(); ++i) {
      int value = std::isdigit(static_cast<unsigned char>(bits[i])) ? bits[i] - '0'
                  : bits[i] >= 'a' && bits[i] <= 'f'                ? bits[i] - 'a' + 10
                                                                    : -1;
      if (value < 0) return std::nullopt;
      for (int k = 0; k < 4; ++k)
        if (value >> k & 1) {
          Blade b = Blade((bits.size() - 1 - i) * 4 + k);
          if (b >= alg.size()) return std::nullopt;
          blades.push_back(b);
        }
    }
    std::stable_sort(blades.begin(), blades.end(), [](Blade x, Blade y) { return grade_of(x) < grade_of(y); });
  } else {
    return std::nullopt;
  }
  if (blades.empty() || synthetic_type_name(alg, blades) != name) return std::nullopt;
  return blades;
}

Blade pi_plane(const Algebra& alg) {
  for (Blade b : alg.blades_of_grade(2)) {  // bitmap order
    const BladeSum& square = alg.geometric(b, b);
    if (square.size() == 1 && square.count(0) && square.at(0) == Rational(-1)) return b;
  }
  return 0;
}

bool null_pseudoscalar(const Algebra& alg) { return pseudoscalar_inverse(alg).empty(); }

Expansion expand(const Spec& spec, const Algebra& alg) { return Expander(spec, alg).run(); }

}  // namespace gaigen
