// The scene text format (docs/scene-format.md): lines of words, blocks from a
// keyword to 'end'. Each block's keywords are a table (the word, the values
// it takes, what it sets), so a keyword is one row and every row is checked
// the same way.
#include <charconv>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "assets/detail/vec_ops.hpp"
#include "assets/error.hpp"
#include "assets/input_file.hpp"
#include "assets/limits.hpp"
#include "core/scene.hpp"

#ifndef RT_TEXTURE_DIR
#define RT_TEXTURE_DIR ""
#endif

namespace rt {
namespace {

struct Line {
  std::vector<std::string> words;
  int number = 0;
};

// One line of the file with the checks and conversions of its values; every
// error is "file:line: what is wrong".
class Fields {
 public:
  Fields(const Line& line, const std::string& file) : line_(line), file_(file) {}

  const std::string& word(std::size_t i) const { return line_.words[i]; }
  std::size_t size() const { return line_.words.size(); }
  int line() const { return line_.number; }
  const std::string& file() const { return file_; }
  std::string where() const { return file_ + ":" + std::to_string(line_.number); }

  [[noreturn]] void fail(const std::string& what) const { throw InputError(where() + ": " + what); }
  void unknown(const std::string& in) const { fail("unknown keyword '" + word(0) + "' in " + in); }
  // The keyword and exactly `values` values.
  void expect(std::size_t values) const {
    if (size() != values + 1)
      fail("'" + word(0) + "' takes " + std::to_string(values) + " value" + (values == 1 ? "" : "s") + ", got " +
           std::to_string(size() - 1));
  }
  double number(std::size_t i) const {
    const std::string& w = word(i);
    double v = 0;
    auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec != std::errc() || p != w.data() + w.size() || !std::isfinite(v)) fail("malformed number '" + w + "'");
    return v;
  }
  int integer(std::size_t i) const {
    const std::string& w = word(i);
    int v = 0;
    auto [p, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
    if (ec == std::errc::result_out_of_range) fail("integer '" + w + "' is out of range");
    if (ec != std::errc() || p != w.data() + w.size()) fail("malformed integer '" + w + "'");
    return v;
  }
  Vec3d vec3(std::size_t i) const { return {number(i), number(i + 1), number(i + 2)}; }
  // A position or translation: within limits::kMaxMagnitude of the origin.
  Vec3d point(std::size_t i) const {
    Vec3d p = vec3(i);
    if (!(detail::length(p) <= limits::kMaxMagnitude))
      fail("'" + word(0) + "' is beyond " + limits::magnitude_limit_text());
    return p;
  }
  double length(std::size_t i) const {
    double v = number(i);
    if (!(std::abs(v) <= limits::kMaxMagnitude))
      fail("'" + word(0) + "' value " + word(i) + " is beyond " + limits::magnitude_limit_text());
    return v;
  }
  std::string path(std::size_t i) const { return resolve_path(word(i), file_); }
  // A file the scene names, checked now so that the error names this line.
  std::string existing(std::size_t i) const {
    std::string p = path(i);
    try {
      open_input_file(p);
    } catch (const InputError& e) {
      fail(e.what());
    }
    return p;
  }

 private:
  const Line& line_;
  const std::string& file_;
};

// A row of a block's table: `values` is the count the keyword takes, or
// kCounted when `set` checks the count itself.
constexpr int kCounted = -1;
template <class Target>
struct Keyword {
  std::string_view word;
  int values;
  void (*set)(const Fields&, Target&);
};

// The row of a keyword that sets one field from the value after it, read by `read`.
template <auto field, auto read, class Target>
void set(const Fields& f, Target& t) {
  t.*field = (f.*read)(1);
}

// --- camera, light and material blocks ---

const Keyword<CameraDesc> kCameraKeywords[] = {
    {"position", 3, set<&CameraDesc::position, &Fields::point>},
    {"look_at", 3, set<&CameraDesc::look_at, &Fields::point>},
    {"up", 3, set<&CameraDesc::up, &Fields::vec3>},
    {"fov", 1,
     [](const Fields& f, CameraDesc& c) {
       c.fov_degrees = f.number(1);
       if (!(c.fov_degrees > 0 && c.fov_degrees < 180)) f.fail("fov must be in (0, 180) degrees");
     }},
};

const Keyword<LightDesc> kLightKeywords[] = {
    {"position", 3, set<&LightDesc::position, &Fields::point>},
    {"color", 3, set<&LightDesc::color, &Fields::vec3>},
};

const Keyword<MaterialDesc> kMaterialKeywords[] = {
    {"ambient", 3, set<&MaterialDesc::ambient, &Fields::vec3>},
    {"diffuse", 3, set<&MaterialDesc::diffuse, &Fields::vec3>},
    {"specular", 3, set<&MaterialDesc::specular, &Fields::vec3>},
    {"shininess", 1, set<&MaterialDesc::shininess, &Fields::number>},
    {"reflectivity", 1, set<&MaterialDesc::reflectivity, &Fields::number>},
    {"transparency", 1, set<&MaterialDesc::transparency, &Fields::number>},
    {"ior", 1,
     [](const Fields& f, MaterialDesc& m) {
       m.ior = f.number(1);
       if (!(m.ior > 0)) f.fail("ior must be positive");
     }},
    {"texture", kCounted,
     [](const Fields& f, MaterialDesc& m) {
       if (f.size() != 2 && f.size() != 4) f.fail("texture takes FILE [SCALE_U SCALE_V]");
       m.texture = f.path(1);
       m.texture_where = f.where();
       if (f.size() == 4) m.texture_scale = {f.number(2), f.number(3)};
     }},
    {"bump", kCounted,
     [](const Fields& f, MaterialDesc& m) {
       if (f.size() != 2 && f.size() != 3) f.fail("bump takes FILE [STRENGTH]");
       m.bump = f.path(1);
       m.bump_where = f.where();
       if (f.size() == 3) m.bump_strength = f.number(2);
     }},
};

// --- object blocks ---

// A material named by an object, resolved once every material is read.
struct MaterialRef {
  int object;
  std::string name;
  int line;
};

struct ObjectState {
  ObjectDesc desc;
  bool have_mesh = false;
  int index = 0;  // in SceneDesc::objects
  std::vector<MaterialRef>* refs = nullptr;

