// The generic multivector's products: per product and pair of grade parts a
// kernel, in the user basis or the orthogonal one, whichever costs fewer
// terms; the single-grade and mixed-grade dispatch; the scalar products; and
// the versor applications, which chain two geometric-product kernels.
#include <map>
#include <sstream>
#include <stdexcept>

#include "congruence.hpp"
#include "emit.hpp"

namespace gaigen {

const KernelSet kernel_sets[] = {
    {"gp", Product::geometric},         {"op", Product::outer},  {"lc", Product::left_contraction},
    {"rc", Product::right_contraction}, {"sp", Product::scalar}, {"hip", Product::hestenes_inner},
};

namespace {

// The terms of the product of two basis blades, in the user basis or in the
// orthogonal basis o.
std::vector<BladeTerm> blade_terms(const Algebra& alg, const OrthogonalBasis* o, Product p, Blade a, Blade b) {
  std::vector<BladeTerm> out;
  if (o) {
    if (auto t = orthogonal_blade_product(*o, p, a, b)) out.push_back(*t);
  } else {
    for (const auto& [blade, c] : alg.product(p, a, b)) out.push_back(BladeTerm{blade, {c}});
  }
  return out;
}

// The terms of the product of the grade-r part of A and the grade-s part of
// B, in the user basis or (given o) the orthogonal one: per result coordinate
// (its grade-major index) the sum "c*A[i]*B[j] + ...", with A and B indexed
// in grade-major order too.
struct PairTerms {
  std::map<int, std::string> terms;
  unsigned grades = 0;  // the result grades that have a term
  size_t count = 0;     // the number of terms
};
PairTerms pair_terms(const Algebra& alg, const OrthogonalBasis* o, Product p, int r, int s, const std::string& A,
                     const std::string& B) {
  std::vector<Blade> order = grade_major_order(alg);
  std::vector<int> index(alg.size());
  for (size_t i = 0; i < order.size(); ++i) index[order[i]] = int(i);
  PairTerms out;
  for (Blade x : alg.blades_of_grade(r))
    for (Blade y : alg.blades_of_grade(s))
      for (const BladeTerm& bt : blade_terms(alg, o, p, x, y)) {
        std::string& t = out.terms[index[bt.blade]];
        const Rational& c = bt.factors[0];
        bool negative = c < Rational(0);
        std::string factor = factor_text(negative ? -c : c);
        for (size_t k = 1; k < bt.factors.size(); ++k) factor += bt.factors[k].to_cpp_float() + "*";
        std::string term =
            factor + A + "[" + std::to_string(index[x]) + "]*" + B + "[" + std::to_string(index[y]) + "]";
        t += t.empty() ? (negative ? "-" : "") + term : (negative ? " - " : " + ") + term;
        out.grades |= 1u << grade_of(bt.blade);
        ++out.count;
      }
  return out;
}

// One product's kernels, per pair of grade parts (r, s): its terms in the
// basis where they cost less (the orthogonal basis when its terms plus the
// changes of basis of the two parts and of the result grades are fewer than
// the user basis's terms).
struct PairKernel {
  bool orthogonal = false;
  PairTerms terms;  // on A = the a-side array, B = the b-side array
};

std::vector<std::vector<PairKernel>> product_kernels(const Algebra& alg, Product p) {
  int n = alg.dimension();
  const OrthogonalBasis* o = alg.orthogonal();
  std::vector<std::vector<PairKernel>> k(n + 1, std::vector<PairKernel>(n + 1));
  for (int r = 0; r <= n; ++r)
    for (int s = 0; s <= n; ++s) {
      PairKernel& pk = k[r][s];
      pk.terms = pair_terms(alg, nullptr, p, r, s, "A", "B");
      if (!o || pk.terms.count == 0) continue;
      PairTerms ot = pair_terms(alg, o, p, r, s, "A", "B");
      size_t cost = ot.count + nonzeros(o->to_orthogonal[r]) + nonzeros(o->to_orthogonal[s]);
      for (int t = 0; t <= n; ++t)
        if (ot.grades & (1u << t)) cost += nonzeros(o->to_user[t]);
      if (cost < pk.terms.count) pk = PairKernel{true, ot};
    }
  return k;
}

// The terms of a pair kernel's coordinate i, on arrays A and B; empty where
// the kernel has none.
std::string coordinate_terms(const PairTerms& pt, int i, const std::string& A, const std::string& B) {
  auto it = pt.terms.find(i);
  return it == pt.terms.end() ? "" : replace_all(replace_all(it->second, "A[", A + "["), "B[", B + "[");
}

// The statements r_[i] += terms of a pair kernel for result grade t, on a_ and b_.
std::string kernel_lines(const Algebra& alg, const PairTerms& pt, int t, const std::string& indent) {
  std::vector<Blade> order = grade_major_order(alg);
  std::string body;
  for (size_t i = 0; i < order.size(); ++i) {
    std::string rhs = grade_of(order[i]) == t ? coordinate_terms(pt, int(i), "a_", "b_") : "";
    if (!rhs.empty()) body += indent + "r_[" + std::to_string(i) + "] += " + rhs + ";\n";
  }
  return body;
}

std::string grade_mask_text(unsigned grades) { return std::to_string(grades) + "u"; }

}  // namespace

// One product's kernels and its function p_(a, b, want_): the grades in want_
// of a p b. Single grade parts (the common case) take one case of a switch with
// the kernel straight-line into the result (in the user basis, its terms into
// locals whose bits decide the grade usage: reading the stored coordinates
// back cost 9-17% of a single-grade product); mixed grades go to p_mixed_
// (emit_product_mixed: here, where mixed_inline, else in the source), which
// accumulates kernel by kernel. Either way the grades that came out zero are
// dropped.
std::string emit_product(const Algebra& alg, const char* name, Product p) {
  int n = alg.dimension();
  auto k = product_kernels(alg, p);
  std::vector<Blade> order = grade_major_order(alg);
  std::ostringstream o;
  // The kernels: r_ += a_ p b_ for the grade parts (r, s), the result grades in want_.
  for (int r = 0; r <= n; ++r)
    for (int s = 0; s <= n; ++s) {
      const PairKernel& pk = k[r][s];
      if (!pk.terms.grades) continue;
      o << "kernel_inline_ void " << name << "_" << r << "_" << s
        << "_(const F* __restrict a_, const F* __restrict b_, F* __restrict r_, unsigned want_) {"
        << (pk.orthogonal ? "   // orthogonal basis" : "") << "\n";
      for (int t = 0; t <= n; ++t)
        if (pk.terms.grades & (1u << t))
          o << "  if ((want_ >> " << t << ") & 1u) {\n" << kernel_lines(alg, pk.terms, t, "    ") << "  }\n";
      o << "}\n";
      if (pk.orthogonal) continue;
      // The single-grade case's kernel (user basis): r_ = a_ p b_, each
      // coordinate computed into a local and stored; returns the grades whose
      // locals are not all +-0 (nothing read back from r_). A function of its
      // own, so that unoptimized builds keep one case's locals on the stack.
      o << "kernel_inline_ unsigned " << name << "_" << r << "_" << s
        << "_set_(const F* __restrict a_, const F* __restrict b_, F* __restrict r_, unsigned want_) {\n"
           "  unsigned gu_ = 0u;\n";
      for (int t = 0; t <= n; ++t) {
        if (!(pk.terms.grades & (1u << t))) continue;
        const GradeRange gr = grade_range(alg, t);
        o << "  if ((want_ >> " << t << ") & 1u) {\n";
        for (int i = gr.begin; i < gr.end; ++i)
          o << "    " << stored_local("r_", i, coordinate_terms(pk.terms, i, "a_", "b_")) << "\n";
        o << "    if (nonzero_values_(" << locals_of(gr) << ")) gu_ |= " << (1u << t) << "u;\n  }\n";
      }
      o << "  return gu_;\n}\n";
    }
  if (mixed_inline(alg))
    o << emit_product_mixed(alg, name, p, "entry_inline_ ");
  else
    o << "mv " << name << "_mixed_(const mv& a, const mv& b, unsigned want_);   // more than one grade part\n";
  o << "// The grades in wanted_ (Want_) or all grades of a " << name
    << " b.\n"
       "template <bool Want_> entry_inline_ mv "
    << name
    << "_(const mv& a, const mv& b, unsigned wanted_) {\n"
       "  const unsigned want_ = Want_ ? wanted_ : ~0u;\n"
       "  mv r_;\n"
       "  const unsigned ga_ = a.gu, gb_ = b.gu;\n"
       "  if (!ga_ || !gb_) return r_;\n"
       "  if ((ga_ & (ga_ - 1)) || (gb_ & (gb_ - 1))) {   // (r_ returned everywhere: no copy of the result)\n"
       "    r_ = "
    << name
    << "_mixed_(a, b, want_);\n"
       "    return r_;\n"
       "  }\n"
       "  {   // one grade part each\n"
       "    switch (lowest_grade_(ga_) * "
    << n + 1 << " + lowest_grade_(gb_)) {\n";
  for (int r = 0; r <= n; ++r)
    for (int s = 0; s <= n; ++s) {
      const PairKernel& pk = k[r][s];
      if (!pk.terms.grades) continue;
      o << "      case " << r * (n + 1) + s << ": {\n";
      if (!pk.orthogonal) {
        o << "        r_.gu = " << name << "_" << r << "_" << s
          << "_set_(a.c, b.c, r_.c, want_);\n        return r_;\n      }\n";
        continue;
      }
      // In the orthogonal basis: the parts converted in, the kernel, the result
      // converted out and its grades tested.
      o << "        F xa_[" << alg.size() << "], xb_[" << alg.size() << "], o_[" << alg.size() << "];\n"
        << "        to_orthogonal_" << r << "(a.c + " << grade_start_of(alg, r) << ", xa_ + " << grade_start_of(alg, r)
        << ");\n"
        << "        to_orthogonal_" << s << "(b.c + " << grade_start_of(alg, s) << ", xb_ + " << grade_start_of(alg, s)
        << ");\n";
      // The result starts at -0 where a term comes (-0 + x is x exactly, so the
      // compiler folds the first addition away), at 0 elsewhere.
      for (int t = 0; t <= n; ++t) {
        if (!(pk.terms.grades & (1u << t))) continue;
        o << "        if ((want_ >> " << t << ") & 1u) {";
        for (size_t i = 0; i < order.size(); ++i)
          if (grade_of(order[i]) == t)
            o << " o_[" << i << "] = " << (pk.terms.terms.count(int(i)) ? "-F(0)" : "F(0)") << ";";
        o << " }\n";
      }
      o << "        " << name << "_" << r << "_" << s << "_(xa_, xb_, o_, want_);\n";
      for (int t = 0; t <= n; ++t)
        if (pk.terms.grades & (1u << t))
          o << "        if ((want_ >> " << t << ") & 1u) to_user_" << t << "(o_ + " << grade_start_of(alg, t)
            << ", r_.c + " << grade_start_of(alg, t) << ");\n";
      o << "        r_.gu = 0u";
      for (int t = 0; t <= n; ++t)
        if (pk.terms.grades & (1u << t))
          o << " | (((want_ >> " << t << ") & 1u) && nonzero_range_(r_.c, " << grade_start_of(alg, t) << ", "
            << grade_start_of(alg, t) + int(alg.blades_of_grade(t).size()) << ") ? " << (1u << t) << "u : 0u)";
      o << ";\n        return r_;\n      }\n";
    }
  o << "      default: return r_;\n    }\n  }\n}\n";
  o << "entry_inline_ mv " << name << "(const mv& a, const mv& b) { return " << name << "_<false>(a, b, ~0u); }\n\n";
  return o.str();
}

// The mixed-grade path of a product (see emit_product): its result grades per
// pair of grade parts, and p_mixed_(a, b, want_).
std::string emit_product_mixed(const Algebra& alg, const char* name, Product p, const char* linkage) {
  int n = alg.dimension();
  auto k = product_kernels(alg, p);
  bool any_orthogonal = false;
  for (int r = 0; r <= n; ++r)
    for (int s = 0; s <= n; ++s) any_orthogonal |= k[r][s].orthogonal;
  std::ostringstream o;
  std::string user_table, orthogonal_table;
  for (int r = 0; r <= n; ++r) {
    user_table += "{";
    orthogonal_table += "{";
    for (int s = 0; s <= n; ++s) {
      user_table += grade_mask_text(k[r][s].orthogonal ? 0 : k[r][s].terms.grades) + (s < n ? ", " : "");
      orthogonal_table += grade_mask_text(k[r][s].orthogonal ? k[r][s].terms.grades : 0) + (s < n ? ", " : "");
    }
    user_table += r < n ? "}, " : "}";
    orthogonal_table += r < n ? "}, " : "}";
  }
  o << "// " << name << ": the result grades of each pair of grade parts (user basis";
  o << (any_orthogonal ? "; orthogonal basis" : "") << ").\n";
  o << "constexpr unsigned " << name << "_user_grades_[" << n + 1 << "][" << n + 1 << "] = {" << user_table << "};\n";
  if (any_orthogonal)
    o << "constexpr unsigned " << name << "_orthogonal_grades_[" << n + 1 << "][" << n + 1 << "] = {"
      << orthogonal_table << "};\n";
  o << linkage << "mv " << name
    << "_mixed_(const mv& a, const mv& b, unsigned want_) {\n"
       "  mv r_;\n"
       "  const unsigned ga_ = a.gu, gb_ = b.gu;\n";
  o << "  unsigned touched_ = 0" << (any_orthogonal ? ", touched_o_ = 0" : "")
    << ";\n"
       "  for (unsigned x_ = ga_; x_; x_ &= x_ - 1)\n"
       "    for (unsigned y_ = gb_; y_; y_ &= y_ - 1) {\n"
       "      touched_ |= "
    << name << "_user_grades_[lowest_grade_(x_)][lowest_grade_(y_)];\n";
  if (any_orthogonal)
    o << "      touched_o_ |= " << name << "_orthogonal_grades_[lowest_grade_(x_)][lowest_grade_(y_)];\n";
  o << "    }\n  touched_ &= want_;\n";
  if (any_orthogonal)
    o << "  touched_o_ &= want_;\n"
         "  F xa_["
      << alg.size() << "], xb_[" << alg.size() << "], o_[" << alg.size()
      << "];\n"
         "  if (touched_o_) {\n"
         "    to_orthogonal_parts_(a, xa_);\n    to_orthogonal_parts_(b, xb_);\n"
         "    zero_grades_(o_, touched_o_);\n  }\n"
         "  zero_grades_(r_.c, touched_ | touched_o_);\n";
  else
    o << "  zero_grades_(r_.c, touched_);\n";
  o << "  for (unsigned x_ = ga_; x_; x_ &= x_ - 1)\n"
       "    for (unsigned y_ = gb_; y_; y_ &= y_ - 1) {\n"
       "      switch (lowest_grade_(x_) * "
    << n + 1 << " + lowest_grade_(y_)) {\n";
  for (int r = 0; r <= n; ++r)
    for (int s = 0; s <= n; ++s) {
      const PairKernel& pk = k[r][s];
      if (!pk.terms.grades) continue;
      o << "        case " << r * (n + 1) + s << ": " << name << "_" << r << "_" << s << "_("
        << (pk.orthogonal ? "xa_, xb_, o_" : "a.c, b.c, r_.c") << ", want_); break;\n";
    }
  o << "        default: break;\n      }\n    }\n";
  if (any_orthogonal)
    o << "  for (unsigned x_ = touched_o_; x_; x_ &= x_ - 1) {\n"
         "    const int t_ = lowest_grade_(x_);\n"
         "    F u_["
      << alg.size()
      << "];\n"
         "    to_user[t_](o_ + grade_start[t_], u_);\n"
         "    for (int i_ = 0; i_ < grade_size[t_]; ++i_) r_.c[grade_start[t_] + i_] += u_[i_];\n"
         "  }\n"
         "  r_.gu = nonzero_grades_(r_.c, touched_ | touched_o_);\n";
  else
    o << "  r_.gu = nonzero_grades_(r_.c, touched_);\n";
  o << "  return r_;\n}\n\n";
  return o.str();
}

// sp(a, b) and norm2(a) = <a ~a>_0: the sum over the common grades of the
// scalar kernels, straight into an F. <A_r B_s>_0 is zero unless r = s.
std::string emit_scalar_products(const Algebra& alg) {
  int n = alg.dimension();
  auto k = product_kernels(alg, Product::scalar);
  for (int r = 0; r <= n; ++r)
    for (int s = 0; s <= n; ++s)
      if (r != s && k[r][s].terms.count) throw std::logic_error("a scalar product of different grades");
  std::ostringstream o;
  auto body = [&](bool norm) {
    std::string text = "  F s_ = F(0);\n  const unsigned x_ = " + std::string(norm ? "a.gu" : "a.gu & b.gu") + ";\n";
    for (int g = 0; g <= n; ++g) {
      const PairKernel& pk = k[g][g];
      auto it = pk.terms.terms.find(0);
      if (it == pk.terms.terms.end()) continue;
      std::string sign = norm && reverse_sign(g) < 0 ? "-" : "";
      std::string start = std::to_string(grade_start_of(alg, g));
      text += "  if ((x_ >> " + std::to_string(g) + ") & 1u) {\n";
      std::string A = "a.c", B = norm ? "a.c" : "b.c";
      if (pk.orthogonal) {
        text += "    F xa_[" + std::to_string(alg.size()) + "], xb_[" + std::to_string(alg.size()) + "];\n";
        text += "    to_orthogonal_" + std::to_string(g) + "(a.c + " + start + ", xa_ + " + start + ");\n";
        text += "    to_orthogonal_" + std::to_string(g) + "(" + B + " + " + start + ", xb_ + " + start + ");\n";
        A = "xa_";
        B = "xb_";
      }
      text += "    s_ " + std::string(sign.empty() ? "+=" : "-=") + " " +
              replace_all(replace_all(it->second, "A[", A + "["), "B[", B + "[") + ";\n  }\n";
    }
    return text + "  return s_;\n";
  };
  o << "entry_inline_ F sp(const mv& a, const mv& b) {\n" << body(false) << "}\n";
  o << "entry_inline_ F norm2(const mv& a) {\n" << body(true) << "}\n";
  return o.str();
}

// apply_versor and apply_unit_versor, V X W on the grades of X with W = ~V /
// <V ~V>_0 or ~V. Where V and X are one grade part each (r and s) and every
// kernel on the way is in the user basis, the sandwich kernel sandwich_r_s_:
// V X into locals, then (V X) W accumulated kernel by kernel into grade s,
// with no intermediate multivector, dispatch or grade test between the two
// products. Elsewhere, the two generic products.
std::string emit_versor_applications(const Algebra& alg, const char* linkage) {
  int n = alg.dimension();
  auto k = product_kernels(alg, Product::geometric);
  std::ostringstream o, cases;
  o << kernel_inline_definition;
  for (int r = 0; r <= n; ++r)
    for (int s = 0; s <= n; ++s) {
      const PairKernel& first = k[r][s];
      if (!first.terms.grades || first.orthogonal) continue;
      // the second product's kernels (t, r) that reach grade s
      std::vector<int> second;
      bool user_basis = true;
      for (int t = 0; t <= n; ++t)
        if ((first.terms.grades >> t) & 1u && (k[t][r].terms.grades >> s) & 1u) {
          second.push_back(t);
          user_basis &= !k[t][r].orthogonal;
        }
      if (!user_basis) continue;
      if (second.empty()) {  // no term reaches grade s (a degenerate metric): zero
        cases << "      case " << r * (n + 1) + s << ": return r_;\n";
        continue;
      }
      std::string rs = std::to_string(r) + "_" + std::to_string(s);
      GradeRange gv = grade_range(alg, r), gx = grade_range(alg, s);
      o << "kernel_inline_ unsigned sandwich_" << rs
        << "_(const F* __restrict v_, const F* __restrict x_, F k_, F* __restrict r_) {\n"
           "  F t_["
        << alg.size() << "], w_[" << alg.size()
        << "];\n"
           "  const unsigned gt_ = gp_"
        << rs << "_set_(v_, x_, t_, ~0u);   // V X\n";
      for (int i = gv.begin; i < gv.end; ++i) o << "  w_[" << i << "] = v_[" << i << "] * k_;\n";
      // -0 + x is x exactly: a single contribution is stored as computed
      for (int i = gx.begin; i < gx.end; ++i) o << "  r_[" << i << "] = -F(0);\n";
      for (int t : second)
        o << "  if (gt_ & " << (1u << t) << "u) gp_" << t << "_" << r << "_(t_, w_, r_, " << (1u << s) << "u);\n";
      o << "  return nonzero_grades_(r_, " << (1u << s) << "u);\n}\n";
      cases << "      case " << r * (n + 1) + s << ": r_.gu = sandwich_" << rs << "_(v.c, x.c, F(" << reverse_sign(r)
            << ")#, r_.c); return r_;\n";
    }
  o << "#undef kernel_inline_\n";
  // W_r = k V_r: k the sign of the reverse on grade r, over <V ~V>_0 for apply_versor
  auto function = [&](const std::string& name, bool inverse, const std::string& general) {
    o << linkage << "mv " << name
      << "(const mv& v, const mv& x) {\n"
         "  const unsigned gv_ = v.gu, gx_ = x.gu;\n"
         "  if (gv_ && gx_ && !(gv_ & (gv_ - 1)) && !(gx_ & (gx_ - 1))) {   // one grade part each\n"
         "    mv r_;\n"
      << (inverse ? "    const F inverse_norm2_ = F(1) / norm2(v);\n"
                    "    if (inverse_norm2_ == F(0)) return r_;   // as scale(~V, 0)\n"
                  : "")
      << "    switch (lowest_grade_(gv_) * " << n + 1 << " + lowest_grade_(gx_)) {\n"
      << replace_all(cases.str(), "#", inverse ? " * inverse_norm2_" : "")
      << "      default: break;\n    }\n  }\n"
         "  return "
      << general << ";\n}\n";
  };
  o << "// Only the grades of x are computed in the second product.\n";
  function("apply_versor", true, "gp_<true>(gp(v, x), versor_inverse(v), x.gu)");
  function("apply_unit_versor", false, "gp_<true>(gp(v, x), reverse(v), x.gu)");
  return o.str();
}

}  // namespace gaigen
