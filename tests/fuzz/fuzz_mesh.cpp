// libFuzzer harness: both mesh readers on each input, any bytes: the OBJ
// loader (its line check, then tinyobjloader) as FILE.obj, and Assimp as a
// file without a known extension, so that Assimp picks its reader from the
// content (PLY, STL, OFF, glTF, ...). A bad file is an InputError
// (file[:line]: what is wrong).
#include "assets/error.hpp"
#include "assets/mesh_file.hpp"
#include "assets/obj_loader.hpp"
#include "fuzz_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    rt::load_obj(fuzz_input_file(data, size, ".obj"));
  } catch (const rt::InputError&) {
  }
  try {
    rt::load_assimp_mesh(fuzz_input_file(data, size, ".input"));
  } catch (const rt::InputError&) {
  }
  return 0;
}
