// The spec reader: one statement per line, '#' starts a comment.
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include "spec.hpp"

namespace gaigen {

const std::vector<FunctionInfo>& function_table() {
  static const std::vector<FunctionInfo> table = {
      {FunctionKind::gp, "gp", 2, "geometric product"},
      {FunctionKind::op, "op", 2, "outer product"},
      {FunctionKind::lc, "lc", 2, "left contraction (the paper's inner product)"},
      {FunctionKind::rc, "rc", 2, "right contraction"},
      {FunctionKind::sp, "sp", 2, "scalar product"},
      {FunctionKind::hip, "hip", 2, "Hestenes inner product"},
      {FunctionKind::add, "add", 2, "addition"},
      {FunctionKind::sub, "sub", 2, "subtraction"},
      {FunctionKind::neg, "neg", 1, "negation"},
      {FunctionKind::scale, "scale", 1, "multiplication by a scalar"},
      {FunctionKind::reverse, "reverse", 1, "reverse"},
      {FunctionKind::involution, "involution", 1, "grade involution"},
      {FunctionKind::conjugate, "conjugate", 1, "Clifford conjugate"},
      {FunctionKind::grade, "grade", 1, "grade selection"},
      {FunctionKind::dual, "dual", 1, "dual, X I^-1"},
      {FunctionKind::undual, "undual", 1, "undual, X I"},
      {FunctionKind::norm, "norm", 1, "norm, sqrt|<X ~X>_0|"},
      {FunctionKind::norm2, "norm2", 1, "squared norm, <X ~X>_0"},
      {FunctionKind::inverse, "inverse", 1, "inverse"},
      {FunctionKind::versor_inverse, "versor_inverse", 1, "versor inverse, ~X / <X ~X>_0"},
      {FunctionKind::apply_versor, "apply_versor", 2, "versor application, V X V^-1"},
      {FunctionKind::apply_unit_versor, "apply_unit_versor", 2, "unit versor application, V X ~V (= V X V^-1 when V ~V = 1)"},
      {FunctionKind::exp, "exp", 1, "exponential of a 2-blade"},
      {FunctionKind::apply_om, "apply_om", 1, "outermorphism application, f(X)"},
  };
  return table;
}

const FunctionInfo& info(FunctionKind k) {
  for (const auto& f : function_table())
    if (f.kind == k) return f;
  throw std::logic_error("unknown function kind");
}

namespace {

struct Token {
  enum Kind { identifier, number, symbol, end } kind;
  std::string text;
  int column;
};

std::vector<Token> tokenize(const std::string& line, const Location& at) {
  std::vector<Token> out;
  size_t i = 0;
  while (i < line.size()) {
    char c = line[i];
    if (c == '#') break;
    if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
    size_t start = i;
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      while (i < line.size() && (std::isalnum(static_cast<unsigned char>(line[i])) || line[i] == '_')) ++i;
      out.push_back({Token::identifier, line.substr(start, i - start), int(start) + 1});
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      while (i < line.size() && (std::isdigit(static_cast<unsigned char>(line[i])) || line[i] == '.' || line[i] == '/')) ++i;
      out.push_back({Token::number, line.substr(start, i - start), int(start) + 1});
    } else if (std::string("=.^+-,").find(c) != std::string::npos) {
      out.push_back({Token::symbol, std::string(1, c), int(start) + 1});
      ++i;
    } else {
      Location here = at;
      here.column = int(start) + 1;
      throw SpecError(here, std::string("syntax error: unexpected character '") + c + "'");
    }
  }
  out.push_back({Token::end, "", int(line.size()) + 1});
  return out;
}

class Parser {
public:
  explicit Parser(const std::string& file) { spec_.file = file; }

  void statement(const std::string& line, int line_number) {
    at_ = {spec_.file, line_number, 1};
    tokens_ = tokenize(line, at_);
    pos_ = 0;
    if (peek().kind == Token::end) return;
    Token keyword = expect_identifier("a keyword");
    const std::string& k = keyword.text;
    if (k == "algebra") algebra();
    else if (k == "basis") basis();
    else if (k == "metric") metric();
    else if (k == "float") floats();
    else if (k == "type") type();
    else if (k == "constant") constant();
    else if (k == "function") function();
    else fail(keyword, "unknown keyword '" + k + "'");
    if (peek().kind != Token::end) fail(peek(), "syntax error: unexpected '" + peek().text + "' at end of statement");
  }

