#include "assets/mesh_file.hpp"

#include <assimp/DefaultIOStream.h>
#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <regex>

#include "assets/detail/vec_ops.hpp"
#include "assets/error.hpp"
#include "assets/input_file.hpp"
#include "assets/limits.hpp"
#include "assets/obj_loader.hpp"

namespace rt {

using namespace detail;

namespace {

// A file Assimp reads, opened through open_input_file's checks.
struct CheckedStream : Assimp::DefaultIOStream {
  CheckedStream(std::FILE* file, const std::string& path) : DefaultIOStream(file, path) {}
};

// Every file Assimp opens (the model, a glTF's buffers, an OBJ's materials)
// passes open_input_file; the first refusal is kept for the message.
class CheckedIOSystem : public Assimp::DefaultIOSystem {
 public:
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (std::string(mode).find_first_of("wa+") != std::string::npos) return nullptr;  // import reads only
    try {
      FilePtr f = open_input_file(file);
      return new CheckedStream(f.release(), file);
    } catch (const InputError& e) {
      if (refusal.empty()) refusal = e.what();
      return nullptr;
    }
  }
  void Close(Assimp::IOStream* stream) override { delete stream; }
  std::string refusal;
};

// Assimp's message, located: "path:line: ..." when it names a line.
[[noreturn]] void throw_assimp_error(const std::string& path, std::string message) {
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back()))) message.pop_back();
  if (const auto newline = message.find('\n'); newline != std::string::npos) message.erase(newline);
  if (message.empty()) message = "cannot read the file";
  std::smatch match;
  if (std::regex_search(message, match, std::regex(R"([Ll]ine:? *(\d+))")))
    throw InputError(path + ":" + match[1].str() + ": " + message);
  throw InputError(path + ": " + message);
}

bool finite(const aiVector3D& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string mesh_name(const aiMesh& m, unsigned index) {
  std::string name = "mesh " + std::to_string(index);
  if (m.mName.length > 0) name += " '" + std::string(m.mName.C_Str()) + "'";
  return name;
}

// Appends one triangulated mesh. Zero normals (a file's, or Assimp's for a
// corner of degenerate triangles only) become the sum of the corner's
// triangles' area-weighted normals, else (0, 1, 0): such a corner's
// triangles are all degenerate and dropped later.
void append(const std::string& path, const aiMesh& m, unsigned index, Mesh& out) {
  const uint32_t base = uint32_t(out.positions.size());
  for (unsigned v = 0; v < m.mNumVertices; ++v) {
    if (!finite(m.mVertices[v]))
      throw InputError(path + ": " + mesh_name(m, index) + ": vertex " + std::to_string(v) + " is not finite");
    if (m.mNormals && !finite(m.mNormals[v]))
      throw InputError(path + ": " + mesh_name(m, index) + ": the normal of vertex " + std::to_string(v) +
                       " is not finite");
    out.positions.push_back({m.mVertices[v].x, m.mVertices[v].y, m.mVertices[v].z});
    out.normals.push_back(m.mNormals ? normalized({m.mNormals[v].x, m.mNormals[v].y, m.mNormals[v].z}) : Vec3d{});
    const bool uv = m.mTextureCoords[0] && std::isfinite(m.mTextureCoords[0][v].x) &&
                    std::isfinite(m.mTextureCoords[0][v].y);
    out.uvs.push_back(uv ? Vec2d{m.mTextureCoords[0][v].x, m.mTextureCoords[0][v].y} : Vec2d{0, 0});
  }
  std::vector<Vec3d> sum(m.mNumVertices, Vec3d{0, 0, 0});
  for (unsigned f = 0; f < m.mNumFaces; ++f) {
    const aiFace& face = m.mFaces[f];
    if (face.mNumIndices != 3) continue;  // points and lines carry no surface
    std::array<uint32_t, 3> t{};
    for (int c = 0; c < 3; ++c) {
      if (face.mIndices[c] >= m.mNumVertices)
        throw InputError(path + ": " + mesh_name(m, index) + ": face " + std::to_string(f) + " refers to vertex " +
                         std::to_string(face.mIndices[c]) + ", but the mesh has " + std::to_string(m.mNumVertices));
      t[c] = base + face.mIndices[c];
    }
    out.triangles.push_back(t);
    const Vec3d& a = out.positions[t[0]];
    const Vec3d n = cross(sub(out.positions[t[1]], a), sub(out.positions[t[2]], a));
    for (uint32_t v : t) sum[v - base] = add(sum[v - base], n);
  }
  for (unsigned v = 0; v < m.mNumVertices; ++v) {
    Vec3d& n = out.normals[base + v];
    if (length(n) > 0) continue;
    const Vec3d s = normalized(sum[v]);
    n = length(s) > 0 ? s : Vec3d{0, 1, 0};
  }
}

}  // namespace

bool is_obj_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".obj";
}

Mesh load_mesh_file(const std::string& path) { return is_obj_file(path) ? load_obj(path) : load_assimp_mesh(path); }

Mesh load_assimp_mesh(const std::string& path) {
  open_input_file(path);  // this file's own refusal first, as for every other input
  Assimp::Importer importer;
  auto* io = new CheckedIOSystem;  // owned by the importer
  importer.SetIOHandler(io);
  // Lines and points are removed from the scene; node transforms are applied
  // to the vertices (one flat list of meshes); invalid data is refused.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const unsigned flags = aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_PreTransformVertices |
                         aiProcess_GenSmoothNormals | aiProcess_ValidateDataStructure;
  const aiScene* scene = importer.ReadFile(path, flags);
  if (!io->refusal.empty()) throw InputError(io->refusal);
  if (!scene) throw_assimp_error(path, importer.GetErrorString());
  if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) throw InputError(path + ": the file's scene is incomplete");

  std::uint64_t triangles = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) triangles += scene->mMeshes[i]->mNumFaces;
  limits::check_triangle_count(path + ": the faces", triangles);
  Mesh mesh;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) append(path, *scene->mMeshes[i], i, mesh);
  if (mesh.triangles.empty()) throw InputError(path + ": no faces (the file has no surface: only points or lines, or nothing)");
  return mesh;
}

}  // namespace rt
