#include "spec_document.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string_view>

#include "expand.hpp"
#include "output.hpp"
#include "profile.hpp"

namespace gaigen::ui {

namespace {

const char* const kNewSpec =
    "# A new algebra: 3D Euclidean geometric algebra.\n"
    "algebra untitled\n"
    "basis e1 e2 e3\n"
    "metric e1.e1 = 1\n"
    "metric e2.e2 = 1\n"
    "metric e3.e3 = 1\n"
    "float double\n"
    "type vector = e1 e2 e3\n"
    "type bivector = e1^e2 e2^e3 e3^e1\n"
    "function gp vector vector\n"
    "function op vector vector\n";

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// The hand-written scans below stand where a std::regex would: libstdc++'s
// recurses once a character and overflows the stack on a long line.
bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
void skip_spaces(std::string_view& s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
}
// The identifier ([A-Za-z_][A-Za-z0-9_]*) at the front of s, taken off it.
std::string_view take_identifier(std::string_view& s) {
  auto word = [](char c, bool first) {
    return std::isalpha(static_cast<unsigned char>(c)) || c == '_' ||
           (!first && std::isdigit(static_cast<unsigned char>(c)));
  };
  std::size_t n = 0;
  while (n < s.size() && word(s[n], n == 0)) ++n;
  std::string_view id = s.substr(0, n);
  s.remove_prefix(n);
  return id;
}
// The number of at most 9 digits at the front of s, taken off it, or -1.
int take_number(std::string_view& s) {
  std::size_t n = 0;
  while (n < s.size() && std::isdigit(static_cast<unsigned char>(s[n]))) ++n;
  if (n == 0 || n > 9) return -1;
  int v = 0;
  for (std::size_t i = 0; i < n; ++i) v = v * 10 + (s[i] - '0');
  s.remove_prefix(n);
  return v;
}
// Whether `line` begins "metric a.b =" (spaces around the words and the
// dot), with the two names.
bool metric_line(std::string_view line, std::string_view& a, std::string_view& b) {
  skip_spaces(line);
  if (!line.starts_with("metric")) return false;
  line.remove_prefix(6);
  if (line.empty() || !is_space(line.front())) return false;
  skip_spaces(line);
  a = take_identifier(line);
  skip_spaces(line);
  if (a.empty() || !line.starts_with('.')) return false;
  line.remove_prefix(1);
  skip_spaces(line);
  b = take_identifier(line);
  skip_spaces(line);
  return !b.empty() && line.starts_with('=');
}

std::string first_word(const std::string& line) {
  std::istringstream in(line);
  std::string w;
  in >> w;
  return w;
}

}  // namespace

ErrorAt locate(const std::string& message, const std::string& file) {
  ErrorAt e{message, 0, 0};
  if (message.compare(0, file.size() + 1, file + ":") != 0) return e;
  std::string_view rest = std::string_view(message).substr(file.size() + 1);
  const int line = take_number(rest);
  if (line < 0 || !rest.starts_with(':')) return e;
  rest.remove_prefix(1);
  const int column = take_number(rest);
  if (column >= 0 && rest.starts_with(':')) e.line = line, e.column = column;
  return e;
}

std::string function_words(const FunctionSpec& f) {
  std::string s = info(f.kind).name;
  for (const auto& t : f.argument_types) s += " " + t;
  if (f.grade >= 0) s += " " + std::to_string(f.grade);
  return s;
}

SpecDocument::SpecDocument(std::string file) : file_(std::move(file)), text_(kNewSpec) { reparse(); }

SpecDocument SpecDocument::load(const std::string& path) {
  try {
    parse_spec_file(path);  // the command's checks on the file itself (exists, readable, size)
  } catch (const SpecError& e) {
    if (locate(e.what(), path).line == 0) throw;  // an error in the text is loaded with the text
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  SpecDocument doc(path);
  doc.set_text(text.str());
  return doc;
}

void SpecDocument::save(const std::string& path) {
  // All or nothing, as gaigen writes its output: a temporary beside it, renamed.
  try {
    write_files({{std::filesystem::path(path), text_}});
  } catch (const std::exception& e) {
    throw SpecError({path, 0, 0}, std::string("cannot write the spec file: ") + e.what());
  }
  file_ = path;
  reparse();
}

void SpecDocument::set_text(std::string text) {
  text_ = std::move(text);
  reparse();
}

const Spec& SpecDocument::spec() const {
  if (!spec_) throw std::logic_error("the spec has an error: " + (error_ ? error_->message : std::string()));
  return *spec_;
}

void SpecDocument::reparse() {
  try {
    spec_ = parse_spec(text_, file_);
    error_.reset();
  } catch (const SpecError& e) {
    spec_.reset();
    error_ = locate(e.what(), file_);
  }
}

int SpecDocument::line_count() const { return int(split_lines(text_).size()); }

std::string SpecDocument::line(int n) const {
  auto lines = split_lines(text_);
  return n >= 1 && n <= int(lines.size()) ? lines[size_t(n - 1)] : std::string();
}

int SpecDocument::last_line_starting(const std::string& word) const {
  auto lines = split_lines(text_);
  for (int i = int(lines.size()); i >= 1; --i)
    if (first_word(lines[size_t(i - 1)]) == word) return i;
  return 0;
}

void SpecDocument::insert_line(int after, const std::string& l) {
  auto lines = split_lines(text_);
  after = std::clamp(after, 0, int(lines.size()));
  lines.insert(lines.begin() + after, l);
  set_text(join_lines(lines));
}

void SpecDocument::add_type(const std::string& name, const std::string& blades) {
  int after = last_line_starting("type");
  if (!after) after = std::max(last_line_starting("float"), last_line_starting("metric"));
  if (!after) after = line_count();
  insert_line(after, "type " + name + " = " + blades);
}

void SpecDocument::add_function(const std::string& words) {
  int after = last_line_starting("function");
  if (!after) after = line_count();
  insert_line(after, "function " + words);
}

void SpecDocument::set_metric(const std::string& a, const std::string& b, const std::string& value) {
  const std::string entry = "metric " + a + "." + b + " = " + value;
  auto lines = split_lines(text_);
  for (auto& l : lines) {
    std::string_view x, y;
    if (metric_line(l, x, y) && ((x == a && y == b) || (x == b && y == a))) {
      l = entry;
      set_text(join_lines(lines));
      return;
    }
  }
  int after = last_line_starting("metric");
  if (!after) after = last_line_starting("basis");
  insert_line(after ? after : line_count(), entry);
}

void SpecDocument::remove_line(int n) {
  auto lines = split_lines(text_);
  if (n < 1 || n > int(lines.size())) return;
  lines.erase(lines.begin() + (n - 1));
  set_text(join_lines(lines));
}

Generated SpecDocument::generate(const GenerateOptions& options) const {
  return gaigen::generate(parse_spec(text_, file_), options);
}

ProfileReport read_profile(const SpecDocument& doc, const std::string& profile) {
  const Spec& spec = doc.spec();
  Spec with = spec, used = spec;
  apply_profiles(with, {profile}, false);  // validates the profile: SpecError at profile:line:column
  apply_profiles(used, {profile}, true);
  ProfileReport r;
  // Synthetic types cannot be spelt in a spec (their names are the
  // generator's); the text gets a type of the same blades under a spec name,
  // which the expansion then finds as the tightest type instead.
  std::map<std::string, std::string> renamed;
  std::set<std::string> names;
  for (const auto& t : spec.types) names.insert(t.name);
  const Algebra alg = make_algebra(spec);
  for (const auto& t : with.types) {
    if (!t.synthetic) continue;
    std::string name = t.name;
    name.erase(std::remove(name.begin(), name.end(), '_'), name.end());
    while (names.count(name)) name += "x";
    names.insert(name);
    renamed[t.name] = name;
    std::string blades;
    for (const Slot& s : t.slots) blades += (blades.empty() ? "" : " ") + alg.blade_name(s.blade);
    r.types_to_add.push_back("type " + name + " = " + blades);
  }
  for (size_t i = spec.functions.size(); i < with.functions.size(); ++i) {
    FunctionSpec f = with.functions[i];
    for (auto& a : f.argument_types)
      if (renamed.count(a)) a = renamed[a];
    r.to_add.push_back(function_words(f));
  }
  std::set<std::string> kept;
  for (const auto& f : used.functions) kept.insert(function_words(f));
  for (const auto& f : spec.functions)
    if (!kept.count(function_words(f))) {
      r.unused.push_back(function_words(f));
      r.unused_lines.push_back(f.where.line);
    }
  // The fallback lines as recorded (already validated above).
  std::ifstream in(profile, std::ios::binary);
  int n = 0;
  for (std::string l; std::getline(in, l);) {
    ++n;
    std::istringstream words(l);
    std::string kind, count, type, id, w, function;
    words >> kind;
    if (kind != "fallback") continue;
    words >> count >> type >> id;
    while (words >> w) function += (function.empty() ? "" : " ") + w;
    r.fallbacks.push_back({std::stoull(count), type, id, function, n});
  }
  std::stable_sort(r.fallbacks.begin(), r.fallbacks.end(),
                   [](const auto& a, const auto& b) { return a.count > b.count; });
  return r;
}

void apply_profile(SpecDocument& doc, const ProfileReport& report, bool remove_unused) {
  if (remove_unused) {
    std::vector<int> lines = report.unused_lines;
    std::sort(lines.rbegin(), lines.rend());
    for (int l : lines) doc.remove_line(l);
  }
  for (const auto& t : report.types_to_add) {
    std::istringstream words(t);
    std::string type, name, eq, blades, w;
    words >> type >> name >> eq;
    while (words >> w) blades += (blades.empty() ? "" : " ") + w;
    doc.add_type(name, blades);
  }
  for (const auto& f : report.to_add) doc.add_function(f);
}

}  // namespace gaigen::ui
