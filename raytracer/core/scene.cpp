#include "core/scene.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "assets/error.hpp"
#include "assets/input_file.hpp"
#include "assets/limits.hpp"
#include "assets/obj_loader.hpp"
#include "assets/primitives.hpp"
#include "core/features.hpp"

#ifndef RT_TEXTURE_DIR
#define RT_TEXTURE_DIR ""
#endif

namespace rt {
namespace {

constexpr double kPi = 3.14159265358979323846;

double norm(const Vec3d& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// v / |v|. When |v| squared would underflow or overflow (denormal or huge
// components), v is first scaled by its largest component; zero stays zero.
Vec3d unit(const Vec3d& v) {
  double n = norm(v);
  if (n > 1e-150 && n < 1e150) return {v[0] / n, v[1] / n, v[2] / n};
  const double m = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
  if (!(m > 0)) return {0, 0, 0};
  const Vec3d s{v[0] / m, v[1] / m, v[2] / m};
  n = norm(s);
  return {s[0] / n, s[1] / n, s[2] / n};
}

Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

std::string distance_limit() { return "the limit of " + std::to_string(int(limits::kMaxCoordinate)) + " from the origin"; }

struct Line {
  std::vector<std::string> words;
  int number = 0;
};

class Parser {
 public:
  Parser(const std::string& text, const std::string& file) : file_(file) {
    std::istringstream in(text);
    std::string raw;
    int n = 0;
    while (std::getline(in, raw)) {
      ++n;
      if (auto h = raw.find('#'); h != std::string::npos) raw.resize(h);
      std::istringstream ws(raw);
      Line l;
      l.number = n;
      for (std::string w; ws >> w;) l.words.push_back(w);
      if (!l.words.empty()) lines_.push_back(std::move(l));
    }
    last_line_ = n;
  }

  SceneDesc parse() {
    SceneDesc s;
    s.file = file_;
    std::unordered_map<std::string, int> material_index;
    struct Ref {
      int object;
      std::string name;
      int line;
    };
    std::vector<Ref> refs;
    for (pos_ = 0; pos_ < lines_.size(); ++pos_) {
      const Line& l = lines_[pos_];
      const std::string& k = l.words[0];
      if (k == "image") {
        expect(l, 3);
        s.width = integer(l, 1);
        s.height = integer(l, 2);
        if (std::string problem = limits::image_size_problem(s.width, s.height); !problem.empty()) fail(l, problem);
      } else if (k == "depth") {
        expect(l, 2);
        s.max_depth = integer(l, 1);
        if (s.max_depth < 0 || s.max_depth > limits::kMaxDepth)
          fail(l, "depth must be in 0.." + std::to_string(limits::kMaxDepth) + ", got " + l.words[1]);
      } else if (k == "background") {
        expect(l, 4);
        s.background = vec3(l, 1);
      } else if (k == "ambient") {
        expect(l, 4);
        s.ambient = vec3(l, 1);
      } else if (k == "camera") {
        expect(l, 1);
        const Line& head = l;
        block(l, [&](const Line& b) {
          const std::string& w = b.words[0];
          if (w == "position") expect(b, 4), s.camera.position = point(b, 1);
          else if (w == "look_at") expect(b, 4), s.camera.look_at = point(b, 1);
          else if (w == "up") expect(b, 4), s.camera.up = vec3(b, 1);
          else if (w == "fov") {
            expect(b, 2);
            s.camera.fov_degrees = number(b, 1);
            if (!(s.camera.fov_degrees > 0 && s.camera.fov_degrees < 180)) fail(b, "fov must be in (0, 180) degrees");
          } else
            unknown(b, "camera");
        });
        try {
          camera_frame(s.camera);
        } catch (const std::invalid_argument& e) {
          fail(head, e.what());
        }
      } else if (k == "light") {
        expect(l, 1);
        LightDesc light;
        block(l, [&](const Line& b) {
          const std::string& w = b.words[0];
          if (w == "position") expect(b, 4), light.position = point(b, 1);
          else if (w == "color") expect(b, 4), light.color = vec3(b, 1);
          else
            unknown(b, "light");
        });
        s.lights.push_back(light);
      } else if (k == "material") {
        expect(l, 2);
        MaterialDesc m;
        m.name = l.words[1];
        if (material_index.count(m.name)) fail(l, "material '" + m.name + "' is defined twice");
        block(l, [&](const Line& b) {
          const std::string& w = b.words[0];
          if (w == "ambient") expect(b, 4), m.ambient = vec3(b, 1);
          else if (w == "diffuse") expect(b, 4), m.diffuse = vec3(b, 1);
          else if (w == "specular") expect(b, 4), m.specular = vec3(b, 1);
          else if (w == "shininess") expect(b, 2), m.shininess = number(b, 1);
          else if (w == "reflectivity") expect(b, 2), m.reflectivity = number(b, 1);
          else if (w == "transparency") expect(b, 2), m.transparency = number(b, 1);
          else if (w == "ior") {
            expect(b, 2);
            m.ior = number(b, 1);
            if (!(m.ior > 0)) fail(b, "ior must be positive");
          } else if (w == "texture") {
            if (b.words.size() != 2 && b.words.size() != 4) fail(b, "texture takes FILE [SCALE_U SCALE_V]");
            m.texture = resolve_path(b.words[1], file_);
            m.texture_where = where(b);
            if (b.words.size() == 4) m.texture_scale = {number(b, 2), number(b, 3)};
          } else if (w == "bump") {
            if (b.words.size() != 2 && b.words.size() != 3) fail(b, "bump takes FILE [STRENGTH]");
            m.bump = resolve_path(b.words[1], file_);
            m.bump_where = where(b);
            if (b.words.size() == 3) m.bump_strength = number(b, 2);
          } else
            unknown(b, "material");
        });
        // Each ray's children then weigh no more than it does, so the
        // ray-weight cutoff bounds the rays per pixel.
        if (!(m.reflectivity >= 0 && m.transparency >= 0 && m.reflectivity + m.transparency <= 1))
          fail(l, "material '" + m.name + "': reflectivity and transparency must be >= 0 and add up to at most 1");
        material_index[m.name] = int(s.materials.size());
        s.materials.push_back(m);
      } else if (k == "object") {
        expect(l, 2);
        if (int(s.objects.size()) == limits::kMaxObjects)
          fail(l, "more than " + std::to_string(limits::kMaxObjects) + " objects");
        ObjectDesc o;
        o.name = l.words[1];
        o.where = where(l);
        bool have_mesh = false;
        block(l, [&](const Line& b) {
          const std::string& w = b.words[0];
          auto mesh = [&] {
            if (have_mesh) fail(b, "object '" + o.name + "' has a second mesh");
            have_mesh = true;
          };
          MeshDesc& m = o.mesh;
          if (w == "teapot") {
            expect(b, 3), mesh();
            m.kind = MeshDesc::Kind::Teapot;
            m.file = existing(b, b.words[1]);
            m.subdivisions = integer(b, 2);
            if (m.subdivisions < 1) fail(b, "teapot subdivisions must be >= 1");
          } else if (w == "sphere") {
            expect(b, 4), mesh();
            m.kind = MeshDesc::Kind::Sphere;
            m.radius = length(b, 1);
            m.rings = integer(b, 2);
            m.segments = integer(b, 3);
            if (!(m.radius > 0) || m.rings < 2 || m.segments < 3)
              fail(b, "sphere needs radius > 0, rings >= 2, segments >= 3");
          } else if (w == "box") {
            expect(b, 4), mesh();
            m.kind = MeshDesc::Kind::Box;
            m.half_extents = {length(b, 1), length(b, 2), length(b, 3)};
            if (!(m.half_extents[0] > 0 && m.half_extents[1] > 0 && m.half_extents[2] > 0))
              fail(b, "box half extents must be positive");
          } else if (w == "lathe") {
            mesh();
            if (b.words.size() < 3 + 4 || (b.words.size() - 3) % 2 != 0)
              fail(b, "lathe takes SEGMENTS closed|open R H R H ... (at least two points)");
            m.kind = MeshDesc::Kind::Lathe;
            m.segments = integer(b, 1);
            if (m.segments < 3) fail(b, "lathe segments must be >= 3");
            if (b.words[2] == "closed") m.closed_profile = true;
            else if (b.words[2] == "open") m.closed_profile = false;
            else fail(b, "lathe profile must be 'closed' or 'open', got '" + b.words[2] + "'");
            for (std::size_t i = 3; i < b.words.size(); i += 2) {
              double r = length(b, i), h = length(b, i + 1);
              if (r < 0) fail(b, "lathe radius must be >= 0");
              m.profile.push_back({r, h});
            }
          } else if (w == "obj") {
            expect(b, 2), mesh();
            m.kind = MeshDesc::Kind::Obj;
            m.file = existing(b, b.words[1]);
          } else if (w == "scale") {
            expect(b, 2);
            m.scale = number(b, 1);
            if (!(m.scale > 0)) fail(b, "scale must be positive");
          } else if (w == "material") {
            expect(b, 2);
            refs.push_back({int(s.objects.size()), b.words[1], b.number});
          } else if (w == "rotate") {
            expect(b, 5);
            Vec3d axis = vec3(b, 1);
            if (axis[0] == 0 && axis[1] == 0 && axis[2] == 0) fail(b, "rotation axis is zero");
            o.motion = then(o.motion, Motion::rotation(axis, number(b, 4) * kPi / 180));
          } else if (w == "translate") {
            expect(b, 4);
            o.motion = then(o.motion, Motion::translation(point(b, 1)));
          } else
            unknown(b, "object");
        });
        if (!have_mesh) fail(l, "object '" + o.name + "' has no mesh (teapot, sphere, box, lathe or obj)");
        s.objects.push_back(std::move(o));
      } else {
        unknown(l, "the scene");
      }
    }
    for (const Ref& r : refs) {
      auto it = material_index.find(r.name);
      if (it == material_index.end())
        throw InputError(file_ + ":" + std::to_string(r.line) + ": material '" + r.name + "' is not defined");
      s.objects[r.object].material = it->second;
    }
    for (std::size_t i = 0; i < s.objects.size(); ++i)
      if (s.objects[i].material < 0) {
        if (s.materials.empty()) throw InputError(s.objects[i].where + ": object '" + s.objects[i].name + "' has no material");
        s.objects[i].material = 0;
      }
    if (s.objects.empty()) throw InputError(file_ + ":" + std::to_string(last_line_) + ": the scene has no objects");
    return s;
  }

 private:
  [[noreturn]] void fail(const Line& l, const std::string& what) const {
    throw InputError(file_ + ":" + std::to_string(l.number) + ": " + what);
  }
  std::string where(const Line& l) const { return file_ + ":" + std::to_string(l.number); }
  void unknown(const Line& l, const std::string& in) const {
    fail(l, "unknown keyword '" + l.words[0] + "' in " + in);
  }
  void expect(const Line& l, std::size_t n) const {
    if (l.words.size() != n)
      fail(l, "'" + l.words[0] + "' takes " + std::to_string(n - 1) + " value" + (n == 2 ? "" : "s") + ", got " +
                  std::to_string(l.words.size() - 1));
  }
  double number(const Line& l, std::size_t i) const {
    const std::string& w = l.words[i];
    double v = 0;
    auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || p != w.data() + w.size() || !std::isfinite(v))
      fail(l, "malformed number '" + w + "'");
    return v;
  }
  int integer(const Line& l, std::size_t i) const {
    const std::string& w = l.words[i];
    int v = 0;
    auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec == std::errc::result_out_of_range) fail(l, "integer '" + w + "' is out of range");
    if (ec != std::errc() || p != w.data() + w.size()) fail(l, "malformed integer '" + w + "'");
    return v;
  }
  Vec3d vec3(const Line& l, std::size_t i) const { return {number(l, i), number(l, i + 1), number(l, i + 2)}; }
  // A position or translation: within limits::kMaxCoordinate of the origin.
  Vec3d point(const Line& l, std::size_t i) const {
    Vec3d p = vec3(l, i);
    if (!(norm(p) <= limits::kMaxCoordinate)) fail(l, "'" + l.words[0] + "' is beyond " + distance_limit());
    return p;
  }
  double length(const Line& l, std::size_t i) const {
    double v = number(l, i);
    if (!(std::abs(v) <= limits::kMaxCoordinate)) fail(l, "'" + l.words[0] + "' value " + l.words[i] + " is beyond " + distance_limit());
    return v;
  }
  // A file the scene names, checked now so that the error names this line.
  std::string existing(const Line& l, const std::string& name) const {
    std::string p = resolve_path(name, file_);
    try {
      open_input_file(p);
    } catch (const InputError& e) {
      fail(l, e.what());
    }
    return p;
  }
  template <class Fn>
  void block(const Line& head, Fn&& fn) {
    for (++pos_; pos_ < lines_.size(); ++pos_) {
      const Line& b = lines_[pos_];
      if (b.words[0] == "end") {
        expect(b, 1);
        return;
      }
      fn(b);
    }
    fail(head, "'" + head.words[0] + "' block has no 'end'");
  }

