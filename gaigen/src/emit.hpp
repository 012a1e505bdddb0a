// C++ emission: one header (the generic multivector's interface, the
// specialized types and functions, the fallbacks) and one source (the generic
// multivector's grade-part kernels), for every float type of the spec.
#pragma once
#include <string>

#include "expand.hpp"
#include "version.hpp"

namespace gaigen {

struct GeneratedCode {
  std::string header;   // NAME.hpp
  std::string source;   // NAME.cpp
  std::string testing;  // NAME_testing.hpp: every specialized function behind one mv signature, for tests
};

struct EmitOptions {
  bool instrument = false;   // a profiling build: counters and observers (emit_profile.cpp)
};

GeneratedCode emit(const Spec& spec, const Algebra& alg, const Expansion& expansion, const EmitOptions& options = {});

// Shared by the two emitters.
std::string float_namespace(const std::string& float_type);   // double -> f64
std::vector<Blade> grade_major_order(const Algebra& alg);     // the generic storage order

// The instrumentation of a profiling build (emit_profile.cpp).
std::string function_spec_line(const ExpandedFunction& f);    // "gp vector vector", "grade rotor 2"
std::string emit_profile_runtime(const Spec& spec);
std::string emit_profile_record(const Algebra& alg, const Expansion& e, const std::string& float_type);
std::string emit_profile_writer(const Algebra& alg, const Expansion& e, const std::string& float_type);
std::string emit_profile_file_writer(const Spec& spec);

}  // namespace gaigen
