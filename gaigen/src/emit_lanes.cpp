// Lane emission (lanes.hpp): columns of terms, gathered by shuffles.
#include <algorithm>
#include <functional>
#include <map>
#include <numeric>
#include <set>

#include "emit.hpp"
#include "lanes.hpp"

namespace gaigen {

namespace {

constexpr int any = -1;  // a lane whose value is not used
// Above this many combinations of one term per lane, a column is searched
// greedily (lane by lane) rather than exhaustively.
constexpr long exhaustive_limit = 20000;

// Which variable each lane of a vector holds (any: not used).
using Pattern = std::vector<int>;

// One term per lane (or none), all of one degree: the lanes' factor patterns
// (factor k of each lane's monomial) and coefficients.
struct Column {
  std::vector<Pattern> factors;
  std::vector<std::optional<Rational>> coefficients;
};

// A lane vector the code holds: an argument's fields, loaded on first use, or
// a run of laned locals.
struct Vector {
  std::string name;
  Pattern vars;
  std::string load;   // the line that loads it, if not yet emitted; empty once emitted or for locals
  int load_cost = 1;  // its instructions: one load, or one per field read by name
};

// The scalar code's instructions for these polynomials: a multiplication per
// factor beyond the first and per coefficient other than +-1, an addition per
// term beyond a field's first.
int scalar_cost(const std::vector<Terms>& fields) {
  int cost = 0;
  for (const Terms& t : fields) {
    for (const auto& [m, c] : t)
      cost += int(m.size() > 1 ? m.size() - 1 : 0) + (c == Rational(1) || c == Rational(-1) || m.empty() ? 0 : 1) + 1;
    cost -= t.empty() ? 0 : 1;
  }
  return cost;
}

class Laner {
 public:
  Laner(const ExpandedFunction& f, int lanes) : f_(&f), n_(lanes) {}

  // An argument's non-constant fields, n_ at a time, as vectors to load.
  void add_argument(const std::string& prefix, const TypeSpec& type) {
    std::vector<int> ids;
    for (const Slot& s : type.slots) {
      if (s.constant) continue;
      ids.push_back(find_var(prefix + "." + s.identifier));
    }
    for (size_t start = 0; start < ids.size(); start += size_t(n_)) {
      const size_t count = std::min(ids.size() - start, size_t(n_));
      Vector v{"lv_" + prefix.substr(0, 1) + std::to_string(start / size_t(n_)) + "_", Pattern(size_t(n_), any), ""};
      for (size_t l = 0; l < count; ++l) v.vars[l] = ids[start + l];
      // Four fields by one memcpy, two by a half vector widened with zeros
      // (a memcpy into part of a zeroed vector goes through the stack, and
      // its load waits on two stores), one or three by name.
      const std::string from =
          "reinterpret_cast<const char*>(&" + prefix + ") + " + std::to_string(start) + " * sizeof(F)";
      if (count == size_t(n_)) {
        v.load = "lanes_f_ " + v.name + "; std::memcpy(&" + v.name + ", " + from + ", sizeof " + v.name + ");";
      } else if (count == 2) {
        v.load = "lanes_h_ " + v.name + "h; std::memcpy(&" + v.name + "h, " + from + ", sizeof " + v.name +
                 "h); const lanes_f_ " + v.name + " = __builtin_shufflevector(" + v.name +
                 "h, lanes_h_{}, 0, 1, 2, 3);";
      } else {
        v.load_cost = int(count);
        v.load = "const lanes_f_ " + v.name + "{";
        for (size_t l = 0; l < size_t(n_); ++l)
          v.load += (l ? ", " : "") + (l < count ? f_->vars.name(v.vars[l]) : std::string("F(0)"));
        v.load += "};";
      }
      add_vector(std::move(v));
    }
  }

