// libFuzzer harness: the scene parser, on any bytes. A bad scene is an
// InputError (file:line: what is wrong); anything else is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "assets/error.hpp"
#include "core/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    rt::parse_scene(std::string(reinterpret_cast<const char*>(data), size), "fuzz.scene");
  } catch (const rt::InputError&) {
  }
  return 0;
}