  // The object's mesh line: one per object.
  MeshDesc& mesh(const Fields& f) {
    if (have_mesh) f.fail("object '" + desc.name + "' has a second mesh");
    have_mesh = true;
    return desc.mesh;
  }
};

// A mesh file in any format (assets/mesh_file.hpp).
void mesh_file(const Fields& f, ObjectState& o) {
  MeshDesc& m = o.mesh(f);
  m.kind = MeshDesc::Kind::Obj;
  m.file = f.existing(1);
}

const Keyword<ObjectState> kObjectKeywords[] = {
    {"teapot", 2,
     [](const Fields& f, ObjectState& o) {
       MeshDesc& m = o.mesh(f);
       m.kind = MeshDesc::Kind::Teapot;
       m.file = f.existing(1);
       m.subdivisions = f.integer(2);
       if (m.subdivisions < 1) f.fail("teapot subdivisions must be >= 1");
     }},
    {"sphere", 3,
     [](const Fields& f, ObjectState& o) {
       MeshDesc& m = o.mesh(f);
       m.kind = MeshDesc::Kind::Sphere;
       m.radius = f.length(1);
       m.rings = f.integer(2);
       m.segments = f.integer(3);
       if (!(m.radius > 0) || m.rings < 2 || m.segments < 3)
         f.fail("sphere needs radius > 0, rings >= 2, segments >= 3");
     }},
    {"box", 3,
     [](const Fields& f, ObjectState& o) {
       MeshDesc& m = o.mesh(f);
       m.kind = MeshDesc::Kind::Box;
       m.half_extents = {f.length(1), f.length(2), f.length(3)};
       if (!(m.half_extents[0] > 0 && m.half_extents[1] > 0 && m.half_extents[2] > 0))
         f.fail("box half extents must be positive");
     }},
    {"lathe", kCounted,
     [](const Fields& f, ObjectState& o) {
       MeshDesc& m = o.mesh(f);
       if (f.size() < 3 + 4 || (f.size() - 3) % 2 != 0)
         f.fail("lathe takes SEGMENTS closed|open R H R H ... (at least two points)");
       m.kind = MeshDesc::Kind::Lathe;
       m.segments = f.integer(1);
       if (m.segments < 3) f.fail("lathe segments must be >= 3");
       if (f.word(2) == "closed")
         m.closed_profile = true;
       else if (f.word(2) == "open")
         m.closed_profile = false;
       else
         f.fail("lathe profile must be 'closed' or 'open', got '" + f.word(2) + "'");
       for (std::size_t i = 3; i < f.size(); i += 2) {
         double r = f.length(i), h = f.length(i + 1);
         if (r < 0) f.fail("lathe radius must be >= 0");
         m.profile.push_back({r, h});
       }
     }},
    {"mesh", 1, mesh_file},
    {"obj", 1, mesh_file},  // the older name of 'mesh'
    {"scale", 1,
     [](const Fields& f, ObjectState& o) {
       o.desc.mesh.scale = f.number(1);
       if (!(o.desc.mesh.scale > 0)) f.fail("scale must be positive");
     }},
    {"material", 1,
     [](const Fields& f, ObjectState& o) {
       o.refs->push_back({o.index, f.word(1), f.line()});
     }},
    {"rotate", 4,
     [](const Fields& f, ObjectState& o) {
       Vec3d axis = f.vec3(1);
       if (axis[0] == 0 && axis[1] == 0 && axis[2] == 0) f.fail("rotation axis is zero");
       o.desc.motion = then(o.desc.motion, Motion::rotation(axis, f.number(4) * std::numbers::pi / 180));
     }},
    {"translate", 3,
     [](const Fields& f, ObjectState& o) { o.desc.motion = then(o.desc.motion, Motion::translation(f.point(1))); }},
};

// --- the file ---

// The words of a line up to its comment: runs of non-blanks, or a quoted
// word "..." that may hold blanks and '#', with \" and \\ for a quote and
// a backslash. `where` is "file:line", for the error's column.
std::vector<std::string> words(const std::string& raw, const std::string& where) {
  auto fail = [&](std::size_t at, const std::string& what) {
    throw InputError(where + ":" + std::to_string(at + 1) + ": " + what);
  };
  auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; };
  std::vector<std::string> out;
  std::size_t i = 0;
  while (true) {
    while (i < raw.size() && blank(raw[i])) ++i;
    if (i == raw.size() || raw[i] == '#') return out;
    std::string w;
    if (raw[i] == '"') {
      const std::size_t open = i++;
      for (;; ++i) {
        if (i == raw.size()) fail(open, "the quote has no closing '\"'");
        if (raw[i] == '"') break;
        if (raw[i] == '\\' && i + 1 < raw.size() && (raw[i + 1] == '"' || raw[i + 1] == '\\')) ++i;
        w += raw[i];
      }
      ++i;
      if (i < raw.size() && !blank(raw[i]) && raw[i] != '#') fail(i, "a blank must follow the closing '\"'");
    } else {
      for (; i < raw.size() && !blank(raw[i]) && raw[i] != '#'; ++i) {
        if (raw[i] == '"') fail(i, "a '\"' inside a word (quote the whole word)");
        w += raw[i];
      }
    }
    out.push_back(std::move(w));
  }
}

class Parser {
 public:
  Parser(const std::string& text, const std::string& file) : file_(file) {
    std::istringstream in(text);
    std::string raw;
    int n = 0;
    while (std::getline(in, raw)) {
      ++n;
      Line l;
      l.number = n;
      l.words = words(raw, file + ":" + std::to_string(n));
      if (!l.words.empty()) lines_.push_back(std::move(l));
    }
    last_line_ = n;
    scene_.file = file_;
  }

