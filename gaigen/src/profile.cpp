#include "profile.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include "expand.hpp"

namespace gaigen {

namespace {

struct Word {
  std::string text;
  int column;
};

std::vector<Word> words_of(const std::string& line) {
  std::vector<Word> out;
  for (size_t i = 0; i < line.size();) {
    if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r') {
      ++i;
      continue;
    }
    size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    out.push_back({line.substr(start, i - start), int(start) + 1});
  }
  return out;
}

// A function as the spec writes it: kind, argument types, grade.
using FunctionKey = std::tuple<FunctionKind, std::vector<std::string>, int>;

// A fallback line: its id, and its function, whose arguments may be other
// fallbacks' results ("@ID"), or "mv" (nothing to specialize).
struct Trace {
  std::uint64_t id;
  FunctionKind kind;
  std::vector<std::string> arguments;
  int grade;
  Location where;
};

class ProfileReader {
 public:
  ProfileReader(Spec& spec, const std::string& path) : spec_(spec), alg_(make_algebra(spec)), at_{path, 0, 0} {}

  void read(std::vector<Trace>& fallbacks, std::set<FunctionKey>& called) {
    std::map<std::uint64_t, Location> ids, references;  // where each id is defined, and first used
    // A regular file within the spec's size limit, so that memory stays bounded
    // (/dev/zero is one endless line).
    std::error_code error;
    if (!std::filesystem::is_regular_file(at_.file, error)) throw SpecError(at_, "the profile is not a regular file");
    if (std::filesystem::file_size(at_.file, error) > max_spec_bytes)
      throw SpecError(at_, "the profile is larger than " + std::to_string(max_spec_bytes >> 20) + " MiB");
    std::ifstream in(at_.file, std::ios::binary);
    if (!in) throw SpecError(at_, "cannot open the profile");
    std::string line;
    bool header = false, algebra = false, hash = false, end = false;
    while (std::getline(in, line)) {
      ++at_.line;
      if (at_.line == 1) {
        if (line != "gaigen-profile 2")
          fail(1, "not a gaigen profile of this version: the first line must be 'gaigen-profile 2'");
        header = true;
        continue;
      }
      words_ = words_of(line);
      if (words_.empty() || words_[0].text[0] == '#') continue;
      if (end) fail(words_[0].column, "text after the profile's 'end' line");
      const std::string& k = words_[0].text;
      if (k == "algebra") {
        expect_words(2, 2);
        if (words_[1].text != spec_.name)
          fail(words_[1].column,
               "the profile is of algebra '" + words_[1].text + "', the spec of '" + spec_.name + "'");
        algebra = true;
      } else if (k == "generator") {
        expect_words(2, 2);
      } else if (k == "spec-hash") {
        expect_words(2, 2);
        if (words_[1].text != spec_.hash)
          fail(words_[1].column, "the profile is from another version of the spec: its hash is " + words_[1].text +
                                     ", this spec's " + spec_.hash + " (profile a build of this spec)");
        hash = true;
      } else if (k == "called") {
        need(algebra && hash);
        count(1);
        float_type(2);
        if (auto f = function(3)) called.insert(*f);
      } else if (k == "fallback") {
        need(algebra && hash);
        count(1);
        float_type(2);
        expect_words(4, 1 << 20);
        const std::uint64_t id = reference(words_[3]);
        if (!ids.emplace(id, Location{at_.file, at_.line, words_[3].column}).second)
          fail(words_[3].column,
               "fallback " + words_[3].text + " is defined twice (first at line " + std::to_string(ids[id].line) + ")");
        const ParsedFunction f = parse_function(4, true);
        Trace t{id, f.kind, {}, f.grade, {at_.file, at_.line, words_[4].column}};
        for (const Word& w : f.arguments) {
          if (w.text[0] == '@') references.emplace(reference(w), Location{at_.file, at_.line, w.column});
          t.arguments.push_back(w.text);
        }
        fallbacks.push_back(std::move(t));
      } else if (k == "lossy") {
        need(algebra && hash);
        expect_words(4, 4);
        count(1);
        float_type(2);
        if (words_[3].text == "mv" || !type(words_[3]))
          fail(words_[3].column, "'" + words_[3].text + "' is not a specialized type");
      } else if (k == "uncalled") {
        need(algebra && hash);
        float_type(1);
        function(2);
      } else if (k == "generic") {
        need(algebra && hash);
        count(1);
        float_type(2);
        expect_words(4, 4 + int(alg_.size()));
        for (size_t i = 3; i < words_.size(); ++i)
          if (!(words_[i].text == "none" && words_.size() == 4)) blade(words_[i]);
      } else if (k == "zero" || k == "same") {
        need(algebra && hash);
        expect_words(k == "zero" ? 5 : 6, k == "zero" ? 5 : 6);
        count(1);
        float_type(2);
        coordinate(words_[3], words_[4]);
        if (k == "same") {
          char* end_of_value = nullptr;
          std::strtod(words_[5].text.c_str(), &end_of_value);
          if (*end_of_value != '\0') fail(words_[5].column, "value '" + words_[5].text + "' is not a number");
        }
      } else if (k == "suggest") {
        need(algebra && hash);
        if (words_.size() < 2 || words_[1].text != "function")
          fail(words_[0].column, "expected 'suggest function ...'");
        function(2);
      } else if (k == "end") {
        expect_words(1, 1);
        end = true;
      } else {
        fail(words_[0].column, "unknown profile line '" + k + "'");
      }
    }
    if (in.bad()) throw SpecError(at_, "cannot read the profile");
    Location last = at_;
    last.line = std::max(at_.line, 1);
    last.column = 1;
    if (!header) throw SpecError(last, "the profile is empty");
    if (!algebra || !hash) throw SpecError(last, "the profile is truncated: it has no 'algebra' or 'spec-hash' line");
    if (!end) throw SpecError(last, "the profile is truncated: it has no 'end' line");
    for (const auto& [id, where] : references)
      if (!ids.count(id)) throw SpecError(where, "no fallback @" + std::to_string(id) + " in this profile");
  }

