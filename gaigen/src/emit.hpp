// C++ emission: one header (the generic multivector's interface, the
// specialized types and functions, the fallbacks) and one source (the generic
// multivector's grade-part kernels), for every float type of the spec.
#pragma once
#include <string>

#include "expand.hpp"

namespace gaigen {

struct GeneratedCode {
  std::string header;   // NAME.hpp
  std::string source;   // NAME.cpp
  std::string testing;  // NAME_testing.hpp: every specialized function behind one mv signature, for tests
};

GeneratedCode emit(const Spec& spec, const Algebra& alg, const Expansion& expansion);

// Shared by the two emitters.
std::string float_namespace(const std::string& float_type);   // double -> f64
std::vector<Blade> grade_major_order(const Algebra& alg);     // the generic storage order

}  // namespace gaigen