  SceneDesc parse() {
    static const Keyword<Parser> kSceneKeywords[] = {
        {"image", 2, [](const Fields& f, Parser& p) { p.image(f); }},
        {"depth", 1, [](const Fields& f, Parser& p) { p.depth(f); }},
        {"background", 3, [](const Fields& f, Parser& p) { p.scene_.background = f.vec3(1); }},
        {"ambient", 3, [](const Fields& f, Parser& p) { p.scene_.ambient = f.vec3(1); }},
        {"camera", 0, [](const Fields& f, Parser& p) { p.camera(f); }},
        {"light", 0, [](const Fields& f, Parser& p) { p.light(f); }},
        {"material", 1, [](const Fields& f, Parser& p) { p.material(f); }},
        {"object", 1, [](const Fields& f, Parser& p) { p.object(f); }},
    };
    for (pos_ = 0; pos_ < lines_.size(); ++pos_) {
      const Fields f(lines_[pos_], file_);
      dispatch(f, kSceneKeywords, *this, "the scene");
    }
    resolve_materials();
    if (scene_.objects.empty())
      throw InputError(file_ + ":" + std::to_string(last_line_) + ": the scene has no objects");
    return std::move(scene_);
  }

 private:
  // Finds the line's keyword in `table`, checks its count and applies it.
  template <class Target, std::size_t N>
  static void dispatch(const Fields& f, const Keyword<Target> (&table)[N], Target& target, const char* in) {
    for (const Keyword<Target>& k : table)
      if (k.word == f.word(0)) {
        if (k.values != kCounted) f.expect(std::size_t(k.values));
        k.set(f, target);
        return;
      }
    f.unknown(in);
  }