 private:
  [[noreturn]] void fail(int column, const std::string& what) {
    Location here = at_;
    here.column = column;
    throw SpecError(here, what);
  }
  void need(bool header_seen) {
    if (!header_seen)
      fail(words_[0].column, "'" + words_[0].text + "' before the profile's 'algebra' and 'spec-hash' lines");
  }
  void expect_words(int at_least, int at_most) {
    if (int(words_.size()) < at_least)
      fail(int(words_.back().column + words_.back().text.size()), "the line is incomplete");
    if (int(words_.size()) > at_most)
      fail(words_[size_t(at_most)].column, "unexpected '" + words_[size_t(at_most)].text + "'");
  }
  std::uint64_t count(size_t i) {
    expect_words(int(i) + 1, 1 << 20);
    const Word& w = words_[i];
    if (w.text.find_first_not_of("0123456789") != std::string::npos)
      fail(w.column, "count '" + w.text + "' is not a number");
    std::uint64_t n = 0;
    for (char c : w.text)
      if (__builtin_mul_overflow(n, 10u, &n) || __builtin_add_overflow(n, unsigned(c - '0'), &n))
        fail(w.column, "count '" + w.text + "' overflows 64 bits");
    return n;
  }
  void float_type(size_t i) {
    expect_words(int(i) + 1, 1 << 20);
    const Word& w = words_[i];
    if (std::find(spec_.float_types.begin(), spec_.float_types.end(), w.text) == spec_.float_types.end())
      fail(w.column, "float type '" + w.text + "' is not one of the spec's");
  }
  // "@ID": a fallback's id (a positive integer).
  std::uint64_t reference(const Word& w) {
    const std::string digits = w.text.substr(1);
    if (w.text[0] != '@' || digits.empty() || digits.size() > 9 ||
        digits.find_first_not_of("0123456789") != std::string::npos || std::stoull(digits) == 0)
      fail(w.column, "'" + w.text + "' is not a fallback id (@1, @2, ...)");
    return std::stoull(digits);
  }
  // A type the spec declares, or a synthetic type of the generation, which is
  // then declared so that a function can take it.
  bool type(const Word& w) {
    if (w.text == "mv") return false;  // a generic argument: nothing to specialize
    if (w.text[0] == '@')
      fail(w.column, "a fallback's result (" + w.text + ") can only be an argument in a 'fallback' line");
    for (const auto& t : spec_.types)
      if (t.name == w.text) return true;
    auto blades = synthetic_type_blades(alg_, w.text);
    if (!blades) fail(w.column, "unknown type '" + w.text + "'");
    TypeSpec t{w.text, {}, true, {at_.file, at_.line, w.column}};
    t.slots = synthetic_type_slots(alg_, spec_.types, *blades);
    spec_.types.push_back(std::move(t));
    return true;
  }
  struct ParsedFunction {
    FunctionKind kind;
    std::vector<Word> arguments;
    int grade;
  };
  // KIND ARGUMENT [ARGUMENT] [GRADE] from word i to the end of the line; with
  // 'references', an argument may be another fallback's result (@ID).
  ParsedFunction parse_function(size_t i, bool references) {
    expect_words(int(i) + 2, 1 << 20);
    const Word& name = words_[i];
    const FunctionInfo* f = nullptr;
    for (const auto& candidate : function_table())
      if (candidate.name == name.text) f = &candidate;
    if (!f) fail(name.column, "unknown function '" + name.text + "'");
    const size_t grade_words = f->kind == FunctionKind::grade ? 1 : 0;
    expect_words(int(i + 1 + size_t(f->type_arguments) + grade_words),
                 int(i + 1 + size_t(f->type_arguments) + grade_words));
    ParsedFunction out{f->kind, {}, -1};
    for (int k = 0; k < f->type_arguments; ++k) {
      const Word& w = words_[i + 1 + size_t(k)];
      if (references && w.text[0] == '@')
        reference(w);
      else
        type(w);
      out.arguments.push_back(w);
    }
    if (grade_words) {
      const Word& g = words_.back();
      if (g.text.empty() || g.text.size() > 2 || g.text.find_first_not_of("0123456789") != std::string::npos ||
          std::stoi(g.text) > alg_.dimension())
        fail(g.column, "grade '" + g.text + "' is out of range 0.." + std::to_string(alg_.dimension()));
      out.grade = std::stoi(g.text);
    }
    return out;
  }
  // A function of declared or synthetic types, or nothing where one is mv.
  std::optional<FunctionKey> function(size_t i) {
    const ParsedFunction f = parse_function(i, false);
    std::vector<std::string> types;
    for (const Word& w : f.arguments) {
      if (w.text == "mv") return std::nullopt;
      types.push_back(w.text);
    }
    return FunctionKey{f.kind, types, f.grade};
  }
  void blade(const Word& w) {
    for (Blade b = 0; b < alg_.size(); ++b)
      if (alg_.blade_name(b) == w.text) return;
    fail(w.column, "unknown blade '" + w.text + "'");
  }
  void coordinate(const Word& type_word, const Word& field) {
    type(type_word);
    for (const auto& t : spec_.types)
      if (t.name == type_word.text)
        for (const Slot& s : t.slots)
          if (s.identifier == field.text) return;
    fail(field.column, "type '" + type_word.text + "' has no coordinate '" + field.text + "'");
  }

