#include "names.hpp"

#include <algorithm>
#include <cctype>
#include <string_view>
#include <unordered_set>

#include "spec.hpp"

namespace gaigen {

namespace {

const std::unordered_set<std::string>& cpp_keywords() {
  static const std::unordered_set<std::string> words = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch", "char",
      "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr", "constinit",
      "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete", "do", "double",
      "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if",
      "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr", "operator", "or",
      "or_eq", "private", "protected", "public", "register", "reinterpret_cast", "requires", "return", "short",
      "signed", "sizeof", "static", "static_assert", "static_cast", "struct", "switch", "template", "this",
      "thread_local", "throw", "true", "try", "typedef", "typeid", "typename", "union", "unsigned", "using", "virtual",
      "void", "volatile", "wchar_t", "while", "xor", "xor_eq",
      // identifiers with special meaning, and the standard library's namespaces
      "final", "override", "import", "module", "std", "posix"};
  return words;
}

// The names the generated header and source declare, at namespace scope or
// as struct members (see docs/spec-format.md, "The generated C++").
const std::unordered_set<std::string>& generated_names() {
  static const std::unordered_set<std::string> names = [] {
    std::unordered_set<std::string> s = {
        // the algebra's namespace
        "dimension", "basis_names", "blade", "blade_names", "grade_of_blade", "grade_size", "grade_start",
        "index_in_grade", "blade_at", "fallback_site", "fallback_head", "count_fallback", "fallback_record",
        "fallback_report", "fallback_total", "reset_fallbacks", "function_entry", "impl", "f32", "f64", "write_profile",
        // a float namespace
        "F", "mv", "om", "make_om", "to_mv", "from_mv", "is_algebra_type", "algebra_type", "typed", "specialized",
        "generic", "specialized_functions", "testing", "scalar",
        // the specialized structs' members besides the coordinates
        "get", "name", "blades",
        // the testing namespace
        "entry", "entries", "om_matrix", "result_to_mv",
        // the generic source's internals
        "kernel", "product_table", "run", "constant", "map_grades", "reverse_signs", "involution_signs",
        "conjugate_signs"};
    for (const auto& f : function_table()) s.insert(f.name);
    return s;
  }();
  return names;
}

const std::unordered_set<std::string>& standard_header_macros() {
  static const std::unordered_set<std::string> names = {
#include "reserved_macros.inc"
  };
  return names;
}

// Only the algebra's namespace lives at global scope, beside these.
const std::unordered_set<std::string>& standard_header_globals() {
  static const std::unordered_set<std::string> names = {
#include "reserved_globals.inc"
  };
  return names;
}

// Whether s is one or more characters, each of which `is` accepts.
template <class Is>
bool all_of_one_or_more(std::string_view s, Is is) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [&](char c) { return is(static_cast<unsigned char>(c)); });
}
bool digits(std::string_view s) {
  return all_of_one_or_more(s, [](int c) { return std::isdigit(c) != 0; });
}
bool hex_digits(std::string_view s) {
  return all_of_one_or_more(s, [](int c) { return std::isdigit(c) || (c >= 'a' && c <= 'f'); });
}
// Drops `prefix` from s; false, s unchanged, when s does not start with it.
bool drop_prefix(std::string_view& s, std::string_view prefix) {
  if (s.substr(0, prefix.size()) != prefix) return false;
  s.remove_prefix(prefix.size());
  return true;
}

}  // namespace

// By hand rather than by std::regex, whose libstdc++ matcher recurses once a
// character and overflows the stack on a long name.
bool numbered_generated_name(std::string_view name) {
  std::string_view s = name;
  if (drop_prefix(s, "grades")) {
    if (s.empty() || s.size() % 2 != 0) return false;
    for (std::size_t i = 0; i < s.size(); i += 2)
      if (s[i] != '_' || !std::isdigit(static_cast<unsigned char>(s[i + 1]))) return false;
    return true;
  }
  if (s = name; drop_prefix(s, "grade")) return digits(s);
  if (s = name; drop_prefix(s, "call_")) return digits(s);
  if (s = name; drop_prefix(s, "synthetic_")) return hex_digits(s);
  for (std::string_view product : {"gp_", "op_", "lc_", "rc_", "sp_", "hip_"}) {
    if (s = name; !drop_prefix(s, product)) continue;
    if (s == "table") return true;
    const std::size_t sep = s.find('_');
    return sep != std::string_view::npos && digits(s.substr(0, sep)) && digits(s.substr(sep + 1));
  }
  return false;
}

std::string reserved_name_reason(const std::string& name, bool global_scope) {
  if (name.front() == '_' || name.back() == '_' || name.find("__") != std::string::npos)
    return "names that begin or end with '_' or contain '__' are reserved (for C++ and for the generated code's "
           "internals)";
  if (cpp_keywords().count(name)) return "'" + name + "' is a C++ keyword or a standard namespace";
  if (generated_names().count(name) || numbered_generated_name(name))
    return "'" + name + "' is a name the generated code declares";
  if (standard_header_macros().count(name))
    return "'" + name + "' is a macro of the standard headers the generated code includes";
  if (global_scope && standard_header_globals().count(name))
    return "'" + name + "' is a global name of the standard headers the generated code includes";
  return "";
}

}  // namespace gaigen
