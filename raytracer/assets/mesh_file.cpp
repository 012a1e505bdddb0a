#include "assets/mesh_file.hpp"

#include <assimp/DefaultIOStream.h>
#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cmath>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <new>

#include "assets/detail/vec_ops.hpp"
#include "assets/error.hpp"
#include "assets/input_file.hpp"
#include "assets/limits.hpp"
#include "assets/obj_loader.hpp"
#include "assets/sanitizer.hpp"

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
    const bool uv =
        m.mTextureCoords[0] && std::isfinite(m.mTextureCoords[0][v].x) && std::isfinite(m.mTextureCoords[0][v].y);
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

// Vertices of one file: three for each triangle the scene may have.
constexpr std::uint64_t kMaxVertices = 3 * limits::kMaxTriangles;

// The import itself, in the reader process.
Mesh import_assimp_mesh(const std::string& path) {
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
  if (!scene && std::string(importer.GetErrorString()).find("bad_alloc") != std::string::npos)
    throw std::bad_alloc();  // Assimp's importers turn an exception into their message
  if (!scene) throw library_error(path, importer.GetErrorString(), "cannot read the file");
  if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) throw InputError(path + ": the file's scene is incomplete");

  std::uint64_t triangles = 0;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) triangles += scene->mMeshes[i]->mNumFaces;
  limits::check_triangle_count(path + ": the faces", triangles);
  Mesh mesh;
  for (unsigned i = 0; i < scene->mNumMeshes; ++i) append(path, *scene->mMeshes[i], i, mesh);
  if (mesh.triangles.empty())
    throw InputError(path + ": no faces (the file has no surface: only points or lines, or nothing)");
  if (mesh.positions.size() > kMaxVertices)
    throw InputError(path + ": " + std::to_string(mesh.positions.size()) + " vertices, over the limit of " +
                     std::to_string(kMaxVertices) + " (three per triangle of the scene's limit)");
  return mesh;
}

// The import runs in a child process, the mesh reader, so that a file on
// which Assimp loops or grows without end (docs/limits.md, "Mesh reader")
// costs a bounded time and memory and becomes a located error. The reader
// sends back one reply over a pipe: a Reply byte, then for a mesh the vertex
// and triangle counts (uint64) and the positions, normals, uvs and
// triangles as they lie in memory; for an error the message's length
// (uint64) and its bytes. The parent checks every count before it allocates.
enum class Reply : std::uint8_t { Mesh, Error, OutOfMemory };

// The reader's address space: this much more than the renderer had at the
// fork, or less under a lower hard limit inherited from it (ulimit -v).
constexpr rlim_t kReaderMemoryBytes = rlim_t(2) << 30;
constexpr std::uint64_t kNoMemoryLimit = ~std::uint64_t(0);  // under AddressSanitizer
// The reader's CPU time: a base, and one second more per 2 MiB of the file.
constexpr rlim_t kReaderBaseSeconds = 4;
constexpr std::int64_t kReaderBytesPerSecond = std::int64_t(2) << 20;
constexpr std::uint64_t kMaxMessageBytes = 1 << 16;

rlim_t reader_cpu_seconds(std::int64_t file_bytes) {
  return kReaderBaseSeconds + rlim_t(file_bytes / kReaderBytesPerSecond);
}