  // The polynomials of `fields` into vectors named name0, name1, ... (n_
  // fields each); returns the vectors' names. Adds its instructions to cost().
  std::vector<std::string> block(const std::vector<Terms>& fields, const std::string& name) {
    std::vector<std::string> names;
    for (size_t start = 0; start < fields.size(); start += size_t(n_)) {
      std::vector<Terms> group(fields.begin() + long(start),
                               fields.begin() + long(std::min(fields.size(), start + size_t(n_))));
      names.push_back(name + std::to_string(start / size_t(n_)) + "_");
      emit_group(group, names.back());
    }
    return names;
  }

  // Registers a block's vectors as holding these locals, lane by lane.
  void hold_locals(const std::vector<std::string>& names, const std::vector<int>& locals) {
    for (size_t g = 0; g < names.size(); ++g) {
      Vector v{names[g], Pattern(size_t(n_), any), ""};
      for (size_t l = 0; l < size_t(n_) && g * size_t(n_) + l < locals.size(); ++l)
        v.vars[l] = locals[g * size_t(n_) + l];
      add_vector(std::move(v));
    }
  }

  // A scalar statement, after the scalar copies of the laned locals it reads.
  void scalar_statement(const Statement& s) {
    for (int id : reads(s)) extract(id);
    for (const Poly& p : s.values) cost_ += scalar_cost({Terms(p.begin(), p.end())});
    for (const std::string& line : statement_lines(s, f_->vars)) lines_.push_back(line);
  }
  void extract(int id) {
    auto it = where_.find(id);
    if (it == where_.end() || !vectors_[size_t(it->second.first)].load.empty() || extracted_.count(id)) return;
    if (f_->vars.name(id).find('.') != std::string::npos) return;  // an argument's field: read by name
    extracted_.insert(id);
    ++cost_;
    lines_.push_back("const F " + f_->vars.name(id) + " = " + vectors_[size_t(it->second.first)].name + "[" +
                     std::to_string(it->second.second) + "];");
  }

  void line(std::string s) { lines_.push_back(std::move(s)); }
  // The result vectors into r_ (declared by the caller), one store each.
  void store(const std::vector<std::string>& names, size_t fields) {
    for (size_t g = 0; g < names.size(); ++g) {
      const size_t count = std::min(fields - g * size_t(n_), size_t(n_));
      lines_.push_back("std::memcpy(reinterpret_cast<char*>(&r_) + " + std::to_string(g * size_t(n_)) +
                       " * sizeof(F), &" + names[g] + ", " + std::to_string(count) + " * sizeof(F));");
      ++cost_;
    }
  }
  const std::vector<std::string>& lines() const { return lines_; }
  int cost() const { return cost_; }

 private:
  int find_var(const std::string& name) const {
    for (int id = 0;; ++id)
      if (f_->vars.name(id) == name) return id;
  }
  void add_vector(Vector v) {
    for (size_t l = 0; l < v.vars.size(); ++l)
      if (v.vars[l] != any) where_[v.vars[l]] = {int(vectors_.size()), int(l)};
    vectors_.push_back(std::move(v));
  }
  const Vector* vector_of(int id) const {
    auto it = where_.find(id);
    return it == where_.end() ? nullptr : &vectors_[size_t(it->second.first)];
  }
  int lane_of(int id) const { return where_.at(id).second; }
  std::string use(const Vector* v) {
    Vector& w = vectors_[size_t(v - vectors_.data())];
    if (!w.load.empty()) {
      lines_.push_back(w.load);
      w.load.clear();
      cost_ += w.load_cost;
    }
    return w.name;
  }

  static bool covers(const Pattern& have, const Pattern& want) {
    for (size_t l = 0; l < want.size(); ++l)
      if (want[l] != any && have[l] != want[l]) return false;
    return true;
  }
  // The vector that holds `p` lane for lane, if any.
  const Vector* identity(const Pattern& p) const {
    for (const Vector& v : vectors_)
      if (covers(v.vars, p)) return &v;
    return nullptr;
  }

