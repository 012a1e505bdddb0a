// The header: the algebra's tables, the generic interface, the specialized
// types and functions, conversions, constants, fallbacks, and the two
// implementation traits that models are written against.
#include <algorithm>
#include <sstream>
#include <utility>

#include "emit.hpp"
#include "lanes.hpp"
#include "runtime_text.hpp"

namespace gaigen {

namespace {

const TypeSpec& find_type(const Expansion& e, const std::string& name) {
  for (const auto& t : e.types)
    if (t.name == name) return t;
  throw std::logic_error("no type " + name);
}

std::string slot_list(const Algebra& alg, const TypeSpec& t) {
  std::string s;
  for (const Slot& slot : t.slots) {
    std::string name = slot.identifier;
    for (char& c : name)
      if (c == '_') c = '^';
    if (slot.sign < 0) name += " (= -" + alg.blade_name(slot.blade) + ")";
    if (slot.constant) name += " = " + slot.constant->to_string();
    s += (s.empty() ? "" : ", ") + name;
  }
  return s;
}

std::string signature(const ExpandedFunction& f) {
  std::string s = f.name + (f.om_argument ? "(om, " : "(");
  for (size_t i = 0; i < f.argument_types.size(); ++i) s += (i ? ", " : "") + f.argument_types[i];
  if (f.scalar_argument) s += ", F";
  return s + ")";
}

void emit_type(std::ostringstream& o, const Algebra& alg, const TypeSpec& t) {
  o << "// " << t.name << ": " << slot_list(alg, t)
    << (t.synthetic ? "  (synthetic: a result type the spec did not declare)" : "") << "\n";
  o << "struct " << t.name << " {\n";
  std::string fields;
  for (const Slot& s : t.slots)
    if (!s.constant) fields += (fields.empty() ? "" : ", ") + s.identifier;
  if (!fields.empty()) o << "  F " << fields << ";\n";
  for (const Slot& s : t.slots)
    if (s.constant) o << "  static constexpr F " << s.identifier << " = " << s.constant->to_cpp_float() << ";\n";
  o << "  static constexpr const char* name = \"" << t.name << "\";\n";
  o << "  static constexpr unsigned blades[] = {";
  for (size_t i = 0; i < t.slots.size(); ++i) o << (i ? ", " : "") << t.slots[i].blade << "u";
  o << "};\n";
  o << "  // The coordinate of a basis blade (a bitmap, see namespace blade).\n";
  o << "  constexpr F get(unsigned blade_) const {\n    switch (blade_) {\n";
  for (const Slot& s : t.slots)
    o << "      case " << s.blade << "u: return " << (s.sign < 0 ? "-" : "") << s.identifier << ";\n";
  o << "      default: return F(0);\n    }\n  }\n};\n\n";
}

void emit_conversions(std::ostringstream& o, const TypeSpec& t) {
  unsigned grades = 0;
  for (const Slot& s : t.slots) grades |= 1u << grade_of(s.blade);
  // Only the type's grades are written, every coordinate of them (zero, then
  // the slots), and a grade is used where one of its slots is not (+ or -)
  // zero, as from_full decides, from the values rather than from memory.
  // At compile time (the generic constants) every coordinate is set, as a
  // constant expression needs.
  o << "constexpr mv to_mv(const " << t.name
    << "& x_) {\n  mv r_;\n"
       "  if (std::is_constant_evaluated()) for (F& v_ : r_.c) v_ = F(0);\n";
  for (int g = 0; grades >> g; ++g)
    if ((grades >> g) & 1u)
      o << "  for (int i_ = grade_start[" << g << "]; i_ < grade_start[" << g << "] + grade_size[" << g
        << "]; ++i_) r_.c[i_] = F(0);\n";
  for (const Slot& s : t.slots)
    o << "  r_.c[grade_start[" << grade_of(s.blade) << "] + index_in_grade[" << s.blade
      << "]] = " << (s.sign < 0 ? "-" : "") << "x_." << s.identifier << ";\n";
  for (int g = 0; grades >> g; ++g) {
    if (!((grades >> g) & 1u)) continue;
    o << "  if (";
    bool first = true;
    for (const Slot& s : t.slots)
      if (grade_of(s.blade) == g)
        o << (std::exchange(first, false) ? "" : " | ") << "(x_." << s.identifier << " != F(0))";
    o << ") r_.gu |= " << (1u << g) << "u;\n";
  }
  o << "  return r_;\n}\n";
  o << "template <> inline " << t.name << " from_mv<" << t.name << ">([[maybe_unused]] const mv& m_) {\n  " << t.name
    << " r_;\n";
  for (const Slot& s : t.slots)
    if (!s.constant)
      o << "  r_." << s.identifier << " = " << (s.sign < 0 ? "-" : "") << "m_.get(" << s.blade << "u);\n";
  o << "  return r_;\n}\n\n";
}

}  // namespace

// A statement as C++ lines.
std::vector<std::string> statement_lines(const Statement& s, const Variables& v) {
  switch (s.kind) {
    case Statement::Kind::define:
      if (s.op == Op::inverse_sqrt_abs)
        return {"const F " + v.name(s.local) + " = F(1) / std::sqrt(std::abs(" + to_cpp(s.values[0], v) + "));"};
      if (s.op == Op::over_abs) {
        const std::string x = to_cpp(s.values[0], v);
        return {"const F " + v.name(s.local) + " = " + x + " / std::abs(" + x + ");"};
      }
      return {"const F " + v.name(s.local) + " = " + (s.op == Op::reciprocal ? "F(1) / " : "") +
              to_cpp(s.values[0], v) + ";"};
    case Statement::Kind::array: {
      std::string line = "F " + s.name + "[" + std::to_string(s.values.size()) + "] = {";
      for (size_t i = 0; i < s.values.size(); ++i) line += (i ? ", " : "") + to_cpp(s.values[i], v);
      return {line + "};"};
    }
    case Statement::Kind::declare_array:
      return {"F " + s.name + "[" + std::to_string(s.size) + "];"};
    case Statement::Kind::change_basis:
      return {s.name + "(" + s.arguments[0] + ", " + s.arguments[1] + ");"};
    case Statement::Kind::exp_of_square: {
      const std::string s2 = to_cpp(s.values[0], v);
      std::vector<std::string> lines = {"F c_, sn_;",
                                        "if (" + s2 + " < F(0)) { const F alpha_ = std::sqrt(-(" + s2 +
                                            ")); c_ = std::cos(alpha_); sn_ = std::sin(alpha_) / alpha_; }",
                                        "else if (" + s2 + " > F(0)) { const F alpha_ = std::sqrt(" + s2 +
                                            "); c_ = std::cosh(alpha_); sn_ = std::sinh(alpha_) / alpha_; }",
                                        "else { c_ = F(1); sn_ = F(1); }"};
      if (s.values.size() > 1) {
        lines.push_back("const F e_ = std::exp(" + to_cpp(s.values[1], v) + ");");
        lines.push_back("c_ *= e_;");
        lines.push_back("sn_ *= e_;");
      }
      return lines;
    }
    case Statement::Kind::coefficients: {
      std::string line = "const " + s.arguments[0] + " " + v.name(s.local) + " = " + s.name + "(";
      for (size_t i = 0; i < s.values.size(); ++i) line += (i ? ", " : "") + to_cpp(s.values[i], v);
      return {line + ");"};
    }
  }
  throw std::logic_error("unknown statement kind");
}

namespace {

// Result field i as a C++ expression.
std::string result_field(const ExpandedFunction& f, size_t i) {
  const std::string value = to_cpp(f.result_fields[i], f.vars);
  if (f.result_op == Op::sqrt_abs) return "std::sqrt(std::abs(" + value + "))";
  return f.result_op == Op::abs ? "std::abs(" + value + ")" : value;
}

// Field i of the result times the common factor of every field, if any.
std::string factored_result_field(const ExpandedFunction& f, size_t i) {
  if (!f.result_factor) return result_field(f, i);
  return "(" + result_field(f, i) + ")*" + to_cpp(*f.result_factor, f.vars);
}

// With 'profiled' (gaigen --instrument), the function counts its call as
// number 'index' and shows its arguments and result to the profile.
// With `lanes` above 1, the result is computed that many fields at a time
// where the lane code is cheaper (lanes.hpp).
void emit_function(std::ostringstream& o, const Expansion& e, const ExpandedFunction& f, size_t index, bool profiled,
                   int lanes) {
  const char* names[] = {"a_", "b_"};
  o << "// " << signature(f) << " -> " << f.result_type << "  (" << info(f.kind).meaning << ", " << f.multiplications
    << " multiplications)\n";
  o << "inline " << f.result_type << " " << f.name << "(" << (f.om_argument ? "const om& M_, " : "");
  for (size_t i = 0; i < f.argument_types.size(); ++i)
    o << (i ? ", " : "") << "[[maybe_unused]] const " << f.argument_types[i] << "& " << names[i];
  if (f.scalar_argument) o << ", F s_";
  o << ") {\n";
  if (profiled) {
    o << "  profile_::call(" << index << ");\n";
    for (size_t i = 0; i < f.argument_types.size(); ++i) o << "  observe_(" << names[i] << ");\n";
  }
  std::optional<std::vector<std::string>> laned;
  if (lanes > 1 && f.result_type != "F") {
    std::vector<const TypeSpec*> arguments;
    for (const std::string& t : f.argument_types) arguments.push_back(&find_type(e, t));
    laned = laned_body(f, arguments, find_type(e, f.result_type), lanes);
  }
  if (laned) {
    for (const std::string& line : *laned) o << "  " << line << "\n";
    o << (profiled ? "  observe_(r_);\n" : "") << "  return r_;\n}\n\n";
    return;
  }
  for (const Statement& s : f.body)
    for (const std::string& line : statement_lines(s, f.vars)) o << "  " << line << "\n";
  if (f.result_type == "F") {
    o << "  return " << factored_result_field(f, 0) << ";\n";
  } else {
    o << (profiled ? "  const " + f.result_type + " r_" : "  return " + f.result_type) << "{";
    for (size_t i = 0; i < f.result_fields.size(); ++i) {
      o << (i ? ",\n      " : "") << factored_result_field(f, i);
    }
    o << "};\n";
    if (profiled) o << "  observe_(r_);\n  return r_;\n";
  }
  o << "}\n\n";
}

// Each fallback counts itself with its float type; with 'profiled', it also
// shows its generic result's blades to the profile, and returns a traced_mv
// that names its fallback record (emit_profile.cpp).
void emit_fallbacks(std::ostringstream& o, int dimension, const std::string& ftype, bool profiled) {
  // The body: count, then compute; profiled, also trace the call and its result.
  // spec: the spec's words around the argument types, as C++ string literals
  // ("\"grade\", \" 2\"" for grade2).
  auto body = [&](const std::string& name, const char* result, const std::string& call, const std::string& args,
                  const std::string& spec) {
    std::string s = "count_fallback<FALLBACK_ID_>(\"" + name + "\", \"" + ftype + "\", " + spec + "); ";
    if (!profiled) return s + "return " + call + ";";
    if (std::string(result) == "F") return s + "profile_::trace(" + spec + ", " + args + "); return " + call + ";";
    return s + "return profile_::traced(profile_::generic(" + call + "), " + spec + ", " + args + ");";
  };
  const std::string mv_result = profiled ? "traced_mv" : "mv";
  o << "// Fallbacks: any combination of types without a specialization converts to\n"
       "// the generic multivector, correctly, and is counted (see fallback_report).\n"
       "template <class T> concept algebra_type = is_algebra_type<T>::value;\n";
  int id = 0;
  auto emit_one = [&](const std::string& name, const char* result, bool binary, const std::string& params,
                      const std::string& call, int grade = -1) {
    const std::string spec = grade < 0 ? "\"" + name + "\", \"\"" : "\"grade\", \" " + std::to_string(grade) + "\"";
    std::string b = body(name, result, call, binary ? "a_, b_" : "a_", spec);
    b.replace(b.find("FALLBACK_ID_"), 12, std::to_string(id++) + (binary ? ", A_, B_" : ", A_"));
    o << (binary ? "template <algebra_type A_, algebra_type B_> " : "template <algebra_type A_> ")
      << (std::string(result) == "F" ? "F" : mv_result) << " " << name << "(" << params << ") { " << b << " }\n";
  };
  // The plain signatures, binary then unary, then the others by signature.
  for (int arity : {2, 1})
    for (const FunctionInfo& k : function_table())
      if (k.signature == Signature::plain && k.type_arguments == arity) {
        const char* result = k.returns_scalar ? "F" : "mv";
        const std::string name = k.name;
        if (arity == 2)
          emit_one(k.name, result, true, "const A_& a_, const B_& b_", name + "(to_mv(a_), to_mv(b_))");
        else
          emit_one(k.name, result, false, "const A_& a_", name + "(to_mv(a_))");
      }
  for (Signature signature : {Signature::outermorphism, Signature::scalar, Signature::grade})
    for (const FunctionInfo& k : function_table()) {
      if (k.signature != signature) continue;
      const std::string name = k.name;
      if (signature == Signature::outermorphism)
        emit_one(k.name, "mv", false, "const om& M_, const A_& a_", name + "(M_, to_mv(a_))");
      if (signature == Signature::scalar) emit_one(k.name, "mv", false, "const A_& a_, F s_", name + "(to_mv(a_), s_)");
      if (signature == Signature::grade)
        for (int g = 0; g <= dimension; ++g)
          emit_one(name + std::to_string(g), "mv", false, "const A_& a_",
                   name + "(to_mv(a_), " + std::to_string(g) + ")", g);
    }
  o << "\n";
}

std::string emit_float_namespace(const Spec& spec, const Algebra& alg, const Expansion& e, const std::string& ftype,
                                 bool profiled) {
  std::ostringstream o;
  o << "namespace " << float_namespace(ftype) << " {\n\nusing F = " << ftype << ";\n\n";
  o << emit_generic_interface(alg);
  o << "// ---- specialized types ----\n\n";
  for (const auto& t : e.types) emit_type(o, alg, t);
  o << "template <class T> struct is_algebra_type : std::false_type {};\n";
  o << "template <> struct is_algebra_type<mv> : std::true_type {};\n";
  for (const auto& t : e.types) o << "template <> struct is_algebra_type<" << t.name << "> : std::true_type {};\n";
  o << "\n// ---- conversions: specialized -> generic, and generic -> specialized (the\n"
       "// coordinates of the target's blades; constant coordinates are not checked) ----\n\n";
  o << "template <class T> T from_mv(const mv& m);\n\n";
  o << "#if defined(__GNUC__) && !defined(__clang__)\n#pragma GCC diagnostic push\n"
       "#pragma GCC diagnostic ignored \"-Wmaybe-uninitialized\"   // to_mv sets the type's grades only; the others "
       "are never read\n"
       "#pragma GCC diagnostic ignored \"-Wuninitialized\"\n#endif\n";
  for (const auto& t : e.types) emit_conversions(o, t);
  o << "#if defined(__GNUC__) && !defined(__clang__)\n#pragma GCC diagnostic pop\n#endif\n";
  o << "template <class T_> requires requires { T_::blades; } mv::operator T_() const {\n"
       "  const T_ r_ = from_mv<T_>(*this);\n"
       "  const mv back_ = to_mv(r_);\n"
       "  for (unsigned b_ = 0; b_ < "
    << alg.size()
    << "u; ++b_) {\n"
       "    const F x_ = get(b_), y_ = back_.get(b_);\n"
       "    if (x_ != y_ && (x_ == x_ || y_ == y_)) { count_fallback<-1, T_>(\"lossy\", \""
    << ftype
    << "\", \"lossy\", \"\"); break; }   // NaN == NaN here\n"
       "  }\n"
       "  return r_;\n"
       "}\n\n";
  if (profiled) o << emit_profile_record(alg, e, ftype);
  o << "// I I = 0 (normalize's dual-number square root), and the blade of log(-1) (0: none)\n"
       "inline constexpr bool null_pseudoscalar_ = "
    << (null_pseudoscalar(alg) ? "true" : "false")
    << ";\n"
       "inline constexpr unsigned pi_plane_ = "
    << pi_plane(alg) << "u;\n";
  o << runtime_text::bivector_exp << runtime_text::versor_log;
  o << "// ---- specialized functions ----\n\n";
  if (spec.lanes > 1) o << lane_types(spec.lanes);
  for (size_t i = 0; i < e.functions.size(); ++i) emit_function(o, e, e.functions[i], i, profiled, spec.lanes);
  for (const auto& note : e.not_specialized) o << "// Not specialized: " << note << "\n";
  emit_fallbacks(o, alg.dimension(), ftype, profiled);
  o << "// ---- what was generated: the specialized functions, listable ----\n\n";
  o << "inline constexpr function_entry specialized_functions[] = {\n";
  for (const auto& f : e.functions) o << "    {\"" << signature(f) << "\", \"" << f.result_type << "\"},\n";
  if (e.functions.empty()) o << "    {\"\", \"\"},\n";
  o << "};\n\n";
  if (profiled) o << emit_profile_writer(alg, e, ftype);
  // The generic source (NAME.cpp) uses neither the constants nor the traits:
  // it does not see them, so that no constant's name can meet its locals.
  o << "#ifndef GAIGEN_GENERIC_SOURCE_\n";
  o << "\n// ---- constants ----\n\n";
  for (const auto& c : spec.constants) {
    std::string type;
    for (const auto& [name, t] : e.constant_types)
      if (name == c.name) type = t;
    const TypeSpec& t = find_type(e, type);
    o << "inline constexpr " << type << " " << c.name << "{";
    bool first = true;
    for (const Slot& s : t.slots) {
      if (s.constant) continue;
      Rational v = c.value.count(s.blade) ? c.value.at(s.blade) * Rational(s.sign) : Rational(0);
      o << (first ? "" : ", ") << v.to_cpp_float();
      first = false;
    }
    o << "};\n";
  }
  o << "\n// ---- the two implementations, as traits a model is written against ----\n\n";
  o << "// The specialized structs under their spec names, in both traits: build a\n"
       "// value as Impl::from(typename Impl::typed::normalizedPoint{...}).\n";
  o << "struct typed {\n";
  for (const auto& t : e.types) o << "  using " << t.name << " = " << float_namespace(ftype) << "::" << t.name << ";\n";
  o << "};\n\n";
  o << "// Every type is itself; constants are the specialized constants.\n";
  o << "struct specialized {\n  using F = " << ftype
    << ";\n  static constexpr const char* name = \"specialized\";\n  using typed = " << float_namespace(ftype)
    << "::typed;\n";
  for (const auto& t : e.types) o << "  using " << t.name << " = " << float_namespace(ftype) << "::" << t.name << ";\n";
  o << "  template <class T_> static const T_& from(const T_& x_) { return x_; }\n";
  o << "  using om = " << float_namespace(ftype) << "::om;\n  static om make_om(const F (&m_)[" << alg.dimension()
    << "][" << alg.dimension() << "]) { return " << float_namespace(ftype) << "::make_om(m_); }\n";
  for (const auto& c : spec.constants)
    o << "  static constexpr const auto& " << c.name << "() { return " << float_namespace(ftype) << "::" << c.name
      << "; }\n";
  o << "};\n\n";
  o << "// Every type is the generic multivector, as in the 2003 Gaigen.\n";
  o << "struct generic {\n  using F = " << ftype
    << ";\n  static constexpr const char* name = \"generic\";\n  using typed = " << float_namespace(ftype)
    << "::typed;\n";
  for (const auto& t : e.types) o << "  using " << t.name << " = mv;\n";
  o << "  template <class T_> static mv from(const T_& x_) { return to_mv(x_); }\n";
  o << "  using om = " << float_namespace(ftype) << "::om;\n  static om make_om(const F (&m_)[" << alg.dimension()
    << "][" << alg.dimension() << "]) { return " << float_namespace(ftype) << "::make_om(m_); }\n";
  for (const auto& c : spec.constants)
    o << "  static const mv& " << c.name << "() { static constexpr mv value_ = to_mv(" << float_namespace(ftype)
      << "::" << c.name << "); return value_; }\n";
  o << "};\n";
  o << "#endif  // GAIGEN_GENERIC_SOURCE_\n\n";
  o << "}  // namespace " << float_namespace(ftype) << "\n\n";
  return o.str();
}

std::string emit_tables(const Algebra& alg) {
  std::ostringstream o;
  int n = alg.dimension();
  std::vector<Blade> order = grade_major_order(alg);
  o << "inline constexpr int dimension = " << n << ";\n";
  o << "inline constexpr const char* basis_names[] = {";
  for (int i = 0; i < n; ++i) o << (i ? ", " : "") << "\"" << alg.basis_names()[i] << "\"";
  o << "};\n";
  o << "// The basis blades as bitmaps: bit i set = basis vector i is a factor.\nnamespace blade {\n";
  for (Blade b : order) o << "inline constexpr unsigned " << alg.blade_identifier(b) << " = " << b << "u;\n";
  o << "}  // namespace blade\n";
  o << "inline constexpr const char* blade_names[] = {";
  for (Blade b = 0; b < alg.size(); ++b) o << (b ? ", " : "") << "\"" << alg.blade_name(b) << "\"";
  o << "};\n";
  auto table = [&](const char* name, auto value, size_t count) {
    o << "inline constexpr int " << name << "[] = {";
    for (size_t i = 0; i < count; ++i) o << (i ? ", " : "") << value(i);
    o << "};\n";
  };
  table(
      "grade_of_blade", [&](size_t b) { return grade_of(Blade(b)); }, alg.size());
  table(
      "grade_size", [&](size_t g) { return int(alg.blades_of_grade(int(g)).size()); }, n + 1);
  table(
      "grade_start",
      [&](size_t g) {
        int s = 0;
        for (size_t h = 0; h < g; ++h) s += int(alg.blades_of_grade(int(h)).size());
        return s;
      },
      n + 1);
  table(
      "index_in_grade",
      [&](size_t b) {
        auto same = alg.blades_of_grade(grade_of(Blade(b)));
        return int(std::find(same.begin(), same.end(), Blade(b)) - same.begin());
      },
      alg.size());
  table(
      "blade_at", [&](size_t i) { return int(order[i]); }, alg.size());
  o << "\n";
  return o.str();
}

std::string emit_testing(const Spec& spec, const Expansion& e) {
  std::ostringstream o;
  o << "// Generated by gaigen from " << spec.file
    << ": every specialized function behind one\n"
       "// signature on generic multivectors, so tests can run them all against a reference.\n"
       "#pragma once\n#include \""
    << spec.name << ".hpp\"\n\n";
  for (const auto& ftype : spec.float_types) {
    std::string ns = spec.name + "::" + float_namespace(ftype) + "::testing";
    const std::string types =
        "::" + spec.name + "::" + float_namespace(ftype) + "::";  // qualified: 'entry' here is the struct below
    o << "namespace " << ns << " {\n\n";
    o << "inline mv result_to_mv(F x_) { return mv(x_); }\ntemplate <class T_> mv result_to_mv(const T_& x_) { return "
         "to_mv(x_); }\n";
    o << "// The linear map that apply_om entries apply: m[i][j] = coordinate i of f(e_j).\n";
    o << "inline F om_matrix[" << spec.basis.size() << "][" << spec.basis.size() << "] = {};\n";
    o << "// Each call restricts args[i] to its specialized type (setting constant\n"
         "// coordinates), stores that back, and returns the function's value.\n";
    o << "struct entry {\n  const char* kind;\n  int grade;\n  const char* signature;\n  int arity;\n  bool "
         "scalar_argument;\n"
         "  const unsigned* blades[2];\n  int blade_count[2];\n  mv (*call)(mv*, F);\n};\n\n";
    for (size_t i = 0; i < e.functions.size(); ++i) {
      const auto& f = e.functions[i];
      o << "inline mv call_" << i << "(mv* args_, [[maybe_unused]] F s_) {\n";
      const char* names[] = {"a_", "b_"};
      for (size_t k = 0; k < f.argument_types.size(); ++k)
        o << "  const auto " << names[k] << " = from_mv<" << types << f.argument_types[k] << ">(args_[" << k
          << "]);\n  args_[" << k << "] = to_mv(" << names[k] << ");\n";
      o << "  return result_to_mv(" << f.name << "(" << (f.om_argument ? "make_om(om_matrix), " : "") << "a_"
        << (f.argument_types.size() > 1 ? ", b_" : "") << (f.scalar_argument ? ", s_" : "") << "));\n}\n";
    }
    o << "\ninline constexpr entry entries[] = {\n";
    for (size_t i = 0; i < e.functions.size(); ++i) {
      const auto& f = e.functions[i];
      std::string b0 = types + f.argument_types[0],
                  b1 = types + (f.argument_types.size() > 1 ? f.argument_types[1] : f.argument_types[0]);
      o << "    {\"" << info(f.kind).name << "\", " << f.grade << ", \"" << signature(f) << "\", "
        << f.argument_types.size() << ", " << (f.scalar_argument ? "true" : "false") << ", {" << b0 << "::blades, "
        << b1 << "::blades}, {int(std::size(" << b0 << "::blades)), int(std::size(" << b1 << "::blades))}, call_" << i
        << "},\n";
    }
    o << "};\n\n}  // namespace " << ns << "\n\n";
  }
  return o.str();
}

}  // namespace

GeneratedCode emit(const Spec& spec, const Algebra& alg, const Expansion& e, const EmitOptions& options) {
  GeneratedCode out;
  std::string banner = "// Generated by gaigen from " + spec.file + ". Do not edit: edit the spec.\n";
  std::ostringstream h;
  h << banner << "// Algebra " << spec.name << ": basis ";
  for (const auto& b : spec.basis) h << b << " ";
  h << "\n// Metric (entries not listed are 0):";
  for (int i = 0; i < alg.dimension(); ++i)
    for (int j = i; j < alg.dimension(); ++j)
      if (!alg.metric(i, j).is_zero())
        h << " " << spec.basis[i] << "." << spec.basis[j] << "=" << alg.metric(i, j).to_string();
  h << "\n#pragma once\n#include <algorithm>\n#include <atomic>\n#include <cmath>\n#include <complex>\n#include "
       "<cstdint>\n#include <limits>\n#include <stdexcept>\n#include <string>\n#include <type_traits>\n#include "
       "<vector>\n";
  if (spec.lanes > 1) h << "#include <cstring>\n";
  if (options.instrument)
    h << "#include <array>\n#include <cstdio>\n#include <cstdlib>\n#include <fstream>\n#include <map>\n#include "
         "<mutex>\n#include <ostream>\n";
  h << "\nnamespace " << spec.name << " {\n\n" << emit_tables(alg) << runtime_text::ratio << runtime_text::fallbacks;
  if (options.instrument) h << emit_profile_runtime(spec);
  for (const auto& ftype : spec.float_types) h << emit_float_namespace(spec, alg, e, ftype, options.instrument);
  if (options.instrument) h << emit_profile_file_writer(spec);
  h << "#ifndef GAIGEN_GENERIC_SOURCE_\n// The implementations by float type: " << spec.name
    << "::impl<double>::specialized, ...\n";
  h << "template <class F> struct impl;\n";
  for (const auto& ftype : spec.float_types)
    h << "template <> struct impl<" << ftype << "> {\n  using specialized = " << float_namespace(ftype)
      << "::specialized;\n  using generic = " << float_namespace(ftype) << "::generic;\n};\n";
  h << "#endif  // GAIGEN_GENERIC_SOURCE_\n";
  h << "\n}  // namespace " << spec.name << "\n";
  out.header = h.str();

  std::ostringstream s;
  s << banner << "#define GAIGEN_GENERIC_SOURCE_   // the header without the constants and traits\n#include \""
    << spec.name << ".hpp\"\n\n#include <limits>\n#include <stdexcept>\n#include <utility>\n\n";
  std::string body = emit_generic_source(alg);
  for (const auto& ftype : spec.float_types)
    s << "namespace " << spec.name << "::" << float_namespace(ftype) << " {\n\n"
      << body << "\n}  // namespace " << spec.name << "::" << float_namespace(ftype) << "\n\n";
  out.source = s.str();
  out.testing = emit_testing(spec, e);
  return out;
}

}  // namespace gaigen