// A byte count as the limits are written: "2 GiB", "300 MiB", or bytes.
std::string memory_text(std::uint64_t bytes) {
  if (bytes > 0 && bytes % (std::uint64_t(1) << 30) == 0) return std::to_string(bytes >> 30) + " GiB";
  if (bytes >= (std::uint64_t(1) << 20)) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

// The process's address space now (Linux's /proc/self/statm; 0 where there is none).
rlim_t address_space_bytes() {
  std::ifstream statm("/proc/self/statm");
  unsigned long long pages = 0;
  statm >> pages;
  return rlim_t(pages) * rlim_t(sysconf(_SC_PAGESIZE));
}

// Sets `resource` to soft, hard, never above the inherited hard limit.
void set_limit(int resource, rlim_t soft, rlim_t hard) {
  rlimit now{};
  getrlimit(resource, &now);
  if (now.rlim_max != RLIM_INFINITY) {
    soft = std::min(soft, now.rlim_max);
    hard = std::min(hard, now.rlim_max);
  }
  const rlimit want{soft, hard};
  setrlimit(resource, &want);
}

// Moves size bytes with io(offset, count), a read or a write; false at the
// end of the pipe or on an error.
template <class Io>
bool transfer_all(std::size_t size, Io io) {
  for (std::size_t done = 0; done < size;) {
    const ssize_t n = io(done, size - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += std::size_t(n);
  }
  return true;
}

bool write_all(int fd, const void* data, std::size_t size) {
  return transfer_all(size,
                      [&](std::size_t at, std::size_t n) { return write(fd, static_cast<const char*>(data) + at, n); });
}

template <class T>
bool write_vector(int fd, const std::vector<T>& v) {
  return write_all(fd, v.data(), v.size() * sizeof(T));
}

// The reader process: imports, replies on fd, exits (with _exit: the
// parent's buffers and exit handlers are not the reader's to run).
[[noreturn]] void run_reader(const std::string& path, int fd, std::int64_t file_bytes) {
  const rlim_t seconds = reader_cpu_seconds(file_bytes);
  set_limit(RLIMIT_CPU, seconds, seconds + 1);  // SIGXCPU at the soft limit
  const rlim_t before = address_space_bytes();
  std::uint64_t allowed = kNoMemoryLimit;  // the address space the import may add
  if (!kAddressSanitizer) {                // under it, only the CPU limit
    set_limit(RLIMIT_AS, before + kReaderMemoryBytes, before + kReaderMemoryBytes);
    rlimit now{};
    getrlimit(RLIMIT_AS, &now);
    allowed = now.rlim_cur > before ? std::uint64_t(now.rlim_cur - before) : 0;
  }
  Reply reply = Reply::Mesh;
  std::string message;
  Mesh mesh;
  try {
    mesh = import_assimp_mesh(path);
  } catch (const InputError& e) {
    reply = Reply::Error;
    message = e.what();
  } catch (const std::bad_alloc&) {
    reply = Reply::OutOfMemory;
  } catch (const std::exception& e) {
    reply = Reply::Error;
    message = path + ": the mesh reader failed: " + e.what();
  }
  bool ok = write_all(fd, &reply, 1);
  if (reply == Reply::Mesh) {
    const std::uint64_t counts[2] = {mesh.positions.size(), mesh.triangles.size()};
    ok = ok && write_all(fd, counts, sizeof counts) && write_vector(fd, mesh.positions) &&
         write_vector(fd, mesh.normals) && write_vector(fd, mesh.uvs) && write_vector(fd, mesh.triangles);
  } else if (reply == Reply::OutOfMemory) {
    ok = ok && write_all(fd, &allowed, sizeof allowed);
  } else if (reply == Reply::Error) {
    message.resize(std::min<std::size_t>(message.size(), kMaxMessageBytes));
    const std::uint64_t length = message.size();
    ok = ok && write_all(fd, &length, sizeof length) && write_all(fd, message.data(), message.size());
  }
  _exit(ok ? 0 : 1);
}

// The parent's side: the reader's pid and pipe; a reader not yet waited for
// is killed and waited for when this goes.
class ReaderProcess {
 public:
  ReaderProcess(const std::string& path, std::int64_t file_bytes) : path_(path), file_bytes_(file_bytes) {
    int fds[2];
    if (pipe(fds) != 0) throw InputError(path + ": cannot start the mesh reader: " + std::strerror(errno));
    // The renderer's buffered output is written now, so that the reader's
    // copy of the buffers is empty; the reader's own stdout (importers that
    // print, such as OpenGEX's parser) goes to /dev/null, never into the
    // renderer's output.
    std::fflush(nullptr);
    pid_ = fork();
    if (pid_ == 0) {
      close(fds[0]);
      if (const int null = open("/dev/null", O_WRONLY); null >= 0) dup2(null, STDOUT_FILENO);
      run_reader(path, fds[1], file_bytes);
    }
    const int fork_errno = errno;
    close(fds[1]);
    fd_ = fds[0];
    if (pid_ < 0) {
      close(fd_);
      throw InputError(path + ": cannot start the mesh reader: " + std::strerror(fork_errno));
    }
  }
  ReaderProcess(const ReaderProcess&) = delete;
  ReaderProcess& operator=(const ReaderProcess&) = delete;
  ~ReaderProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      wait_status();
    }
    close(fd_);
  }

  // Reads exactly size bytes; false at the end of the pipe.
  bool read(void* data, std::size_t size) {
    return transfer_all(size,
                        [&](std::size_t at, std::size_t n) { return ::read(fd_, static_cast<char*>(data) + at, n); });
  }
  template <class T>
  bool read_vector(std::vector<T>& v, std::uint64_t count) {
    v.resize(count);
    return read(v.data(), count * sizeof(T));
  }

  // Waits for the reader; throws unless it exited with status 0.
  void finish() {
    const int status = wait_status();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
      throw InputError(path_ + ": the mesh reader took more than " + std::to_string(reader_cpu_seconds(file_bytes_)) +
                       " s of CPU (the limit for a file of " + std::to_string(file_bytes_) +
                       " bytes): the file makes Assimp loop, or is too complex");
    if (WIFSIGNALED(status))
      throw InputError(path_ + ": the mesh reader was stopped by signal " + std::to_string(WTERMSIG(status)) + " (" +
                       strsignal(WTERMSIG(status)) + "): Assimp cannot read this file" +
                       (WTERMSIG(status) == SIGKILL ? " (the system may have run out of memory)" : ""));
    throw InputError(path_ + ": the mesh reader stopped with status " + std::to_string(WEXITSTATUS(status)) +
                     " before it answered: Assimp cannot read this file");
  }
  // The reader's reply after OutOfMemory: the address space it was allowed.
  [[noreturn]] void throw_out_of_memory() {
    std::uint64_t allowed = kNoMemoryLimit;
    if (!read(&allowed, sizeof allowed)) throw_malformed();
    finish();
    throw InputError(
        path_ + ": the mesh reader ran out of " +
        (allowed != kNoMemoryLimit ? "its " + memory_text(allowed) + " of memory" : std::string("memory")) +
        ": the file is too large for the renderer, or hostile");
  }
  // No reply, or one that breaks the format: how the reader stopped, else that.
  [[noreturn]] void throw_malformed() {
    finish();
    throw InputError(path_ + ": the mesh reader's answer is missing or malformed");
  }

 private:
  int wait_status() {
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return status;
  }
  std::string path_;
  std::int64_t file_bytes_;
  pid_t pid_ = -1;
  int fd_ = -1;
};

}  // namespace