  // Instructions to form pattern p, given the gathers already made (and
  // `also`, those of the column being costed).
  int gather_cost(const Pattern& p, const std::vector<Pattern>& also) const {
    if (identity(p)) return 0;
    for (const auto& [have, name] : gathers_)
      if (covers(have, p)) return 0;
    for (const Pattern& have : also)
      if (covers(have, p)) return 0;
    std::vector<const Vector*> sources;
    std::set<int> scalars;
    std::vector<int> source_of(p.size(), -1);
    for (size_t l = 0; l < p.size(); ++l) {
      if (p[l] == any) continue;
      const Vector* v = vector_of(p[l]);
      if (!v) {
        scalars.insert(p[l]);
        continue;
      }
      auto it = std::find(sources.begin(), sources.end(), v);
      source_of[l] = int(it - sources.begin());
      if (it == sources.end()) sources.push_back(v);
    }
    if (sources.empty() && scalars.size() == 1) return 2;  // a broadcast: a load and a shuffle
    if (!scalars.empty() || sources.size() > 2) return 2 * int(sources.size() + scalars.size());
    if (sources.size() == 1) return 1;  // pshufd
    // Two vectors in one shufps (lanes 0 and 1 from the first, 2 and 3 from
    // the second) and the copy its two-operand form needs; any other
    // two-vector pattern takes GCC two or three shuffles and copies.
    const bool halves = source_of[0] != 1 && source_of[1] != 1 && source_of[2] != 0 && source_of[3] != 0;
    return halves ? 2 : 4;
  }

  // The name of a vector holding pattern p, emitting its gather if needed.
  std::string gather(const Pattern& p) {
    if (const Vector* v = identity(p)) return use(v);
    for (const auto& [have, name] : gathers_)
      if (covers(have, p)) return name;
    std::vector<const Vector*> sources;
    bool scalar = false;
    for (int id : p) {
      if (id == any) continue;
      const Vector* v = vector_of(id);
      if (!v) scalar = true;
      if (v && std::find(sources.begin(), sources.end(), v) == sources.end()) sources.push_back(v);
    }
    std::string value;
    if (!scalar && sources.size() <= 2) {
      const std::string first = use(sources[0]), second = sources.size() > 1 ? use(sources[1]) : first;
      value = "__builtin_shufflevector(" + first + ", " + second;
      for (int id : p)
        value += ", " + std::to_string(id == any ? -1 : lane_of(id) + (vector_of(id) == sources[0] ? 0 : n_));
      value += ")";
    } else {
      value = "lanes_f_{";
      for (size_t l = 0; l < p.size(); ++l) {
        std::string x = "F(0)";
        if (p[l] != any) {
          const Vector* v = vector_of(p[l]);
          x = v ? use(v) + "[" + std::to_string(lane_of(p[l])) + "]" : f_->vars.name(p[l]);
        }
        value += (l ? ", " : "") + x;
      }
      value += "}";
    }
    cost_ += gather_cost(p, {});
    const std::string name = "lg" + std::to_string(gathers_.size()) + "_";
    lines_.push_back("const lanes_f_ " + name + " = " + value + ";");
    gathers_.emplace_back(p, name);
    return name;
  }

  // A column's coefficients: all +-1, some positive, some negative, a lane
  // among the first `stored` without a term.
  struct Signs {
    bool unit = true, plus = false, minus = false, absent = false;
  };
  static Signs signs(const Column& c, size_t stored) {
    Signs g;
    for (size_t l = 0; l < c.coefficients.size(); ++l) {
      const auto& k = c.coefficients[l];
      if (!k) {
        g.absent |= l < stored;
        continue;
      }
      g.unit &= *k == Rational(1) || *k == Rational(-1);
      (*k < Rational(0) ? g.minus : g.plus) = true;
    }
    return g;
  }