  std::string file_;
  std::vector<Line> lines_;
  std::size_t pos_ = 0;
  int last_line_ = 0;
};

}  // namespace

std::string resolve_path(const std::string& name, const std::string& scene_file) {
  namespace fs = std::filesystem;
  fs::path p(name);
  if (p.is_absolute()) return name;
  fs::path base = fs::path(scene_file).parent_path();
  fs::path a = base / p;
  std::error_code ec;
  if (fs::exists(a, ec)) return a.string();
  std::string dir = RT_TEXTURE_DIR;
  if (!dir.empty()) {
    fs::path b = fs::path(dir) / p;
    if (fs::exists(b, ec)) return b.string();
    fs::path c = fs::path(dir) / p.filename();
    if (fs::exists(c, ec)) return c.string();
  }
  return a.string();
}

SceneDesc parse_scene(const std::string& text, const std::string& file) { return Parser(text, file).parse(); }

SceneDesc parse_scene_file(const std::string& path) { return parse_scene(read_input_file(path), path); }

LocalFrame local_frame(const LoadedScene& scene) {
  Vec3d lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (std::size_t k = 0; k < scene.meshes.size() && k < scene.desc.objects.size(); ++k) {
    const Motion& m = scene.desc.objects[k].motion;
    for (const Vec3d& p : scene.meshes[k].positions) {
      Vec3d r = m.rotate(p);
      for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], r[i] + m.t[i]), hi[i] = std::max(hi[i], r[i] + m.t[i]);
    }
  }
  LocalFrame f;
  if (!(lo[0] <= hi[0])) return f;
  f.origin = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  double radius = norm({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}) / 2;
  if (radius > 0 && std::isfinite(radius)) f.unit = std::exp2(std::round(std::log2(radius)));
  return f;
}