  // The lines after `head` up to its 'end', each through `table`.
  template <class Target, std::size_t N>
  void block(const Fields& head, const Keyword<Target> (&table)[N], Target& target, const char* in) {
    for (++pos_; pos_ < lines_.size(); ++pos_) {
      const Fields f(lines_[pos_], file_);
      if (f.word(0) == "end") {
        f.expect(0);
        return;
      }
      dispatch(f, table, target, in);
    }
    head.fail("'" + head.word(0) + "' block has no 'end'");
  }

  void image(const Fields& f) {
    scene_.width = f.integer(1);
    scene_.height = f.integer(2);
    if (std::string problem = limits::image_size_problem(scene_.width, scene_.height); !problem.empty())
      f.fail(problem);
  }
  void depth(const Fields& f) {
    scene_.max_depth = f.integer(1);
    if (scene_.max_depth < 0 || scene_.max_depth > limits::kMaxDepth)
      f.fail("depth must be in 0.." + std::to_string(limits::kMaxDepth) + ", got " + f.word(1));
  }
  void camera(const Fields& f) {
    scene_.camera.where = f.where();
    block(f, kCameraKeywords, scene_.camera, "camera");
    try {
      camera_frame(scene_.camera);
    } catch (const std::invalid_argument& e) {
      f.fail(e.what());
    }
  }
  void light(const Fields& f) {
    LightDesc light;
    light.where = f.where();
    block(f, kLightKeywords, light, "light");
    scene_.lights.push_back(light);
  }
  void material(const Fields& f) {
    MaterialDesc m;
    m.name = f.word(1);
    if (material_index_.count(m.name)) f.fail("material '" + m.name + "' is defined twice");
    block(f, kMaterialKeywords, m, "material");
    // Each ray's children then weigh no more than it does, so the
    // ray-weight cutoff bounds the rays per pixel.
    if (!(m.reflectivity >= 0 && m.transparency >= 0 && m.reflectivity + m.transparency <= 1))
      f.fail("material '" + m.name + "': reflectivity and transparency must be >= 0 and add up to at most 1");
    material_index_[m.name] = int(scene_.materials.size());
    scene_.materials.push_back(m);
  }
  void object(const Fields& f) {
    if (int(scene_.objects.size()) == limits::kMaxObjects)
      f.fail("more than " + std::to_string(limits::kMaxObjects) + " objects");
    ObjectState o;
    o.desc.name = f.word(1);
    o.desc.where = f.where();
    o.index = int(scene_.objects.size());
    o.refs = &refs_;
    block(f, kObjectKeywords, o, "object");
    if (!o.have_mesh) f.fail("object '" + o.desc.name + "' has no mesh (teapot, sphere, box, lathe or mesh)");
    scene_.objects.push_back(std::move(o.desc));
  }

  // Each object's material by name, else the first material.
  void resolve_materials() {
    for (const MaterialRef& r : refs_) {
      auto it = material_index_.find(r.name);
      if (it == material_index_.end())
        throw InputError(file_ + ":" + std::to_string(r.line) + ": material '" + r.name + "' is not defined");
      scene_.objects[r.object].material = it->second;
    }
    for (ObjectDesc& o : scene_.objects)
      if (o.material < 0) {
        if (scene_.materials.empty()) throw InputError(o.where + ": object '" + o.name + "' has no material");
        o.material = 0;
      }
  }

  std::string file_;
  std::vector<Line> lines_;
  std::size_t pos_ = 0;
  int last_line_ = 0;
  SceneDesc scene_;
  std::unordered_map<std::string, int> material_index_;
  std::vector<MaterialRef> refs_;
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

}  // namespace rt