  // Instructions of a column: its gathers, multiplications, the sign or
  // coefficient, the mask of lanes without a term (among `stored`), the add.
  int column_cost(const Column& c, size_t stored) const {
    int cost = int(c.factors.size()) - 1 + 1;
    std::vector<Pattern> also;
    for (const Pattern& p : c.factors) {
      cost += gather_cost(p, also);
      also.push_back(p);
    }
    const Signs g = signs(c, stored);
    return cost + (!g.unit || (g.plus && g.minus) ? 1 : 0) + (g.absent ? 1 : 0);
  }

  // One lane's ways to take part in a column of degree d: each remaining
  // term of that degree, each distinct order of its factors.
  struct Option {
    size_t term;
    Monomial factors;
  };
  // Where a variable comes from: an argument's or a run's vectors (their
  // name without the index), or itself, a scalar.
  std::string origin(int id) const {
    const Vector* v = vector_of(id);
    return v ? v->name.substr(0, v->name.find_last_of("0123456789", v->name.size() - 2)) : f_->vars.name(id);
  }
  // The orders of its factors that keep each origin in its place: a * b has
  // one (a's factor first), a * a' two.
  std::vector<Option> options(const Terms& remaining, size_t degree) const {
    std::vector<Option> out;
    for (size_t t = 0; t < remaining.size(); ++t) {
      Monomial m = remaining[t].first;
      if (m.size() != degree) continue;
      auto by_origin = [&](int x, int y) { return std::make_pair(origin(x), x) < std::make_pair(origin(y), y); };
      std::sort(m.begin(), m.end(), by_origin);
      if (degree > 3) {
        out.push_back({t, m});
        continue;
      }
      std::vector<std::string> origins;
      for (int id : m) origins.push_back(origin(id));
      Monomial p = m;
      std::sort(p.begin(), p.end());
      do {
        bool kept = true;
        for (size_t k = 0; k < p.size() && kept; ++k) kept = origin(p[k]) == origins[k];
        if (kept) out.push_back({t, p});
      } while (std::next_permutation(p.begin(), p.end()));
    }
    return out;
  }
  Column make_column(const std::vector<Terms>& remaining, const std::vector<const Option*>& choice,
                     size_t degree) const {
    Column c{std::vector<Pattern>(degree, Pattern(size_t(n_), any)), std::vector<std::optional<Rational>>(size_t(n_))};
    for (size_t l = 0; l < choice.size(); ++l) {
      if (!choice[l]) continue;
      for (size_t k = 0; k < degree; ++k) c.factors[k][l] = choice[l]->factors[k];
      c.coefficients[l] = remaining[l][choice[l]->term].second;
    }
    return c;
  }

  // The next column of a group: the one of least cost per term it takes
  // (ties: more terms), exhaustively or, beyond exhaustive_limit, lane by lane.
  std::vector<const Option*> best_column(const std::vector<Terms>& remaining, size_t degree,
                                         const std::vector<std::vector<Option>>& opts, double& best_score) const {
    const size_t stored = remaining.size();
    std::vector<const Option*> best;
    best_score = 1e300;
    auto score = [&](const std::vector<const Option*>& choice) {
      int present = 0;
      for (const Option* o : choice) present += o ? 1 : 0;
      if (!present) return 1e300;
      return double(column_cost(make_column(remaining, choice, degree), stored)) / present - 1e-3 * present;
    };
    long combinations = 1;
    for (const auto& o : opts) combinations = std::min(combinations * long(o.size() + 1), exhaustive_limit + 1);
    std::vector<const Option*> choice(stored, nullptr);
    if (combinations <= exhaustive_limit) {
      std::function<void(size_t)> visit = [&](size_t l) {
        if (l == stored) {
          if (double s = score(choice); s < best_score) best_score = s, best = choice;
          return;
        }
        choice[l] = nullptr;
        visit(l + 1);
        for (const Option& o : opts[l]) {
          choice[l] = &o;
          visit(l + 1);
        }
        choice[l] = nullptr;
      };
      visit(0);
      return best;
    }
    // Greedy: each option of the lane with the most options first, then each
    // other lane's best addition in turn.
    size_t anchor = 0;
    for (size_t l = 1; l < stored; ++l)
      if (opts[l].size() > opts[anchor].size()) anchor = l;
    for (const Option& a : opts[anchor]) {
      std::fill(choice.begin(), choice.end(), nullptr);
      choice[anchor] = &a;
      for (size_t l = 0; l < stored; ++l) {
        if (l == anchor) continue;
        const Option* pick = nullptr;
        double pick_score = score(choice);
        for (const Option& o : opts[l]) {
          choice[l] = &o;
          if (double s = score(choice); s < pick_score) pick_score = s, pick = &o;
        }
        choice[l] = pick;
      }
      if (double s = score(choice); s < best_score) best_score = s, best = choice;
    }
    return best;
  }

