#include "assets/bezier_patches.hpp"

#include <charconv>
#include <sstream>
#include <stdexcept>

#include "assets/detail/vec_ops.hpp"
#include "assets/error.hpp"
#include "assets/input_file.hpp"
#include "assets/limits.hpp"
#include "assets/primitives.hpp"

namespace rt {

using namespace detail;

namespace {

// One non-blank line of the file with its comment removed, split into words.
struct Record {
  int line = 0;
  std::vector<std::string> words;
};

// The file as a list of records, read up front so that errors can name lines.
class RecordReader {
 public:
  explicit RecordReader(const std::string& path) : path_(path) {
    std::istringstream in(read_input_file(path));
    std::string text;
    for (int line = 1; std::getline(in, text); ++line) {
      last_line_ = line;
      if (const auto hash = text.find('#'); hash != std::string::npos) text.erase(hash);
      std::istringstream words(text);
      Record record{line, {}};
      for (std::string w; words >> w;) record.words.push_back(w);
      if (!record.words.empty()) records_.push_back(std::move(record));
    }
  }

  // The next record, or an error naming what was expected at the end of the file.
  const Record& next(const char* expected) {
    if (at_end()) fail(last_line_, std::string("unexpected end of file, expected ") + expected);
    return records_[cursor_++];
  }
  bool at_end() const { return cursor_ == records_.size(); }

  // Line 0 means an empty file, where no line is meaningful.
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw InputError(path_ + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
  }

