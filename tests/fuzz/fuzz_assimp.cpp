// libFuzzer harness: the Assimp path (load_assimp_mesh) on any bytes, as a
// file without a known extension, so that Assimp picks its reader from the
// content (PLY, STL, OFF, glTF, ...). A bad file is an InputError. Not in
// CI's run (scripts/fuzz.sh fuzzes it when named): Assimp 5.2 hangs and
// leaks within a minute (docs/assets.md, tests/fuzz/open/).
#include "assets/error.hpp"
#include "assets/mesh_file.hpp"
#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    rt::load_assimp_mesh(fuzz_input_file(data, size, ".input"));
  } catch (const rt::InputError&) {
  }
  return 0;
}
