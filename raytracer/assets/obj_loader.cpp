#include "assets/obj_loader.hpp"

#include <tiny_obj_loader.h>

#include <map>
#include <tuple>

#include "assets/detail/vec_ops.hpp"
#include "assets/error.hpp"
#include "assets/input_file.hpp"
#include "assets/limits.hpp"
#include "assets/obj_check.hpp"

namespace rt {

using namespace detail;

namespace {

using CornerKey = std::tuple<int, int, int>;  // position, normal, uv index in the file

}  // namespace

Mesh load_obj(const std::string& path) {
  std::string text = read_input_file(path);
  if (text.starts_with("\xEF\xBB\xBF")) text.erase(0, 3);  // UTF-8's byte-order mark
  limits::check_triangle_count(path + ": the faces", check_obj_text(text, path));
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  tinyobj::ObjReader reader;  // materials are not used: no .mtl is read
  if (!reader.ParseFromString(text, "", config)) throw library_error(path, reader.Error(), "cannot parse OBJ");

  const tinyobj::attrib_t& attrib = reader.GetAttrib();
  const int position_count = int(attrib.vertices.size() / 3);
  const int normal_count = int(attrib.normals.size() / 3);
  const int uv_count = int(attrib.texcoords.size() / 2);

  Mesh mesh;
  std::vector<int> position_of_vertex;  // file position index per mesh vertex
  std::vector<bool> has_normal;
  std::map<CornerKey, uint32_t> vertex_of_corner;
  auto vertex_for = [&](const tinyobj::index_t& corner) -> uint32_t {
    if (corner.vertex_index < 0 || corner.vertex_index >= position_count)
      throw InputError(path + ": a face refers to a vertex that does not exist");  // check_obj_text names the line
    if (corner.normal_index >= normal_count || corner.texcoord_index >= uv_count)
      throw InputError(path + ": a face refers to a normal or texture coordinate that does not exist");
    const CornerKey key{corner.vertex_index, corner.normal_index, corner.texcoord_index};
    if (const auto found = vertex_of_corner.find(key); found != vertex_of_corner.end()) return found->second;
    const uint32_t index = uint32_t(mesh.positions.size());
    const auto v = std::size_t(corner.vertex_index);
    mesh.positions.push_back({attrib.vertices[3 * v], attrib.vertices[3 * v + 1], attrib.vertices[3 * v + 2]});
    Vec3d normal{};
    if (corner.normal_index >= 0) {
      const auto n = std::size_t(corner.normal_index);
      normal = normalized({attrib.normals[3 * n], attrib.normals[3 * n + 1], attrib.normals[3 * n + 2]});
    }
    mesh.normals.push_back(normal);
    has_normal.push_back(corner.normal_index >= 0 && length(normal) > 0);
    Vec2d uv{0, 0};
    if (corner.texcoord_index >= 0) {
      const auto t = std::size_t(corner.texcoord_index);
      uv = {attrib.texcoords[2 * t], attrib.texcoords[2 * t + 1]};
    }
    mesh.uvs.push_back(uv);
    position_of_vertex.push_back(corner.vertex_index);
    vertex_of_corner.emplace(key, index);
    return index;
  };

  for (const tinyobj::shape_t& shape : reader.GetShapes()) {
    std::size_t offset = 0;
    for (const unsigned char corners : shape.mesh.num_face_vertices) {
      if (corners == 3) {
        mesh.triangles.push_back({vertex_for(shape.mesh.indices[offset]), vertex_for(shape.mesh.indices[offset + 1]),
                                  vertex_for(shape.mesh.indices[offset + 2])});
      }
      offset += corners;  // lines and points (fewer corners) carry no surface
    }
  }
  if (mesh.triangles.empty()) throw InputError(path + ": no faces");

  // Smooth normals where the file gave none: area-weighted face normals summed
  // per file position, so corners sharing a position share a normal.
  std::vector<Vec3d> sum(std::size_t(position_count), Vec3d{0, 0, 0});
  for (const auto& t : mesh.triangles) {
    const Vec3d& a = mesh.positions[t[0]];
    const Vec3d face = cross(sub(mesh.positions[t[1]], a), sub(mesh.positions[t[2]], a));
    for (uint32_t v : t) sum[position_of_vertex[v]] = add(sum[position_of_vertex[v]], face);
  }
  for (std::size_t v = 0; v < mesh.normals.size(); ++v) {
    if (has_normal[v]) continue;
    const Vec3d n = normalized(sum[position_of_vertex[v]]);
    mesh.normals[v] = length(n) > 0 ? n : Vec3d{0, 1, 0};  // isolated degenerate corner
  }
  return mesh;
}

}  // namespace rt