CameraFrame camera_frame(const CameraDesc& c) {
  const Vec3d view{c.position[0] - c.look_at[0], c.position[1] - c.look_at[1], c.position[2] - c.look_at[2]};
  CameraFrame f;
  f.back = unit(view);
  if (f.back == Vec3d{0, 0, 0}) throw std::invalid_argument("camera position and look_at are the same point");
  if (unit(c.up) == Vec3d{0, 0, 0}) throw std::invalid_argument("camera up is zero");
  // The sine of the angle between up and the view: below 1e-9 the frame is not defined.
  if (!(norm(cross(unit(c.up), f.back)) >= 1e-9))
    throw std::invalid_argument("camera up is parallel to the view direction");
  // An up too small or large to square is replaced by its direction first
  // (a denormal's few bits would otherwise skew the cross product).
  const double up_length = norm(c.up);
  const Vec3d up = up_length > 1e-150 && up_length < 1e150 ? c.up : unit(c.up);
  f.right = unit(cross(up, f.back));
  f.up = cross(f.back, f.right);
  return f;
}

std::size_t LoadedScene::triangles() const {
  std::size_t n = 0;
  for (const Mesh& m : meshes) n += m.triangles.size();
  return n;
}
std::size_t LoadedScene::dropped_total() const {
  std::size_t n = 0;
  for (std::size_t d : dropped) n += d;
  return n;
}