  Spec finish(int last_line) {
    at_ = {spec_.file, last_line, 1};
    if (spec_.name.empty()) throw SpecError(at_, "the spec has no 'algebra NAME' statement");
    if (spec_.basis.empty()) throw SpecError(at_, "the spec has no 'basis' statement");
    if (spec_.float_types.empty()) spec_.float_types = {"double"};
    return std::move(spec_);
  }

private:
  [[noreturn]] void fail(const Token& t, const std::string& what) {
    Location here = at_;
    here.column = t.column;
    throw SpecError(here, what);
  }
  Location location(const Token& t) const { Location l = at_; l.column = t.column; return l; }
  const Token& peek() const { return tokens_[pos_]; }
  Token next() { return tokens_[pos_ == tokens_.size() - 1 ? pos_ : pos_++]; }
  bool accept(const std::string& symbol) {
    if (peek().kind == Token::symbol && peek().text == symbol) { ++pos_; return true; }
    return false;
  }
  void expect(const std::string& symbol) {
    if (!accept(symbol)) fail(peek(), "syntax error: expected '" + symbol + "'" + found());
  }
  std::string found() const {
    return peek().kind == Token::end ? " at end of line" : " but found '" + peek().text + "'";
  }
  Token expect_identifier(const std::string& what) {
    if (peek().kind != Token::identifier) fail(peek(), "syntax error: expected " + what + found());
    return next();
  }
  void need_basis(const Token& t) {
    if (spec_.basis.empty()) fail(t, "the basis must be declared before this statement");
  }

  Rational number() {
    bool negative = accept("-");
    if (peek().kind != Token::number) fail(peek(), "syntax error: expected a number" + found());
    Token t = next();
    Rational value = parse_number(t);
    return negative ? -value : value;
  }
  Rational parse_number(const Token& t) {
    const std::string& s = t.text;
    try {
      size_t slash = s.find('/'), dot = s.find('.');
      if (slash != std::string::npos) {
        if (dot != std::string::npos || s.find('/', slash + 1) != std::string::npos || slash == 0 || slash + 1 == s.size())
          fail(t, "malformed number '" + s + "'");
        Rational d(std::stoll(s.substr(slash + 1)));
        if (d.is_zero()) fail(t, "malformed number '" + s + "': zero denominator");
        return Rational(std::stoll(s.substr(0, slash))) / d;
      }
      if (dot != std::string::npos) {
        if (s.find('.', dot + 1) != std::string::npos || dot + 1 == s.size()) fail(t, "malformed number '" + s + "'");
        std::string digits = s.substr(0, dot) + s.substr(dot + 1);
        std::int64_t den = 1;
        for (size_t i = dot + 1; i < s.size(); ++i) den *= 10;
        return Rational(std::stoll(digits), den);
      }
      return Rational(std::stoll(s));
    } catch (const std::out_of_range&) {
      fail(t, "number '" + s + "' is out of range");
    } catch (const std::overflow_error&) {
      fail(t, "number '" + s + "' is out of range");
    }
  }

  static std::string spelling(const Slot& s) {
    std::string text = s.identifier;
    for (char& c : text)
      if (c == '_') c = '^';
    return text;
  }

  int basis_index(const Token& t) {
    for (size_t i = 0; i < spec_.basis.size(); ++i)
      if (spec_.basis[i] == t.text) return int(i);
    fail(t, "unknown basis name '" + t.text + "'");
  }

