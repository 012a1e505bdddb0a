#pragma once
// Meshes from files: OBJ through the checked OBJ loader (obj_loader.hpp),
// every other format Assimp reads through Assimp (docs/assets.md says why
// OBJ keeps its own path). Errors are InputError "file[:line]: what".
#include <string>

#include "assets/mesh.hpp"

namespace rt {

// True for the files load_obj reads (the extension .obj, any case).
bool is_obj_file(const std::string& path);

// The mesh of any file: load_obj for OBJ, else load_assimp_mesh.
Mesh load_mesh_file(const std::string& path);

// Every mesh of the file through Assimp, triangulated, placed by its nodes'
// transforms, with the file's normals (smooth ones generated where it has
// none). Lines and points are dropped; no surface left is an error. Each
// file Assimp opens goes through open_input_file's checks (regular, at most
// limits::kMaxInputFileBytes); the triangles are counted against
// limits::kMaxTriangles before they are copied; a position or normal that is
// not finite is refused. Assimp runs in a child process under CPU-time and
// address-space limits (docs/limits.md, "Mesh reader"); a reader stopped by
// them, or by any signal, is an InputError saying so.
Mesh load_assimp_mesh(const std::string& path);

}  // namespace rt
