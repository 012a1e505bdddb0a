#pragma once
// The checks tinyobjloader does not make, done on the OBJ text before it
// parses it, so that every error names its line: vertex data (v, vn, vt)
// must be numbers finite in float, in the right count; face corners must be
// well formed (v, v/t, v//n, v/t/n) and refer to elements the file has; a
// file in UTF-16 or UTF-32 is refused as such (load_obj drops a UTF-8
// byte-order mark before this check).
#include <cstdint>
#include <string>

namespace rt {

// Throws InputError "path:line: what is wrong". Returns the number of
// triangles the faces make once triangulated.
std::uint64_t check_obj_text(const std::string& text, const std::string& path);

}  // namespace rt