  void emit_group(std::vector<Terms> remaining, const std::string& name) {
    const size_t stored = remaining.size();
    std::vector<std::optional<Rational>> constants(static_cast<size_t>(n_));
    for (size_t l = 0; l < stored; ++l)
      for (auto it = remaining[l].begin(); it != remaining[l].end();)
        if (it->first.empty()) {
          constants[l] = it->second;
          it = remaining[l].erase(it);
        } else {
          ++it;
        }
    bool first = true;
    for (;;) {
      std::set<size_t> degrees;
      for (const Terms& t : remaining)
        for (const auto& [m, c] : t) degrees.insert(m.size());
      if (degrees.empty()) break;
      std::vector<std::optional<Option>> best;
      size_t best_degree = 0;
      double best_score = 1e300;
      for (size_t d : degrees) {
        std::vector<std::vector<Option>> opts;
        for (const Terms& t : remaining) opts.push_back(options(t, d));
        double s;
        const std::vector<const Option*> choice = best_column(remaining, d, opts, s);
        if (s < best_score) {
          best_score = s, best_degree = d;
          best.assign(choice.size(), std::nullopt);
          for (size_t l = 0; l < choice.size(); ++l)
            if (choice[l]) best[l] = *choice[l];
        }
      }
      std::vector<const Option*> chosen;
      for (const auto& o : best) chosen.push_back(o ? &*o : nullptr);
      emit_column(make_column(remaining, chosen, best_degree), stored, name, first);
      first = false;
      for (size_t l = 0; l < stored; ++l)
        if (best[l]) remaining[l].erase(remaining[l].begin() + long(best[l]->term));
    }
    bool any_constant = false;
    for (const auto& c : constants) any_constant |= c.has_value();
    if (any_constant) {
      std::string v = "lanes_f_{";
      for (size_t l = 0; l < size_t(n_); ++l) v += std::string(l ? ", " : "") + coefficient(constants[l]);
      v += "}";
      lines_.push_back(first ? "lanes_f_ " + name + " = " + v + ";" : name + " += " + v + ";");
      ++cost_;
      first = false;
    }
    if (first) lines_.push_back("lanes_f_ " + name + "{};");
  }

  static std::string coefficient(const std::optional<Rational>& k) {
    if (!k) return "F(0)";
    return "F(" + (k->den() == 1 ? k->to_cpp() : k->to_cpp_float()) + ")";
  }