  // BLADE := 'scalar' | NAME ('^' NAME)*.  Returns the bitmap, the sign of the
  // written order against basis order, and the spelling as an identifier.
  Slot blade() {
    Token first = expect_identifier("a basis blade");
    Slot s;
    if (first.text == "scalar") { s.identifier = "scalar"; return s; }
    std::vector<int> factors{basis_index(first)};
    s.identifier = first.text;
    while (accept("^")) {
      Token t = expect_identifier("a basis name after '^'");
      int i = basis_index(t);
      for (int f : factors)
        if (f == i) fail(t, "basis vector '" + t.text + "' appears twice in one blade");
      factors.push_back(i);
      s.identifier += "_" + t.text;
    }
    int inversions = 0;
    for (size_t a = 0; a < factors.size(); ++a) {
      for (size_t b = a + 1; b < factors.size(); ++b) inversions += factors[a] > factors[b];
      s.blade |= 1u << factors[a];
    }
    s.sign = inversions % 2 ? -1 : 1;
    return s;
  }

  void check_new_name(const Token& t, const char* what) {
    for (const auto& ty : spec_.types)
      if (ty.name == t.text) fail(t, std::string("duplicate ") + what + " name '" + t.text + "': already declared as a type at line " + std::to_string(ty.where.line));
    for (const auto& c : spec_.constants)
      if (c.name == t.text) fail(t, std::string("duplicate ") + what + " name '" + t.text + "': already declared as a constant at line " + std::to_string(c.where.line));
    static const std::set<std::string> reserved = {"mv", "scalar", "F", "specialized", "generic"};
    if (reserved.count(t.text)) fail(t, "'" + t.text + "' is a reserved name");
    for (const auto& f : function_table())
      if (t.text == f.name) fail(t, "'" + t.text + "' is the name of a function");
    for (const auto& b : spec_.basis)
      if (b == t.text && std::string(what) == "type") fail(t, "type name '" + t.text + "' is also a basis name");
  }

  void algebra() {
    Token name = expect_identifier("the algebra's name");
    if (!spec_.name.empty()) fail(name, "the algebra's name is given twice");
    spec_.name = name.text;
  }

  void basis() {
    if (!spec_.basis.empty()) fail(tokens_[0], "the basis is given twice");
    while (peek().kind == Token::identifier) {
      Token t = next();
      if (t.text == "scalar") fail(t, "'scalar' is reserved for the scalar blade");
      for (const auto& b : spec_.basis)
        if (b == t.text) fail(t, "duplicate basis name '" + t.text + "'");
      spec_.basis.push_back(t.text);
      if (spec_.basis.size() > 8) fail(t, "too many basis vectors: at most 8 are supported");
    }
    if (spec_.basis.empty()) fail(peek(), "syntax error: expected basis names" + found());
    size_t n = spec_.basis.size();
    spec_.metric.assign(n, std::vector<Rational>(n, Rational(0)));
    given_.assign(n, std::vector<bool>(n, false));
  }

  void metric() {
    need_basis(tokens_[0]);
    Token a = expect_identifier("a basis name");
    int i = basis_index(a);
    expect(".");
    Token b = expect_identifier("a basis name");
    int j = basis_index(b);
    expect("=");
    Token value_token = peek();
    Rational value = number();
    if (std::llabs(value.num()) > (1 << 20) || value.den() > (1 << 20))
      fail(value_token, "metric entry out of range: numerator and denominator must be within 2^20");
    if (given_[i][j] && !(spec_.metric[i][j] == value))
      fail(a, "metric entry " + a.text + "." + b.text + " is given twice with different values (" +
                  spec_.metric[i][j].to_string() + " and " + value.to_string() + ")");
    spec_.metric[i][j] = spec_.metric[j][i] = value;
    given_[i][j] = given_[j][i] = true;
  }

  void floats() {
    while (peek().kind == Token::identifier) {
      Token t = next();
      if (t.text != "double" && t.text != "float") fail(t, "unknown float type '" + t.text + "': expected double or float");
      for (const auto& f : spec_.float_types)
        if (f == t.text) fail(t, "float type '" + t.text + "' is given twice");
      spec_.float_types.push_back(t.text);
    }
    if (spec_.float_types.empty()) fail(peek(), "syntax error: expected double or float" + found());
  }

