// Fixed runtime code of every generated header (the algebra's namespace): the
// fallback counters (count_fallback, fallback_report) and function_entry, the
// row of the specialized_functions listing. Embedded as ratio.hpp is.
#pragma once
#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

// gaigen-embed-begin
// Fallback counting: every generic fallback is a site with a counter, linked
// into one list at its first use, so a profile can list what to specialize.
struct fallback_site {
  const char* function;
  const char* float_type;
  std::string arguments;  // "normalizedPoint, line"
  std::string spec_line;  // the spec's words for it: "gp normalizedPoint line", "grade rotor 2"
  std::atomic<std::uint64_t> count{0};
  const fallback_site* next = nullptr;
  fallback_site(const char* f, const char* ftype, const char* spec_word, const char* spec_tail,
                const std::vector<std::string>& types);
};
inline std::atomic<const fallback_site*> fallback_head{nullptr};
// spec_word and spec_tail: the spec's words around the argument types ("grade"
// and " 2" for grade2, the function's name and "" for the others).
inline fallback_site::fallback_site(const char* f, const char* ftype, const char* spec_word, const char* spec_tail,
                                    const std::vector<std::string>& types)
    : function(f), float_type(ftype), spec_line(spec_word) {
  for (const auto& t : types) {
    arguments += (arguments.empty() ? "" : ", ") + t;
    spec_line += " " + t;
  }
  spec_line += spec_tail;
  const fallback_site* head = fallback_head.load();
  do {
    next = head;
  } while (!fallback_head.compare_exchange_weak(head, this));
}
template <int Function, class... A>
void count_fallback(const char* function, const char* float_type, const char* spec_word, const char* spec_tail) {
  // Never destroyed: a profile written at exit still reads every site.
  static fallback_site& site =
      *new fallback_site(function, float_type, spec_word, spec_tail, {std::string(A::name)...});
  site.count.fetch_add(1, std::memory_order_relaxed);
}
struct fallback_record {
  std::string function, arguments;
  std::uint64_t count;
  std::string float_type, spec_line;
};
// The fallbacks taken so far, in any float type, with their counts.
inline std::vector<fallback_record> fallback_report() {
  std::vector<fallback_record> out;
  for (const fallback_site* s = fallback_head.load(); s; s = s->next)
    out.push_back({s->function, s->arguments, s->count.load(), s->float_type, s->spec_line});
  return out;
}
inline std::uint64_t fallback_total() {
  std::uint64_t n = 0;
  for (const auto& r : fallback_report()) n += r.count;
  return n;
}
inline void reset_fallbacks() {
  for (const fallback_site* s = fallback_head.load(); s; s = s->next) const_cast<fallback_site*>(s)->count = 0;
}

struct function_entry {
  const char* signature;
  const char* result;
};

// gaigen-embed-end