  Spec& spec_;
  Algebra alg_;
  Location at_;
  std::vector<Word> words_;
};

FunctionKey key_of(const FunctionSpec& f) { return {f.kind, f.argument_types, f.grade}; }

// The specialization of 'key' in an expansion, if it was specialized.
const ExpandedFunction* find_expanded(const Expansion& e, const FunctionKey& key) {
  const auto& [kind, types, grade] = key;
  for (const auto& f : e.functions)
    if (f.kind == kind && f.argument_types == types && f.grade == grade) return &f;
  return nullptr;
}

}  // namespace

void apply_profiles(Spec& spec, const std::vector<std::string>& profile_paths, bool only_used) {
  std::vector<std::vector<Trace>> fallbacks(profile_paths.size());  // per profile: ids are a profile's own
  std::set<FunctionKey> called;
  for (size_t p = 0; p < profile_paths.size(); ++p) ProfileReader(spec, profile_paths[p]).read(fallbacks[p], called);
  if (only_used) {
    std::vector<FunctionSpec> kept;
    for (const auto& f : spec.functions)
      if (called.count(key_of(f))) kept.push_back(f);
    spec.functions = std::move(kept);
  }
  std::set<FunctionKey> present;
  for (const auto& f : spec.functions) present.insert(key_of(f));
  // A fallback whose arguments are other fallbacks' results (@ID) is
  // specialized on their specializations' result types: each pass adds the
  // fallbacks whose arguments are all known, then expands the spec to learn
  // their result types, until no fallback is added. A result that is a scalar,
  // or that stays generic (no closed form), resolves no reference to it.
  struct State {
    std::optional<FunctionKey> key;
    std::optional<std::string> result;  // "" when no reference can resolve to it
  };
  std::vector<std::map<std::uint64_t, State>> states(profile_paths.size());
  for (size_t p = 0; p < profile_paths.size(); ++p)
    for (const Trace& t : fallbacks[p]) states[p][t.id] = {};
  const Algebra alg = make_algebra(spec);
  for (bool added = true; added;) {
    added = false;
    for (size_t p = 0; p < profile_paths.size(); ++p)
      for (const Trace& t : fallbacks[p]) {
        State& s = states[p][t.id];
        if (s.key || s.result) continue;
        std::vector<std::string> types;
        bool ready = true, generic = false;
        for (const auto& a : t.arguments) {
          if (a == "mv")
            generic = true;
          else if (a[0] != '@')
            types.push_back(a);
          else if (const State& r = states[p][std::stoull(a.substr(1))]; !r.result)
            ready = false;
          else if (r.result->empty())
            generic = true;
          else
            types.push_back(*r.result);
        }
        if (generic) s.result = "";
        if (generic || !ready) continue;
        s.key = FunctionKey{t.kind, types, t.grade};
        if (present.insert(*s.key).second) spec.functions.push_back(FunctionSpec{t.kind, types, t.grade, t.where});
        added = true;
      }
    if (!added) break;
    const Expansion e = expand(spec, alg);
    for (size_t p = 0; p < profile_paths.size(); ++p)
      for (auto& [id, s] : states[p]) {
        if (!s.key || s.result) continue;
        const ExpandedFunction* f = find_expanded(e, *s.key);
        s.result = f && f->result_type != "F" ? f->result_type : "";
        if (s.result->empty()) continue;
        bool declared = false;
        for (const auto& t : spec.types) declared = declared || t.name == *s.result;
        for (const auto& t : e.types)
          if (!declared && t.name == *s.result) spec.types.push_back(t);
      }
  }
}

}  // namespace gaigen
