// libFuzzer harness: the profile reader (gaigen --profile, --only-used), on
// any bytes, against algebras/e3ga.gaspec. Each "HASH" in the input is the
// spec's hash, so that inputs reach past the 'spec-hash' line; the input's
// last byte chooses --only-used. A bad profile is a SpecError; anything else
// (a crash, a sanitizer report, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "fuzz_file.hpp"
#include "profile.hpp"
#include "spec.hpp"

namespace {

const gaigen::Spec& e3ga() {
  static const gaigen::Spec spec = [] {
    std::ifstream in(FUZZ_E3GA_SPEC, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return gaigen::parse_spec(text.str(), FUZZ_E3GA_SPEC);
  }();
  return spec;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  const std::string& hash = e3ga().hash;
  for (std::size_t at = text.find("HASH"); at != std::string::npos; at = text.find("HASH", at + hash.size()))
    text.replace(at, 4, hash);
  const std::string path = fuzz_input_file(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), ".profile");
  gaigen::Spec spec = e3ga();
  try {
    gaigen::apply_profiles(spec, {path}, size > 0 && (data[size - 1] & 1));
  } catch (const gaigen::SpecError&) {
  }
  return 0;
}
