// Which user names the generated C++ can take: every accepted spec must
// generate code that compiles without warnings, so a name may not be a C++
// keyword, a name the generated code declares, or a macro or global name of
// the standard headers it includes.
#pragma once
#include <string>

namespace gaigen {

// Why NAME cannot name an algebra, basis vector, type or constant, or "" if it can.
std::string reserved_name_reason(const std::string& name);

}  // namespace gaigen
