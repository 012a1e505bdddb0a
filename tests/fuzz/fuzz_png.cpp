// libFuzzer harness: the PNG reader (header checks, then libpng), on any
// bytes. A bad file is an InputError.
#include "assets/error.hpp"
#include "assets/image.hpp"
#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    rt::read_png(fuzz_input_file(data, size, ".png"));
  } catch (const rt::InputError&) {
  }
  return 0;
}