LoadedScene load_scene(SceneDesc desc) {
  check_features(desc);  // before anything is loaded: a per-scene build refuses what it left out
  LoadedScene out;
  std::uint64_t triangles = 0;
  std::int64_t texture_pixels = 0;  // all textures together, against limits::kMaxTexturePixels
  for (const ObjectDesc& o : desc.objects) {
    Mesh m;
    try {
      // A mesh source left out is never called (check_features), so not linked.
      switch (o.mesh.kind) {
        case MeshDesc::Kind::Teapot:
          if constexpr (built(Feature::Teapot)) m = make_teapot(o.mesh.file, o.mesh.subdivisions);
          break;
        case MeshDesc::Kind::Sphere:
          if constexpr (built(Feature::Sphere)) m = make_sphere(o.mesh.radius, o.mesh.rings, o.mesh.segments);
          break;
        case MeshDesc::Kind::Box:
          if constexpr (built(Feature::Box)) m = make_box(o.mesh.half_extents);
          break;
        case MeshDesc::Kind::Lathe:
          if constexpr (built(Feature::Lathe)) m = make_lathe(o.mesh.profile, o.mesh.segments, o.mesh.closed_profile);
          break;
        case MeshDesc::Kind::Obj:
          if constexpr (built(Feature::Obj)) m = load_obj(o.mesh.file);
          break;
      }
    } catch (const InputError& e) {
      throw InputError(o.where + ": object '" + o.name + "': " + e.what());
    } catch (const std::invalid_argument& e) {
      throw InputError(o.where + ": object '" + o.name + "': " + e.what());
    }
    if (o.mesh.scale != 1)
      for (Vec3d& p : m.positions)
        for (double& c : p) c *= o.mesh.scale;
    // A rotation keeps distances from the origin, the translation adds at most its length.
    double reach = 0;
    for (const Vec3d& p : m.positions) reach = std::max(reach, norm(p));
    if (!(reach + norm(o.motion.t) <= limits::kMaxCoordinate))
      throw InputError(o.where + ": object '" + o.name + "' reaches beyond " + distance_limit());
    out.dropped.push_back(drop_degenerate_triangles(m));
    if (m.triangles.empty()) throw InputError(o.where + ": object '" + o.name + "' has no triangles");
    triangles += m.triangles.size();
    try {
      limits::check_triangle_count("the objects up to this one", triangles);
    } catch (const InputError& e) {
      throw InputError(o.where + ": object '" + o.name + "': " + e.what());
    }
    out.meshes.push_back(std::move(m));
  }
  std::unordered_map<std::string, std::shared_ptr<const Texture>> cache;
  auto texture = [&](const std::string& path, const std::string& where) -> std::shared_ptr<const Texture> {
    if (path.empty()) return nullptr;
    if (auto it = cache.find(path); it != cache.end()) return it->second;
    auto t = std::make_shared<Texture>();
    try {
      t->image = read_png(path, limits::kMaxTexturePixels);
    } catch (const std::exception& e) {
      throw InputError(where + ": texture: " + e.what());
    }
    texture_pixels += std::int64_t(t->image.width) * t->image.height;
    if (texture_pixels > limits::kMaxTexturePixels)
      throw InputError(where + ": texture: the scene's textures together have " + std::to_string(texture_pixels) +
                       " pixels, over the limit of " + std::to_string(limits::kMaxTexturePixels));
    cache[path] = t;
    return t;
  };
  for (const MaterialDesc& m : desc.materials) {
    out.textures.push_back(built(Feature::Texture) ? texture(m.texture, m.texture_where) : nullptr);
    out.bumps.push_back(built(Feature::Bump) ? texture(m.bump, m.bump_where) : nullptr);
  }
  out.desc = std::move(desc);
  return out;
}

}  // namespace rt