  void emit_column(const Column& c, size_t stored, const std::string& name, bool first) {
    cost_ += column_cost(c, stored);
    std::string product;
    std::vector<std::string> factors;
    for (const Pattern& p : c.factors) factors.push_back(gather(p));
    for (size_t k = 0; k < factors.size(); ++k) product += (k ? " * " : "") + factors[k];
    const auto [unit, plus, minus, absent] = signs(c, stored);
    bool subtract = false;
    if (!unit) {
      std::string v = "lanes_f_{";
      for (size_t l = 0; l < c.coefficients.size(); ++l)
        v += std::string(l ? ", " : "") + coefficient(c.coefficients[l] ? c.coefficients[l] : Rational(1));
      product += " * " + v + "}";
    } else if (plus && minus) {
      std::string m = "lanes_u_{";
      for (size_t l = 0; l < c.coefficients.size(); ++l)
        m += std::string(l ? ", " : "") + (c.coefficients[l] && *c.coefficients[l] < Rational(0) ? "lane_sign_" : "0");
      product = "(lanes_f_)((lanes_u_)(" + product + ") ^ " + m + "})";
    } else {
      subtract = minus;
    }
    if (absent) {
      std::string m = "lanes_u_{";
      for (size_t l = 0; l < c.coefficients.size(); ++l)
        m += std::string(l ? ", " : "") + (c.coefficients[l] || l >= stored ? "lane_ones_" : "0");
      product = "(lanes_f_)((lanes_u_)(" + product + ") & " + m + "})";
    }
    if (first)
      lines_.push_back("lanes_f_ " + name + " = " + (subtract ? "-(" + product + ")" : product) + ";");
    else
      lines_.push_back(name + (subtract ? " -= " : " += ") + product + ";");
  }

