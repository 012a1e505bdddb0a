// The instrumentation of a profiling build (gaigen --instrument), after the
// paper's section 5.2: every specialized function counts its calls and
// watches its argument and result coordinates, every fallback records the
// grades and blades of its generic result, and at exit the algebra writes a
// profile (docs/profile-format.md) that gaigen --profile reads back. Without
// --instrument none of this is emitted.
#include <sstream>

#include "emit.hpp"

namespace gaigen {

std::string function_spec_line(const ExpandedFunction& f) {
  std::string s = info(f.kind).name;
  for (const auto& t : f.argument_types) s += " " + t;
  if (f.grade >= 0) s += " " + std::to_string(f.grade);
  return s;
}

// In the algebra's namespace: one record per thread, merged at thread exit,
// and the writer, which runs at exit after the main thread's records merge.
std::string emit_profile_runtime(const Spec& spec) {
  std::ostringstream o;
  o << "// ---- profiling (gaigen --instrument) ----\n\n"
       "inline constexpr const char* profile_algebra_ = \""
    << spec.name
    << "\";\n"
       "inline constexpr const char* profile_generator_ = \""
    << generator_version
    << "\";\n"
       "inline constexpr const char* profile_spec_hash_ = \""
    << spec.hash
    << "\";\n"
       "void write_profile(std::ostream& out);\n"
       "bool profile_used_();\n"
       "// Writes the profile at exit: to $GAIGEN_PROFILE_OUT ({algebra} there is\n"
       "// replaced by the algebra's name), else to NAME.profile, if the run used\n"
       "// the algebra at all.\n"
       "struct profile_writer_ {\n"
       "  ~profile_writer_() {\n"
       "    if (!profile_used_()) return;\n"
       "    const char* env = std::getenv(\"GAIGEN_PROFILE_OUT\");\n"
       "    std::string path = env && *env ? env : std::string(profile_algebra_) + \".profile\";\n"
       "    for (size_t at; (at = path.find(\"{algebra}\")) != std::string::npos;) path.replace(at, 9, "
       "profile_algebra_);\n"
       "    std::ofstream out(path);\n"
       "    write_profile(out);\n"
       "    if (!out) std::fprintf(stderr, \"%s: cannot write the profile %s\\n\", profile_algebra_, path.c_str());\n"
       "  }\n"
       "};\n"
       "// The fallbacks of a profiling build, each a record with an id: a fallback's\n"
       "// result carries its record's id (traced_mv), so that a fallback taking it\n"
       "// names it as '@ID', and gaigen --profile specializes a chain of calls in one\n"
       "// round. Keyed by float type, function and, per argument, its type's name or\n"
       "// (for a traced argument) its origin.\n"
       "struct trace_record_ {\n"
       "  std::uint32_t id;\n"
       "  std::string float_type, spec_line;   // \"gp @3 rotor\", \"grade @7 1\"\n"
       "  std::atomic<std::uint64_t> count{0};\n"
       "};\n"
       "using trace_key_ = std::array<std::uintptr_t, 7>;   // spec word, spec tail, float type, 2 type names, 2 "
       "origins\n"
       "struct trace_registry_ {\n"
       "  std::mutex mutex;\n"
       "  std::map<trace_key_, trace_record_*> records;\n"
       "};\n"
       "// Never destroyed: the writer reads it at exit.\n"
       "inline trace_registry_& trace_registry() { static trace_registry_& r = *new trace_registry_; return r; }\n"
       "inline trace_record_& trace_record(const trace_key_& key, const char* float_type, const std::string& "
       "spec_line) {\n"
       "  thread_local std::map<trace_key_, trace_record_*> cache;\n"
       "  if (auto it = cache.find(key); it != cache.end()) return *it->second;\n"
       "  trace_registry_& r = trace_registry();\n"
       "  std::lock_guard<std::mutex> lock(r.mutex);\n"
       "  trace_record_*& record = r.records[key];\n"
       "  if (!record) record = new trace_record_{std::uint32_t(r.records.size()), float_type, spec_line};\n"
       "  return *(cache[key] = record);\n"
       "}\n"
       "template <class Record> class per_thread_ {\n"
       " public:\n"
       "  static Record& local() { thread_local holder h; return h.record; }\n"
       "  // The records of the threads that have ended, and of this one while it runs.\n"
       "  static Record total() {\n"
       "    std::lock_guard<std::mutex> lock(mutex());\n"
       "    Record r = merged();\n"
       "    if (alive()) r.merge(local());\n"
       "    return r;\n"
       "  }\n"
       " private:\n"
       "  struct holder {\n"
       "    Record record;\n"
       "    holder() { static profile_writer_ writer; alive() = true; }\n"
       "    ~holder() { std::lock_guard<std::mutex> lock(mutex()); merged().merge(record); alive() = false; }\n"
       "  };\n"
       "  // Whether this thread's holder exists (a plain flag: readable after the\n"
       "  // holder is gone, when the writer runs at exit).\n"
       "  static bool& alive() { thread_local bool a = false; return a; }\n"
       "  // Never destroyed, so that the writer finds them at exit in any order.\n"
       "  static std::mutex& mutex() { static std::mutex& m = *new std::mutex; return m; }\n"
       "  static Record& merged() { static Record& r = *new Record; return r; }\n"
       "};\n\n";
  return o.str();
}

// In a float namespace, after the types: the record, and the observers that
// the instrumented functions call.
std::string emit_profile_record(const Algebra& alg, const Expansion& e, const std::string& ftype) {
  size_t coordinates = 0;
  for (const auto& t : e.types)
    for (const Slot& s : t.slots) coordinates += !s.constant;
  const size_t words = (alg.size() + 63) / 64;
  std::ostringstream o;
  o << "namespace profile_ {\n"
       "inline constexpr const char* float_name = \""
    << ftype
    << "\";\n"
       "inline constexpr std::size_t function_count = "
    << e.functions.size() << ", coordinate_count = " << coordinates
    << ";\n"
       "struct record {\n"
       "  std::uint64_t calls[function_count + 1] = {};\n"
       "  std::uint64_t seen[coordinate_count + 1] = {};\n"
       "  bool varying[coordinate_count + 1] = {};\n"
       "  F value[coordinate_count + 1] = {};\n"
       "  std::map<std::array<std::uint64_t, "
    << words
    << ">, std::uint64_t> generic;   // blades used -> count\n"
       "  void see(std::size_t k, F v) {\n"
       "    if (seen[k]++ == 0) value[k] = v;\n"
       "    else if (!(v == value[k])) varying[k] = true;\n"
       "  }\n"
       "  void merge(const record& o) {\n"
       "    for (std::size_t i = 0; i < function_count; ++i) calls[i] += o.calls[i];\n"
       "    for (std::size_t k = 0; k < coordinate_count; ++k) {\n"
       "      if (!o.seen[k]) continue;\n"
       "      varying[k] = varying[k] || o.varying[k] || (seen[k] && !(value[k] == o.value[k]));\n"
       "      if (!seen[k]) value[k] = o.value[k];\n"
       "      seen[k] += o.seen[k];\n"
       "    }\n"
       "    for (const auto& [blades, count] : o.generic) generic[blades] += count;\n"
       "  }\n"
       "};\n"
       "inline record& local() { return per_thread_<record>::local(); }\n"
       "inline void call(std::size_t i) { ++local().calls[i]; }\n"
       "// The generic result of a fallback: which blades it uses.\n"
       "inline mv generic(const mv& m) {\n"
       "  std::array<std::uint64_t, "
    << words
    << "> used{};\n"
       "  for (unsigned b = 0; b < "
    << alg.size()
    << "u; ++b) if (m.get(b) != F(0)) used[b / 64] |= std::uint64_t(1) << (b % 64);\n"
       "  ++local().generic[used];\n"
       "  return m;\n"
       "}\n"
       "}  // namespace profile_\n"
       "// A fallback's result in a profiling build: the generic multivector and the\n"
       "// id of the fallback record that made it (see trace_record).\n"
       "struct traced_mv : mv {\n"
       "  std::uint32_t origin_ = 0;\n"
       "};\n"
       "template <> struct is_algebra_type<traced_mv> : std::true_type {};\n"
       "namespace profile_ {\n"
       "template <class T_> std::uintptr_t key_name(const T_&) { return std::is_same_v<T_, traced_mv> ? 0 : "
       "reinterpret_cast<std::uintptr_t>(T_::name); }\n"
       "template <class T_> std::uintptr_t key_origin(const T_& x_) {\n"
       "  if constexpr (std::is_same_v<T_, traced_mv>) return x_.origin_; else return 0;\n"
       "}\n"
       "template <class T_> std::string spec_word_of(const T_& x_) {\n"
       "  if constexpr (std::is_same_v<T_, traced_mv>) return \"@\" + std::to_string(x_.origin_); else return "
       "T_::name;\n"
       "}\n"
       "// Counts a fallback on these arguments, the spec's words for it around them\n"
       "// (\"gp\" and \"\", \"grade\" and \" 2\"); its id.\n"
       "template <class... A_> std::uint32_t trace(const char* spec_word, const char* spec_tail, const A_&... a_) {\n"
       "  const trace_key_ key{reinterpret_cast<std::uintptr_t>(spec_word), "
       "reinterpret_cast<std::uintptr_t>(spec_tail), "
    << "reinterpret_cast<std::uintptr_t>(float_name), key_name(a_)..., key_origin(a_)...};\n"
       "  trace_record_* record = nullptr;\n"
       "  record = &trace_record(key, float_name, [&] { std::string s = spec_word; ((s += \" \" + spec_word_of(a_)), "
       "...); return s + spec_tail; }());\n"
       "  record->count.fetch_add(1, std::memory_order_relaxed);\n"
       "  return record->id;\n"
       "}\n"
       "template <class... A_> traced_mv traced(const mv& result, const char* spec_word, const char* spec_tail, const "
       "A_&... a_) {\n"
       "  return traced_mv{result, trace(spec_word, spec_tail, a_...)};\n"
       "}\n"
       "}  // namespace profile_\n";
  size_t k = 0;
  for (const auto& t : e.types) {
    o << "inline void observe_([[maybe_unused]] const " << t.name
      << "& x_) {\n  [[maybe_unused]] auto& r_ = profile_::local();\n";
    for (const Slot& s : t.slots)
      if (!s.constant) o << "  r_.see(" << k++ << ", x_." << s.identifier << ");\n";
    o << "}\n";
  }
  o << "\n";
  return o.str();
}

// In a float namespace, at its end: this float type's part of the profile.
std::string emit_profile_writer(const Algebra& alg, const Expansion& e, const std::string& ftype) {
  std::ostringstream o;
  o << "namespace profile_ {\n"
       "inline constexpr const char* function_specs[] = {";
  for (const auto& f : e.functions) o << "\"" << function_spec_line(f) << "\", ";
  o << "\"\"};\n"
       "inline constexpr const char* coordinate_names[] = {";
  for (const auto& t : e.types)
    for (const Slot& s : t.slots)
      if (!s.constant) o << "\"" << t.name << " " << s.identifier << "\", ";
  o << "\"\"};\n"
       "inline constexpr const char* blade_names_[] = {";
  for (Blade b = 0; b < alg.size(); ++b) o << "\"" << alg.blade_name(b) << "\", ";
  o << "\"\"};\n"
       "inline bool used() {\n"
       "  const record r = per_thread_<record>::total();\n"
       "  for (std::size_t i = 0; i < function_count; ++i) if (r.calls[i]) return true;\n"
       "  return !r.generic.empty();\n"
       "}\n"
       "inline void write(std::ostream& out) {\n"
       "  const record r = per_thread_<record>::total();\n"
       "  const char* ftype = \""
    << ftype
    << "\";\n"
       "  std::vector<std::pair<std::uint64_t, std::string>> called, generics;\n"
       "  for (std::size_t i = 0; i < function_count; ++i)\n"
       "    if (r.calls[i]) called.push_back({r.calls[i], function_specs[i]});\n"
       "  std::stable_sort(called.begin(), called.end(), [](const auto& x, const auto& y) { return x.first > y.first; "
       "});\n"
       "  for (const auto& [count, f] : called) out << \"called \" << count << \" \" << ftype << \" \" << f << "
       "\"\\n\";\n"
       "  for (std::size_t i = 0; i < function_count; ++i)\n"
       "    if (!r.calls[i]) out << \"uncalled \" << ftype << \" \" << function_specs[i] << \"\\n\";\n"
       "  for (const auto& [used, count] : r.generic) {\n"
       "    std::string blades;\n"
       "    for (unsigned b = 0; b < "
    << alg.size()
    << "u; ++b)\n"
       "      if (used[b / 64] >> (b % 64) & 1) blades += std::string(blades.empty() ? \"\" : \" \") + "
       "blade_names_[b];\n"
       "    generics.push_back({count, blades});\n"
       "  }\n"
       "  std::stable_sort(generics.begin(), generics.end(), [](const auto& x, const auto& y) { return x.first > "
       "y.first; });\n"
       "  for (const auto& [count, blades] : generics) out << \"generic \" << count << \" \" << ftype << \" \" << "
       "(blades.empty() ? \"none\" : blades) << \"\\n\";\n"
       "  for (std::size_t k = 0; k < coordinate_count; ++k) {\n"
       "    if (!r.seen[k] || r.varying[k]) continue;\n"
       "    if (r.value[k] == F(0)) out << \"zero \" << r.seen[k] << \" \" << ftype << \" \" << coordinate_names[k] << "
       "\"\\n\";\n"
       "    else out << \"same \" << r.seen[k] << \" \" << ftype << \" \" << coordinate_names[k] << \" \" << "
       "std::hexfloat << r.value[k] << std::defaultfloat << \"\\n\";\n"
       "  }\n"
       "}\n"
       "}  // namespace profile_\n\n";
  return o.str();
}

// After the float namespaces: the whole profile.
std::string emit_profile_file_writer(const Spec& spec) {
  std::ostringstream o;
  o << "inline bool profile_used_() {\n  return fallback_total() > 0";
  for (const auto& f : spec.float_types) o << " || " << float_namespace(f) << "::profile_::used()";
  o << ";\n}\n"
       "inline void write_profile(std::ostream& out) {\n"
       "  out << \"gaigen-profile 2\\nalgebra \" << profile_algebra_ << \"\\ngenerator \" << profile_generator_\n"
       "      << \"\\nspec-hash \" << profile_spec_hash_ << \"\\n\";\n"
       "  std::vector<const trace_record_*> fallbacks;\n"
       "  {\n"
       "    std::lock_guard<std::mutex> lock(trace_registry().mutex);\n"
       "    for (const auto& [key, record] : trace_registry().records) fallbacks.push_back(record);\n"
       "  }\n"
       "  std::stable_sort(fallbacks.begin(), fallbacks.end(), [](const auto* x, const auto* y) {\n"
       "    return x->count > y->count || (x->count == y->count && x->id < y->id);\n"
       "  });\n"
       "  for (const auto* f : fallbacks)\n"
       "    out << \"fallback \" << f->count << \" \" << f->float_type << \" @\" << f->id << \" \" << f->spec_line << "
       "\"\\n\";\n"
       "  for (const auto& f : fallback_report())\n"
       "    if (f.count && f.function == std::string(\"lossy\")) out << \"lossy \" << f.count << \" \" << f.float_type "
       "<< \" \" << f.arguments << \"\\n\";\n";
  for (const auto& f : spec.float_types) o << "  " << float_namespace(f) << "::profile_::write(out);\n";
  o << "  // Once for all float types; none on mv, which no spec names, nor on another\n"
       "  // fallback's result (@ID), whose type gaigen --profile works out.\n"
       "  std::vector<std::string> suggested;\n"
       "  for (const auto* f : fallbacks)\n"
       "    if ((\" \" + f->spec_line + \" \").find(\" mv \") == std::string::npos && f->spec_line.find('@') == "
       "std::string::npos &&\n"
       "        std::find(suggested.begin(), suggested.end(), f->spec_line) == suggested.end()) "
       "suggested.push_back(f->spec_line);\n"
       "  for (const auto& line : suggested) out << \"suggest function \" << line << \"\\n\";\n"
       "  out << \"end\\n\";\n"
       "}\n\n";
  return o.str();
}

}  // namespace gaigen
