// libFuzzer harness: the gaigen spec parser, on any bytes. A bad spec is a
// SpecError; anything else (a crash, a sanitizer report, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    gaigen::parse_spec(std::string(reinterpret_cast<const char*>(data), size), "fuzz.gaspec");
  } catch (const gaigen::SpecError&) {
  }
  return 0;
}
