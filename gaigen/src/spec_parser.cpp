// The spec reader: one statement per line, '#' starts a comment.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "names.hpp"
#include "spec.hpp"

namespace gaigen {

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
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
      continue;
    }
    size_t start = i;
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      while (i < line.size() && (std::isalnum(static_cast<unsigned char>(line[i])) || line[i] == '_')) ++i;
      out.push_back({Token::identifier, line.substr(start, i - start), int(start) + 1});
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      while (i < line.size() && (std::isdigit(static_cast<unsigned char>(line[i])) || line[i] == '.' || line[i] == '/'))
        ++i;
      out.push_back({Token::number, line.substr(start, i - start), int(start) + 1});
    } else if (std::string("=.^+-,").find(c) != std::string::npos) {
      out.push_back({Token::symbol, std::string(1, c), int(start) + 1});
      ++i;
    } else {
      Location here = at;
      here.column = int(start) + 1;
      const unsigned char byte = static_cast<unsigned char>(c);
      char shown[8];
      std::snprintf(shown, sizeof shown, "0x%02X", byte);
      throw SpecError(here, byte >= 0x20 && byte < 0x7F
                                ? std::string("syntax error: unexpected character '") + c + "'"
                                : std::string("syntax error: unexpected byte ") + shown +
                                      (byte >= 0x80 ? " (a spec is ASCII: names are C identifiers)" : ""));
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
    try {
      keyword_statement(keyword);
    } catch (const std::overflow_error&) {
      fail(keyword,
           "the values of this statement overflow gaigen's 64-bit rationals (numerators and denominators within 2^63)");
    }
    if (peek().kind != Token::end) fail(peek(), "syntax error: unexpected '" + peek().text + "' at end of statement");
  }

  void keyword_statement(const Token& keyword) {
    const std::string& k = keyword.text;
    if (k == "algebra")
      algebra();
    else if (k == "basis")
      basis();
    else if (k == "metric")
      metric();
    else if (k == "float")
      floats();
    else if (k == "lanes")
      lanes();
    else if (k == "type")
      type();
    else if (k == "constant")
      constant();
    else if (k == "function")
      function();
    else
      fail(keyword, "unknown keyword '" + k + "'");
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
  Location location(const Token& t) const {
    Location l = at_;
    l.column = t.column;
    return l;
  }
  const Token& peek() const { return tokens_[pos_]; }
  Token next() { return tokens_[pos_ == tokens_.size() - 1 ? pos_ : pos_++]; }
  bool accept(const std::string& symbol) {
    if (peek().kind == Token::symbol && peek().text == symbol) {
      ++pos_;
      return true;
    }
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
  // NUMBER := DIGITS | DIGITS '.' DIGITS | DIGITS '/' DIGITS, read exactly:
  // a value the 64-bit rationals cannot hold is an error, never a round-off.
  Rational parse_number(const Token& t) {
    const std::string& s = t.text;
    size_t slash = s.find('/'), dot = s.find('.');
    bool well_formed = s.find_first_not_of("0123456789./") == std::string::npos &&
                       (slash == std::string::npos || dot == std::string::npos) &&
                       s.find('/', slash == std::string::npos ? s.size() : slash + 1) == std::string::npos &&
                       s.find('.', dot == std::string::npos ? s.size() : dot + 1) == std::string::npos &&
                       s.front() != '/' && s.front() != '.' && s.back() != '/' && s.back() != '.';
    if (!well_formed) fail(t, "malformed number '" + s + "'");
    try {
      if (slash != std::string::npos) {
        Rational d = Rational::from_wide(digits_value(t, s.substr(slash + 1)), 1);
        if (d.is_zero()) fail(t, "malformed number '" + s + "': zero denominator");
        return Rational::from_wide(digits_value(t, s.substr(0, slash)), 1) / d;
      }
      if (dot == std::string::npos) return Rational::from_wide(digits_value(t, s), 1);
      // I.F = IF / 10^|F|, trailing zeros of F dropped first (1.50 = 15/10).
      std::string fraction = s.substr(dot + 1);
      while (!fraction.empty() && fraction.back() == '0') fraction.pop_back();
      __int128 den = 1;
      for (size_t i = 0; i < fraction.size(); ++i) {
        if (den > INT64_MAX) fail(t, "number '" + s + "' has more decimal places than gaigen's 64-bit rationals hold");
        den *= 10;
      }
      return Rational::from_wide(digits_value(t, s.substr(0, dot) + fraction), den);
    } catch (const std::overflow_error&) {
      fail(t, "number '" + s +
                  "' cannot be held exactly by gaigen's 64-bit rationals (numerator and denominator within 2^63)");
    }
  }
  // A string of decimal digits as an integer, or an error past 2^63.
  __int128 digits_value(const Token& t, const std::string& digits) {
    __int128 v = 0;
    for (char c : digits) {
      v = v * 10 + (c - '0');
      if (v > INT64_MAX * __int128(10))
        fail(t, "number '" + t.text + "' is out of range: gaigen's rationals hold integers within 2^63");
    }
    return v;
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
    if (first.text == "scalar") {
      s.identifier = "scalar";
      return s;
    }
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

  // A name the generated C++ can take (see names.hpp).
  void check_usable_name(const Token& t, const std::string& what) {
    std::string reason = reserved_name_reason(t.text, what == "algebra");
    if (!reason.empty()) fail(t, what + " name '" + t.text + "' cannot be used: " + reason);
  }

  void check_new_name(const Token& t, const std::string& what) {
    if (auto it = declared_.find(t.text); it != declared_.end())
      fail(t, "duplicate " + what + " name '" + t.text + "': already declared as a " + it->second.first + " at line " +
                  std::to_string(it->second.second));
    check_usable_name(t, what);
    if (t.text == spec_.name) fail(t, what + " name '" + t.text + "' is also the algebra's name");
    if (what == "type" && blade_identifiers_.count(t.text))  // a struct cannot have a field of its own name
      fail(t, "type name '" + t.text + "' is also the name of a basis blade's coordinate");
    declared_[t.text] = {what, at_.line};
  }

  void algebra() {
    Token name = expect_identifier("the algebra's name");
    if (!spec_.name.empty()) fail(name, "the algebra's name is given twice");
    check_usable_name(name, "algebra");
    spec_.name = name.text;
  }

  void basis() {
    if (!spec_.basis.empty()) fail(tokens_[0], "the basis is given twice");
    std::vector<Token> names;
    while (peek().kind == Token::identifier) {
      Token t = next();
      if (t.text == "scalar") fail(t, "'scalar' is reserved for the scalar blade");
      for (const auto& b : spec_.basis)
        if (b == t.text) fail(t, "duplicate basis name '" + t.text + "'");
      check_usable_name(t, "basis");
      if (t.text == spec_.name) fail(t, "basis name '" + t.text + "' is also the algebra's name");
      spec_.basis.push_back(t.text);
      names.push_back(t);
      if (spec_.basis.size() > 8) fail(t, "too many basis vectors: at most 8 are supported");
    }
    if (spec_.basis.empty()) fail(peek(), "syntax error: expected basis names" + found());
    spec_.metric_where = location(tokens_[0]);
    // Each blade's coordinate is named by its factors joined with '_' (e1^e2 ->
    // e1_e2, namespace blade): those names must differ and be usable.
    std::unordered_map<std::string, Blade> identifiers;
    for (Blade b = 1; b < (Blade(1) << spec_.basis.size()); ++b) {
      std::string id, spelled;
      int last = 0;
      for (size_t i = 0; i < spec_.basis.size(); ++i)
        if (b & (1u << i)) {
          id += (id.empty() ? "" : "_") + spec_.basis[i];
          spelled += (spelled.empty() ? "" : "^") + spec_.basis[i];
          last = int(i);
        }
      auto [it, fresh] = identifiers.emplace(id, b);
      if (!fresh)
        fail(names[last], "basis name '" + spec_.basis[last] + "' makes the blade " + spelled +
                              " and another blade share the coordinate name '" + id + "'");
      if (std::string reason = reserved_name_reason(id); !reason.empty())
        fail(names[last], "the coordinate name '" + id + "' of blade " + spelled + " cannot be used: " + reason);
    }
    for (const auto& [id, b] : identifiers) blade_identifiers_.insert(id);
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
    auto size = [](Rational r) { return std::max<std::int64_t>(std::llabs(r.num()), r.den()); };
    if (largest_entry_ < 0 || size(value) > largest_entry_) {
      largest_entry_ = size(value);
      spec_.metric_where = location(value_token);
    }
    spec_.metric[i][j] = spec_.metric[j][i] = value;
    given_[i][j] = given_[j][i] = true;
  }

  void floats() {
    while (peek().kind == Token::identifier) {
      Token t = next();
      if (t.text != "double" && t.text != "float")
        fail(t, "unknown float type '" + t.text + "': expected double or float");
      for (const auto& f : spec_.float_types)
        if (f == t.text) fail(t, "float type '" + t.text + "' is given twice");
      spec_.float_types.push_back(t.text);
    }
    if (spec_.float_types.empty()) fail(peek(), "syntax error: expected double or float" + found());
  }

  void lanes() {
    if (peek().kind != Token::number) fail(peek(), "syntax error: expected the number of lanes, 1 or 4" + found());
    Token t = next();
    if (t.text != "1" && t.text != "4") fail(t, "unknown number of lanes '" + t.text + "': expected 1 or 4");
    if (lanes_given_) fail(t, "the number of lanes is given twice");
    lanes_given_ = true;
    spec_.lanes = std::stoi(t.text);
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
      for (const auto& other : ty.slots) {
        if (other.blade == s.blade) fail(at, "blade " + spelling(s) + " appears twice in type '" + ty.name + "'");
        if (other.identifier == s.identifier)
          fail(at, "blades " + spelling(other) + " and " + spelling(s) + " of type '" + ty.name +
                       "' share the coordinate name '" + s.identifier + "'");
      }
      if (s.identifier == ty.name)
        fail(at, "the coordinate " + spelling(s) + " has the name of its type '" + ty.name + "'");
      if (std::string reason = s.blade == 0 ? "" : reserved_name_reason(s.identifier); !reason.empty())
        fail(at, "the coordinate name '" + s.identifier + "' of " + spelling(s) + " cannot be used: " + reason);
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
    type_index_[ty.name] = spec_.types.size();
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
      if (first)
        negative = accept("-");
      else if (accept("-"))
        negative = true;
      else
        expect("+");
      first = false;
      Rational coefficient(1);
      bool have_number = peek().kind == Token::number;
      if (have_number) coefficient = parse_number(next());
      Slot s;  // the scalar blade unless one is written
      if (peek().kind == Token::identifier)
        s = blade();
      else if (!have_number)
        fail(peek(), "syntax error: expected a blade or a number" + found());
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
      if (!type_index_.count(t.text)) fail(t, "function '" + name.text + "' on undeclared type '" + t.text + "'");
      fs.argument_types.push_back(t.text);
    }
    if (f->kind == FunctionKind::grade) {
      if (peek().kind != Token::number) fail(peek(), "syntax error: expected the grade to select" + found());
      Token g = next();
      if (g.text.find_first_not_of("0123456789") != std::string::npos || g.text.size() > 2 ||
          std::stoi(g.text) > int(spec_.basis.size()))
        fail(g, "grade '" + g.text + "' is out of range 0.." + std::to_string(spec_.basis.size()));
      fs.grade = std::stoi(g.text);
    }
    std::string key = name.text + " " + std::to_string(fs.grade);
    for (const auto& a : fs.argument_types) key += " " + a;
    if (auto [it, fresh] = function_lines_.emplace(key, at_.line); !fresh)
      fail(name, "function '" + name.text + "' on these types is given twice (first at line " +
                     std::to_string(it->second) + ")");
    spec_.functions.push_back(std::move(fs));
  }

  Spec spec_;
  Location at_;
  std::vector<Token> tokens_;
  size_t pos_ = 0;
  std::vector<std::vector<bool>> given_;
  bool lanes_given_ = false;
  std::unordered_map<std::string, std::pair<std::string, int>> declared_;  // type and constant names: kind, line
  std::unordered_set<std::string> blade_identifiers_;
  std::int64_t largest_entry_ = -1;
  std::unordered_map<std::string, size_t> type_index_;
  std::unordered_map<std::string, int> function_lines_;  // kind, argument types, grade -> line
};

}  // namespace

Spec parse_spec(const std::string& text, const std::string& file) {
  Parser parser(file);
  const std::string bom = "\xEF\xBB\xBF";  // a UTF-8 byte-order mark, as some editors write
  std::istringstream in(text.compare(0, bom.size(), bom) == 0 ? text.substr(bom.size()) : text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) parser.statement(line, ++number);
  Spec spec = parser.finish(std::max(number, 1));
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a, 64 bits
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  spec.hash = std::string("fnv1a64:") + hex;
  return spec;
}

Spec parse_spec_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path)) throw SpecError({path, 0, 0}, "cannot open the spec file");
  // Read at most the limit and one byte more, so /dev/zero cannot exhaust memory.
  std::string text(max_spec_bytes + 1, '\0');
  in.read(text.data(), std::streamsize(text.size()));
  text.resize(size_t(in.gcount()));
  if (in.bad()) throw SpecError({path, 0, 0}, "cannot read the spec file");
  if (text.size() > max_spec_bytes)
    throw SpecError({path, 0, 0}, "the spec file is larger than " + std::to_string(max_spec_bytes >> 20) + " MiB");
  return parse_spec(text, path);
}

}  // namespace gaigen