 private:
  std::string path_;
  std::vector<Record> records_;
  std::size_t cursor_ = 0;
  int last_line_ = 0;
};

template <typename Number>
bool parse_number(const std::string& word, Number& value) {
  const char* end = word.data() + word.size();
  auto [ptr, ec] = std::from_chars(word.data(), end, value);
  return ec == std::errc() && ptr == end;
}

int read_count(RecordReader& reader, const char* what) {
  const Record& r = reader.next(what);
  int count = 0;
  if (r.words.size() != 1 || !parse_number(r.words[0], count) || count < 1)
    reader.fail(r.line, std::string("expected ") + what + " (one positive integer)");
  return count;
}

}  // namespace

std::vector<BezierPatch> read_bezier_patches(const std::string& path) {
  RecordReader reader(path);
  const int patch_count = read_count(reader, "the patch count");

  struct PatchIndices {
    int line;
    std::array<int, 16> index;
  };
  std::vector<PatchIndices> indices;
  for (int p = 0; p < patch_count; ++p) {
    const Record& r = reader.next("a patch's 16 control point indices");
    if (r.words.size() != 16)
      reader.fail(r.line, "patch " + std::to_string(p + 1) + " has " + std::to_string(r.words.size()) +
                              " indices, expected 16");
    PatchIndices patch{r.line, {}};
    for (int k = 0; k < 16; ++k)
      if (!parse_number(r.words[k], patch.index[k]))
        reader.fail(r.line, "control point index '" + r.words[k] + "' is not an integer");
    indices.push_back(patch);
  }

  const int point_count = read_count(reader, "the control point count");
  std::vector<Vec3d> points;
  for (int i = 0; i < point_count; ++i) {
    const Record& r = reader.next("a control point's x y z");
    Vec3d p{};
    if (r.words.size() != 3 || !parse_number(r.words[0], p[0]) || !parse_number(r.words[1], p[1]) ||
        !parse_number(r.words[2], p[2]))
      reader.fail(r.line, "control point " + std::to_string(i + 1) + " must be three numbers x y z");
    points.push_back(p);
  }
  if (!reader.at_end()) reader.fail(reader.next("").line, "unexpected text after the last control point");

  std::vector<BezierPatch> patches;
  for (const PatchIndices& patch : indices) {
    BezierPatch control{};
    for (int k = 0; k < 16; ++k) {
      const int index = patch.index[k];
      if (index < 1 || index > point_count)
        reader.fail(patch.line,
                    "control point index " + std::to_string(index) + " is outside 1.." + std::to_string(point_count));
      control[k] = points[index - 1];
    }
    patches.push_back(control);
  }
  return patches;
}

namespace {

// Cubic Bernstein weights and their derivatives at t.
std::array<double, 4> bernstein(double t) {
  const double s = 1 - t;
  return {s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t};
}
std::array<double, 4> bernstein_derivative(double t) {
  const double s = 1 - t;
  return {-3 * s * s, 3 * s * s - 6 * s * t, 6 * s * t - 3 * t * t, 3 * t * t};
}

struct PatchSample {
  Vec3d position, d_du, d_dv;
};

PatchSample evaluate(const BezierPatch& patch, double u, double v) {
  const auto bu = bernstein(u), bv = bernstein(v);
  const auto du = bernstein_derivative(u), dv = bernstein_derivative(v);
  PatchSample s{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      const Vec3d& p = patch[i * 4 + j];
      s.position = add(s.position, scale(p, bu[i] * bv[j]));
      s.d_du = add(s.d_du, scale(p, du[i] * bv[j]));
      s.d_dv = add(s.d_dv, scale(p, bu[i] * dv[j]));
    }
  return s;
}

// dP/dv x dP/du faces outward in Newell's data. At a pole one derivative
// vanishes; step a little into the patch, where the surface is regular and
// its normal tends to the pole's.
Vec3d outward_normal(const BezierPatch& patch, double u, double v) {
  const PatchSample s = evaluate(patch, u, v);
  const Vec3d n = cross(s.d_dv, s.d_du);
  const double scale_squared = dot(s.d_du, s.d_du) + dot(s.d_dv, s.d_dv);
  if (dot(n, n) > 1e-14 * scale_squared * scale_squared) return normalized(n);
  constexpr double step = 1e-3;
  const double u_in = u < 0.5 ? u + step : u - step;
  const double v_in = v < 0.5 ? v + step : v - step;
  const PatchSample inner = evaluate(patch, u_in, v_in);
  return normalized(cross(inner.d_dv, inner.d_du));
}

}  // namespace

Mesh tessellate_bezier_patches(const std::vector<BezierPatch>& patches, int subdivisions) {
  if (subdivisions < 1) throw std::invalid_argument("tessellate_bezier_patches: subdivisions >= 1");
  limits::check_triangle_count(std::to_string(patches.size()) + " patches of " + std::to_string(subdivisions) + "x" +
                                   std::to_string(subdivisions) + " quads",
                               2 * patches.size() * std::uint64_t(subdivisions) * std::uint64_t(subdivisions));
  const uint32_t side = static_cast<uint32_t>(subdivisions) + 1;
  Mesh mesh;
  for (const BezierPatch& patch : patches) {
    const uint32_t first = static_cast<uint32_t>(mesh.positions.size());
    for (uint32_t i = 0; i < side; ++i) {
      const double u = double(i) / subdivisions;
      for (uint32_t j = 0; j < side; ++j) {
        const double v = double(j) / subdivisions;
        mesh.positions.push_back(evaluate(patch, u, v).position);
        mesh.normals.push_back(outward_normal(patch, u, v));
        mesh.uvs.push_back({v, 1 - u});
      }
    }
    for (uint32_t i = 0; i + 1 < side; ++i)
      for (uint32_t j = 0; j + 1 < side; ++j) {
        // a(i,j) b(i,j+1) c(i+1,j) d(i+1,j+1): (b - a) x (c - a) ~ dv x du, outward.
        const uint32_t a = first + i * side + j, b = a + 1, c = a + side, d = c + 1;
        mesh.triangles.push_back({a, b, c});
        mesh.triangles.push_back({b, d, c});
      }
  }
  return mesh;
}

// make_teapot (primitives.hpp) lives here, with the patch code it needs: a
// build without teapots (core/features.hpp) then links neither.
Mesh make_teapot(const std::string& patch_file, int subdivisions) {
  if (subdivisions < 1) throw std::invalid_argument("make_teapot: subdivisions >= 1");
  std::vector<BezierPatch> patches = read_bezier_patches(patch_file);
  // Newell's z-up to y-up by a proper rotation about x, (x, y, z) -> (x, z, -y);
  // Bezier patches are affine invariant, so rotating control points is exact.
  for (BezierPatch& patch : patches)
    for (Vec3d& p : patch) p = {p[0], p[2], -p[1]};
  return tessellate_bezier_patches(patches, subdivisions);
}

}  // namespace rt
