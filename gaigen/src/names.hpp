// Which user names the generated C++ can take: every accepted spec must
// generate code that compiles without warnings, so a name may not be a C++
// keyword, a name the generated code declares, or a macro of the standard
// headers it includes (nor, for the algebra's namespace, a global name).
#pragma once
#include <string>
#include <string_view>

namespace gaigen {

// Why NAME cannot name an algebra (global_scope), basis vector, type or
// constant, or "" if it can.
std::string reserved_name_reason(const std::string& name, bool global_scope = false);

// Whether NAME is one of the numbered names the generated code declares
// (grade<N>, call_<N>, <product>_<N>_<N>, <product>_table, synthetic_<hex>,
// grades_<d>[_<d>...]), in time and stack linear in its length whatever it is.
bool numbered_generated_name(std::string_view name);

}  // namespace gaigen
