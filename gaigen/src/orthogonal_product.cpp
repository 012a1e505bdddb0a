#include "orthogonal_product.hpp"

#include "congruence.hpp"

namespace gaigen {

namespace {

size_t terms(const SymMV& x) {
  size_t k = 0;
  for (const auto& [blade, p] : x) k += p.size();
  return k;
}

int multiplications_of(const Poly& p) {
  int k = 0;
  for (const auto& [m, c] : p) k += int(m.size()) - 1 + (c == Rational(1) || c == Rational(-1) ? 0 : 1);
  return k;
}

// F name[values.size()] = {values...}, F to[size] and function(name, to): a
// grade's coordinates, changed to the other basis.
void change_basis(std::vector<Statement>& body, const std::string& function, const std::string& name,
                  std::vector<Poly> values, const std::string& to) {
  size_t size = values.size();
  body.push_back(Statement{Statement::Kind::array, -1, Op::value, name, 0, {}, std::move(values)});
  body.push_back(Statement{Statement::Kind::declare_array, -1, Op::value, to, size, {}, {}});
  body.push_back(Statement{Statement::Kind::change_basis, -1, Op::value, function, 0, {name, to}, {}});
}

struct Staged {
  std::vector<Statement> body;
  SymMV result;
  size_t terms = 0;  // of every expression, the changes of basis included
  int multiplications = 0;
};

// x's grade parts in the orthogonal basis, as variables name_o<g>[i]; grade 0
// is the same in both bases.
SymMV to_orthogonal(const Algebra& alg, const OrthogonalBasis& o, const SymMV& x, const std::string& name,
                    Variables& vars, Staged& out) {
  SymMV y;
  for (int g = 0; g <= alg.dimension(); ++g) {
    if (!(grade_mask(x) & (1u << g))) continue;
    if (g == 0) {
      y[0] = x.at(0);
      continue;
    }
    std::vector<Blade> blades = alg.blades_of_grade(g);
    std::vector<Poly> values;
    for (Blade b : blades) values.push_back(x.count(b) ? x.at(b) : Poly{});
    std::string user = name + "_u" + std::to_string(g), orthogonal = name + "_o" + std::to_string(g);
    change_basis(out.body, "to_orthogonal_" + std::to_string(g), user, std::move(values), orthogonal);
    out.terms += nonzeros(o.to_orthogonal[g]);
    for (size_t i = 0; i < blades.size(); ++i)
      y[blades[i]] = variable_poly(vars.add(orthogonal + "[" + std::to_string(i) + "]"));
  }
  return y;
}

// a p b of orthogonal-basis coordinates; a factor that 64-bit rationals cannot
// hold in one (see BladeTerm) is a literal variable of its own.
SymMV product_in(const OrthogonalBasis& o, Product p, const SymMV& a, const SymMV& b, Variables& vars) {
  SymMV out;
  std::map<std::string, int> literals;
  for (const auto& [ba, pa] : a)
    for (const auto& [bb, pb] : b) {
      auto t = orthogonal_blade_product(o, p, ba, bb);
      if (!t) continue;
      Poly term = pa * pb;
      for (size_t k = 1; k < t->factors.size(); ++k) {
        std::string literal = "F(" + t->factors[k].to_cpp() + ")";
        if (!literals.count(literal)) literals[literal] = vars.add(literal);
        term = term * variable_poly(literals[literal]);
      }
      add_to(out[t->blade], term, t->factors[0]);
    }
  for (auto it = out.begin(); it != out.end();) it = it->second.empty() ? out.erase(it) : std::next(it);
  return out;
}

Staged staged_product(const Algebra& alg, const OrthogonalBasis& o, Product p, const SymMV& a, const SymMV& b,
                      Variables& vars) {
  Staged out;
  SymMV a_o = to_orthogonal(alg, o, a, "a", vars, out);
  SymMV product_o = product_in(o, p, a_o, to_orthogonal(alg, o, b, "b", vars, out), vars);
  out.terms += terms(product_o);
  for (int g = 0; g <= alg.dimension(); ++g) {
    if (!(grade_mask(product_o) & (1u << g))) continue;
    if (g == 0) {
      out.result[0] = product_o.at(0);
      continue;
    }
    std::vector<Blade> blades = alg.blades_of_grade(g);
    std::vector<Poly> values;
    std::vector<bool> reached(blades.size(), false);  // user-basis blades the result can have
    for (size_t j = 0; j < blades.size(); ++j) {
      auto it = product_o.find(blades[j]);
      values.push_back(it == product_o.end() ? Poly{} : it->second);
      if (it == product_o.end()) continue;
      out.multiplications += multiplications_of(it->second);
      for (size_t i = 0; i < blades.size(); ++i) reached[i] = reached[i] || !o.to_user[g][i][j].is_zero();
    }
    std::string orthogonal = "r_o" + std::to_string(g), user = "r_u" + std::to_string(g);
    change_basis(out.body, "to_user_" + std::to_string(g), orthogonal, std::move(values), user);
    out.terms += nonzeros(o.to_user[g]);
    for (size_t i = 0; i < blades.size(); ++i)
      if (reached[i]) out.result[blades[i]] = variable_poly(vars.add(user + "[" + std::to_string(i) + "]"));
  }
  out.multiplications += int(out.terms - terms(product_o));  // the changes of basis, about one per nonzero
  return out;
}

// Whether the user-basis product has at most 'budget' terms, counted before
// collecting, and stopping as soon as it has more (a dense metric's
// high-grade blade products are what the orthogonal basis spares).
bool within(const Algebra& alg, Product p, const SymMV& a, const SymMV& b, size_t budget) {
  size_t count = 0;
  for (const auto& [ba, pa] : a)
    for (const auto& [bb, pb] : b) {
      count += alg.product(p, ba, bb).size() * pa.size() * pb.size();
      if (count > budget) return false;
    }
  return true;
}

}  // namespace

SymMV shortest_product(const Algebra& alg, Product p, const SymMV& a, const SymMV& b, Variables& vars,
                       std::vector<Statement>& body, int& multiplications) {
  const OrthogonalBasis* o = alg.orthogonal();
  if (!o || p == Product::outer) return product(alg, p, a, b);  // the outer product needs no metric
  Variables user_vars = vars;
  Staged staged = staged_product(alg, *o, p, a, b, vars);
  auto top_grade = [](const SymMV& x) {
    unsigned m = grade_mask(x);
    return m ? 31 - __builtin_clz(m) : 0;
  };
  // From the crossover's grade sum on the orthogonal basis is the shorter
  // (OrthogonalBasis::crossover); below it, count the user-basis terms.
  if (top_grade(a) + top_grade(b) < o->crossover && within(alg, p, a, b, staged.terms)) {
    vars = user_vars;
    return product(alg, p, a, b);
  }
  body.insert(body.end(), staged.body.begin(), staged.body.end());
  multiplications += staged.multiplications;
  return staged.result;
}

}  // namespace gaigen
