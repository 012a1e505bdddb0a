// libFuzzer harness: the OBJ loader (its line check, then tinyobjloader), on
// any bytes. A bad file is an InputError (obj:line: what is wrong).
#include "assets/error.hpp"
#include "assets/obj_loader.hpp"
#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    rt::load_obj(fuzz_input_file(data, size, ".obj"));
  } catch (const rt::InputError&) {
  }
  return 0;
}
