#pragma once
// The one error type for bad input (scene, mesh, texture, patch file):
// messages read "file:line: what is wrong", or "file: what is wrong" when no
// line is meaningful.
#include <stdexcept>

namespace rt {

struct InputError : std::runtime_error {
  using runtime_error::runtime_error;
};

}  // namespace rt