  const ExpandedFunction* f_;
  int n_;
  std::vector<Vector> vectors_;
  std::map<int, std::pair<int, int>> where_;  // variable -> (vector, lane)
  std::vector<std::pair<Pattern, std::string>> gathers_;
  std::set<int> extracted_;
  std::vector<std::string> lines_;
  int cost_ = 0;
};

}  // namespace

std::string lane_types(int lanes) {
  const std::string bytes = std::to_string(lanes) + " * sizeof(F)";
  return "// Lane vectors (gaigen's lanes " + std::to_string(lanes) +
         "): the specialized functions compute their result fields\n"
         "// " +
         std::to_string(lanes) +
         " at a time in GCC/Clang vector extensions; the bits of F, for sign and zero masks.\n"
         "using lane_bits_ = std::conditional_t<sizeof(F) == 4, std::uint32_t, std::uint64_t>;\n"
         "using lanes_f_ = F __attribute__((vector_size(" +
         bytes +
         ")));\n"
         "using lanes_h_ = F __attribute__((vector_size(2 * sizeof(F))));   // half a lanes_f_\n"
         "using lanes_u_ = lane_bits_ __attribute__((vector_size(" +
         bytes +
         ")));\n"
         "inline constexpr lane_bits_ lane_sign_ = lane_bits_(1) << (8 * sizeof(F) - 1);\n"
         "inline constexpr lane_bits_ lane_ones_ = ~lane_bits_(0);\n"
         "static_assert(sizeof(lane_bits_) == sizeof(F));\n\n";
}

namespace {

// A run of definitions from statement `begin` to `end`: values, none reading
// another of the run.
struct Run {
  size_t end;
  std::vector<int> locals;
  std::vector<Terms> values;
};
Run run_at(const ExpandedFunction& f, size_t begin) {
  Run r{begin, {}, {}};
  std::set<int> defined;
  for (; r.end < f.body.size(); ++r.end) {
    const Statement& s = f.body[r.end];
    if (s.kind != Statement::Kind::define || s.op != Op::value) break;
    const std::vector<int> read = reads(s);
    if (std::any_of(read.begin(), read.end(), [&](int id) { return defined.count(id) > 0; })) break;
    defined.insert(s.local);
    r.locals.push_back(s.local);
    r.values.emplace_back(s.values[0].begin(), s.values[0].end());
  }
  return r;
}

// The scalar code's instructions over its arithmetic (scalar_cost): with SSE's
// two-operand forms it copies a register before most multiplications and
// loads each coordinate; bench_klein's scalar gp(motor, motor) ran 165
// instructions per call for an arithmetic of 88. At 1.5, bench_klein's
// projection, op(rc(x, p), p), kept rc scalar, whose result then reached the
// laned op through the stack (1.81 times klein's instructions; 1.49 both laned).
constexpr double scalar_overhead = 2.2;

// Evaluations of the order search of one run's locals (each plans the rest
// of the function once).
constexpr int order_search_limit = 300;

// The function's lane code from statement i on, into `laner`: each run of
// definitions laned (in the order of its locals that costs least, with
// `search`) or scalar, whichever makes the whole cheaper; the other
// statements scalar; then the result fields.
Laner plan(const ExpandedFunction& f, Laner laner, size_t i, bool search) {
  for (; i < f.body.size(); ++i) {
    Run run = run_at(f, i);
    if (run.locals.size() < 2) {
      laner.scalar_statement(f.body[i]);
      continue;
    }
    const std::string name = "lv_t" + std::to_string(i) + "_";
    auto laned = [&](const std::vector<size_t>& order) {
      Laner trial = laner;
      std::vector<Terms> values;
      std::vector<int> locals;
      for (size_t k : order) values.push_back(run.values[k]), locals.push_back(run.locals[k]);
      trial.hold_locals(trial.block(values, name), locals);
      return plan(f, std::move(trial), run.end, false);
    };
    Laner scalar = laner;
    for (size_t k = i; k < run.end; ++k) scalar.scalar_statement(f.body[k]);
    Laner best = plan(f, std::move(scalar), run.end, false);
    // The locals with the most terms first, then swaps of two while one pays.
    std::vector<size_t> order(run.locals.size());
    std::iota(order.begin(), order.end(), size_t(0));
    std::stable_sort(order.begin(), order.end(),
                     [&](size_t x, size_t y) { return run.values[x].size() > run.values[y].size(); });
    Laner current = laned(order);
    int evaluations = 0;
    for (bool better = search; better;) {
      better = false;
      for (size_t x = 0; x < order.size() && evaluations < order_search_limit; ++x)
        for (size_t y = x + 1; y < order.size() && evaluations < order_search_limit; ++y) {
          std::swap(order[x], order[y]);
          Laner trial = laned(order);
          ++evaluations;
          if (trial.cost() < current.cost()) {
            current = std::move(trial);
            better = true;
          } else {
            std::swap(order[x], order[y]);
          }
        }
    }
    return current.cost() < best.cost() ? current : best;
  }
  std::vector<std::string> names = laner.block(f.result_fields, "lr");
  if (f.result_factor) {
    for (const auto& [m, c] : *f.result_factor)
      for (int id : m) laner.extract(id);
    for (const std::string& n : names) laner.line(n + " *= " + to_cpp(*f.result_factor, f.vars) + ";");
  }
  laner.store(names, f.result_fields.size());
  return laner;
}

}  // namespace

std::optional<std::vector<std::string>> laned_body(const ExpandedFunction& f,
                                                   const std::vector<const TypeSpec*>& arguments,
                                                   const TypeSpec& result, int lanes) {
  if (f.result_type == "F" || f.result_op != Op::value || f.result_fields.empty()) return std::nullopt;
  Laner laner(f, lanes);
  const char* prefixes[] = {"a_", "b_"};
  for (size_t i = 0; i < arguments.size(); ++i) laner.add_argument(prefixes[i], *arguments[i]);
  const size_t fields = f.result_fields.size();
  laner.line("static_assert(sizeof(" + result.name + ") == " + std::to_string(fields) + " * sizeof(F));");
  laner.line(result.name + " r_;");
  Laner best = plan(f, std::move(laner), 0, true);
  int scalar = scalar_cost(f.result_fields);
  for (const Statement& s : f.body)
    for (const Poly& p : s.values) scalar += scalar_cost({Terms(p.begin(), p.end())});
  if (best.cost() >= scalar_overhead * scalar) return std::nullopt;
  return best.lines();
}

}  // namespace gaigen
