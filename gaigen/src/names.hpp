// Which user names the generated C++ can take: every accepted spec must
// generate code that compiles without warnings, so a name may not be a C++
// keyword, a name the generated code declares, or a macro of the standard
// headers it includes (nor, for the algebra's namespace, a global name).
#pragma once
#include <string>

namespace gaigen {

// Why NAME cannot name an algebra (global_scope), basis vector, type or
// constant, or "" if it can.
std::string reserved_name_reason(const std::string& name, bool global_scope = false);

}  // namespace gaigen