bool is_obj_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".obj";
}

Mesh load_mesh_file(const std::string& path) { return is_obj_file(path) ? load_obj(path) : load_assimp_mesh(path); }

Mesh load_assimp_mesh(const std::string& path) {
  std::int64_t file_bytes = 0;
  {
    FilePtr f = open_input_file(path);  // this file's own refusal first, as for every other input
    std::fseek(f.get(), 0, SEEK_END);
    file_bytes = std::ftell(f.get());
  }
  ReaderProcess reader(path, file_bytes);
  Reply reply{};
  if (!reader.read(&reply, 1)) reader.throw_malformed();  // no answer: how the reader stopped
  if (reply == Reply::OutOfMemory) reader.throw_out_of_memory();
  if (reply == Reply::Error) {
    std::uint64_t length = 0;
    std::string message;
    if (!reader.read(&length, sizeof length) || length > kMaxMessageBytes) reader.throw_malformed();
    message.resize(length);
    if (!reader.read(message.data(), length)) reader.throw_malformed();
    reader.finish();
    throw InputError(message);
  }
  if (reply != Reply::Mesh) reader.throw_malformed();
  std::uint64_t counts[2] = {};
  if (!reader.read(counts, sizeof counts) || counts[0] > kMaxVertices || counts[1] > limits::kMaxTriangles)
    reader.throw_malformed();
  Mesh mesh;
  if (!reader.read_vector(mesh.positions, counts[0]) || !reader.read_vector(mesh.normals, counts[0]) ||
      !reader.read_vector(mesh.uvs, counts[0]) || !reader.read_vector(mesh.triangles, counts[1]))
    reader.throw_malformed();
  char extra = 0;
  if (reader.read(&extra, 1)) reader.throw_malformed();
  reader.finish();
  for (const auto& t : mesh.triangles)
    for (uint32_t v : t)
      if (v >= counts[0]) throw InputError(path + ": the mesh reader's answer refers to a vertex it has not sent");
  return mesh;
}

}  // namespace rt
