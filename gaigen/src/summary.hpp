// The human-readable summary of a generated algebra: types, functions, sizes.
#pragma once
#include <string>

#include "emit.hpp"

namespace gaigen {
std::string summary(const Spec& spec, const Algebra& alg, const Expansion& e, const GeneratedCode& code);
}
