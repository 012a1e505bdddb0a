// libFuzzer harness: the Assimp path (load_assimp_mesh) on any bytes, as a
// file without a known extension, so that Assimp picks its reader from the
// content (PLY, STL, OFF, glTF, ...). A bad file is an InputError, a hang
// or blow-up inside Assimp too: the import runs in a child process under
// CPU and memory limits (docs/limits.md, "Mesh reader"), whose coverage this
// process does not see. Not in CI's run (scripts/fuzz.sh fuzzes it when named).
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
