// Lane emission (the spec's `lanes N`): a specialized function's polynomials,
// its result fields and its runs of intermediate definitions, computed N
// coordinates at a time in GCC/Clang vector extensions, from the same
// ExpandedFunction the scalar emitter prints. Each group of N consecutive
// fields is a sum of columns; a column holds one term per lane, its factors
// gathered into lane vectors by shuffles of the arguments (loaded N fields at
// a time by memcpy), multiplied, and its coefficients applied as a sign mask
// or a constant vector. The grouping of terms into columns is a greedy search
// on a cost model of the instructions (docs/generator.md).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "expand.hpp"

namespace gaigen {

// The lane vector types of a float namespace: lanes_f_ (N of F) and lanes_u_
// (N unsigned integers of F's size, for sign and zero masks).
std::string lane_types(int lanes);

// The lines of f's body that compute its result into `R r_` (R its result
// type), N lanes at a time; nothing where the model finds the scalar code
// cheaper, or f is of a shape the lanes do not cover (a number as result,
// norm's sqrt). `arguments` are f's argument types, `result` its result type.
std::optional<std::vector<std::string>> laned_body(const ExpandedFunction& f,
                                                   const std::vector<const TypeSpec*>& arguments,
                                                   const TypeSpec& result, int lanes);

}  // namespace gaigen