  void type() {
    need_basis(tokens_[0]);
    Token name = expect_identifier("a type name");
    check_new_name(name, "type");
    TypeSpec ty{name.text, {}, false, location(name)};
    expect("=");
    while (peek().kind == Token::identifier && peek().text != "where") {
      Token at = peek();
      Slot s = blade();
      for (const auto& other : ty.slots)
        if (other.blade == s.blade) fail(at, "blade " + spelling(s) + " appears twice in type '" + ty.name + "'");
      ty.slots.push_back(s);
    }
    if (ty.slots.empty()) fail(peek(), "syntax error: expected the blades of type '" + ty.name + "'" + found());
    if (peek().kind == Token::identifier && peek().text == "where") {
      next();
      do {
        Token at = peek();
        Slot s = blade();
        Slot* slot = nullptr;
        for (auto& other : ty.slots)
          if (other.blade == s.blade) slot = &other;
        if (!slot) fail(at, "constant coordinate " + spelling(s) + " is not in type '" + ty.name + "'");
        expect("=");
        Rational value = number();
        slot->constant = s.sign == slot->sign ? value : -value;
      } while (accept(","));
    }
    spec_.types.push_back(std::move(ty));
  }

  void constant() {
    need_basis(tokens_[0]);
    Token name = expect_identifier("a constant name");
    check_new_name(name, "constant");
    ConstantSpec c{name.text, {}, location(name)};
    expect("=");
    bool first = true;
    do {  // TERM := NUMBER [BLADE] | BLADE, joined by '+' and '-'
      bool negative = false;
      if (first) negative = accept("-");
      else if (accept("-")) negative = true;
      else expect("+");
      first = false;
      Rational coefficient(1);
      bool have_number = peek().kind == Token::number;
      if (have_number) coefficient = parse_number(next());
      Slot s;  // the scalar blade unless one is written
      if (peek().kind == Token::identifier) s = blade();
      else if (!have_number) fail(peek(), "syntax error: expected a blade or a number" + found());
      Rational value = (negative ? -coefficient : coefficient) * Rational(s.sign);
      Rational& slot = c.value[s.blade];
      slot += value;
      if (slot.is_zero()) c.value.erase(s.blade);
    } while (peek().kind != Token::end);
    spec_.constants.push_back(std::move(c));
  }

  void function() {
    Token name = expect_identifier("a function name");
    const FunctionInfo* f = nullptr;
    for (const auto& candidate : function_table())
      if (name.text == candidate.name) f = &candidate;
    if (!f) fail(name, "unknown function '" + name.text + "'");
    FunctionSpec fs{f->kind, {}, -1, location(name)};
    for (int k = 0; k < f->type_arguments; ++k) {
      Token t = expect_identifier("an argument type of '" + name.text + "'");
      bool known = false;
      for (const auto& ty : spec_.types) known |= ty.name == t.text;
      if (!known) fail(t, "function '" + name.text + "' on undeclared type '" + t.text + "'");
      fs.argument_types.push_back(t.text);
    }
    if (f->kind == FunctionKind::grade) {
      if (peek().kind != Token::number) fail(peek(), "syntax error: expected the grade to select" + found());
      Token g = next();
      if (g.text.find_first_not_of("0123456789") != std::string::npos || std::stoi(g.text) > int(spec_.basis.size()))
        fail(g, "grade '" + g.text + "' is out of range 0.." + std::to_string(spec_.basis.size()));
      fs.grade = std::stoi(g.text);
    }
    for (const auto& other : spec_.functions)
      if (other.kind == fs.kind && other.argument_types == fs.argument_types && other.grade == fs.grade)
        fail(name, "function '" + name.text + "' on these types is given twice (first at line " + std::to_string(other.where.line) + ")");
    spec_.functions.push_back(std::move(fs));
  }

  Spec spec_;
  Location at_;
  std::vector<Token> tokens_;
  size_t pos_ = 0;
  std::vector<std::vector<bool>> given_;
};

}  // namespace

Spec parse_spec(const std::string& text, const std::string& file) {
  Parser parser(file);
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) parser.statement(line, ++number);
  return parser.finish(number);
}

Spec parse_spec_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SpecError({path, 0, 0}, "cannot open the spec file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_spec(buffer.str(), path);
}

}  // namespace gaigen
