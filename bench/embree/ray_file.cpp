#include "ray_file.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace rt::embree_bench {

namespace {
constexpr char kMagic[8] = {'R', 'T', 'R', 'A', 'Y', 'S', '0', '1'};

struct Header {
  char magic[8];
  uint32_t record_bytes;
  uint32_t name_bytes;
  uint64_t count;
  uint32_t width, height;
};
static_assert(sizeof(Header) == 32);
}  // namespace

const char* kind_name(int kind) {
  switch (kind) {
    case kPrimary:
      return "primary";
    case kShadow:
      return "shadow";
    case kReflected:
      return "reflected";
    case kRefracted:
      return "refracted";
  }
  return "?";
}

void write_rays(const std::string& path, const RayFile& f) {
  Header h{};
  std::memcpy(h.magic, kMagic, 8);
  h.record_bytes = sizeof(RayRecord);
  h.name_bytes = uint32_t(f.scene.size());
  h.count = f.rays.size();
  h.width = f.width;
  h.height = f.height;
  std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write '" + path + "'");
    out.write(reinterpret_cast<const char*>(&h), sizeof h);
    out.write(f.scene.data(), std::streamsize(f.scene.size()));
    out.write(reinterpret_cast<const char*>(f.rays.data()), std::streamsize(f.rays.size() * sizeof(RayRecord)));
    if (!out) throw std::runtime_error("cannot write '" + path + "'");
  }
  std::filesystem::rename(tmp, path);
}

RayFile read_rays(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  Header h{};
  in.read(reinterpret_cast<char*>(&h), sizeof h);
  if (!in || std::memcmp(h.magic, kMagic, 8) != 0) throw std::runtime_error(path + ": not a ray file (RTRAYS01)");
  if (h.record_bytes != sizeof(RayRecord))
    throw std::runtime_error(path + ": records of " + std::to_string(h.record_bytes) + " bytes, expected 96");
  auto size = std::filesystem::file_size(path);
  if (size != sizeof h + h.name_bytes + h.count * sizeof(RayRecord))
    throw std::runtime_error(path + ": truncated or wrong size");
  RayFile f;
  f.width = h.width;
  f.height = h.height;
  f.scene.resize(h.name_bytes);
  in.read(f.scene.data(), h.name_bytes);
  f.rays.resize(h.count);
  in.read(reinterpret_cast<char*>(f.rays.data()), std::streamsize(h.count * sizeof(RayRecord)));
  if (!in) throw std::runtime_error(path + ": read error");
  return f;
}

}  // namespace rt::embree_bench
