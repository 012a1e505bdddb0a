// Profile-guided regeneration (the paper's section 5.2): profiles written by
// a profiling build (gaigen --instrument, docs/profile-format.md) are read
// back and change what the spec asks for.
#pragma once
#include <string>
#include <vector>

#include "spec.hpp"

namespace gaigen {

// Adds to the spec a function for every fallback the profiles record (and
// the synthetic types those name). With only_used, the spec's own functions
// are kept only if some profile saw them called. Several profiles merge. A
// bad profile is a SpecError at "profile:line:column".
void apply_profiles(Spec& spec, const std::vector<std::string>& profile_paths, bool only_used);

}  // namespace gaigen
