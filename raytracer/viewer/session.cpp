#include "viewer/session.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "core/features.hpp"
#include "core/workers.hpp"

namespace rt::viewer {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point a) { return std::chrono::duration<double>(Clock::now() - a).count(); }
}  // namespace

bool parse_int(const std::string& s, int lo, int& out) {
  std::size_t used = 0;
  try {
    long v = std::stol(s, &used);
    if (used != s.size() || v < lo || v > (1 << 16)) return false;
    out = int(v);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

bool parse_int_pair(const std::string& s, char sep, int lo, int& a, int& b) {
  auto at = s.find(sep);
  return at != std::string::npos && parse_int(s.substr(0, at), lo, a) && parse_int(s.substr(at + 1), lo, b);
}

bool is_ga(const std::string& model) {
  const ModelInfo* m = find_model(model);
  return m && m->has_impls();
}

std::optional<Config> config_of(const std::string& model, const std::string& impl, const std::string& precision) {
  const ModelInfo* m = find_model(model);
  std::optional<Precision> p = parse_precision(precision);
  if (!m || !p) return std::nullopt;
  if (!m->has_impls()) return Config{m->name, std::nullopt, *p};
  std::optional<Impl> i = parse_impl(impl);
  if (!i) return std::nullopt;
  return Config{m->name, i, *p};
}

const EngineEntry* find_engine(const std::string& model, const std::string& impl, const std::string& precision) {
  std::optional<Config> c = config_of(model, impl, precision);
  if (c)
    for (const EngineEntry& e : engines())
      if (e.config == *c) return &e;
  return nullptr;
}

std::string config_name(const std::string& model, const std::string& impl, const std::string& precision) {
  std::optional<Config> c = config_of(model, impl, precision);
  return c ? c->label() : model + " " + impl + " " + precision;
}

std::string baseline() { return std::string(baseline_model().name); }

std::string state_name(RenderState s) {
  switch (s) {
    case RenderState::Idle:
      return "idle";
    case RenderState::Loading:
      return "loading";
    case RenderState::Rendering:
      return "rendering";
    case RenderState::Done:
      return "done";
    case RenderState::Cancelled:
      return "cancelled";
    case RenderState::Failed:
      return "failed";
  }
  return "?";
}

std::uint64_t RenderSession::start(const RenderRequest& request) {
  cancel();
  std::lock_guard<std::mutex> lock(m_);
  cancel_ = false;
  request_ = request;
  std::uint64_t generation = status_.generation + 1;
  status_ = RenderStatus{};
  status_.generation = generation;
  status_.state = RenderState::Loading;
  status_.config = config_name(request.model, request.impl, request.precision);
  busy_ = true;
  thread_ = std::thread(&RenderSession::run, this, request, generation);
  return generation;
}

RenderSession::~RenderSession() {
  cancel();
  if (path_thread_.joinable()) path_thread_.join();
}

void RenderSession::request_ray_paths(int x, int y) {
  if (path_thread_.joinable()) path_thread_.join();
  path_thread_ = std::thread([this, x, y] {
    PathResult r{x, y, 0, {}, {}};
    try {
      r.paths = ray_paths(x, y, &r.generation);
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    std::lock_guard<std::mutex> lock(m_);
    path_result_ = std::move(r);
  });
}

std::optional<RenderSession::PathResult> RenderSession::take_ray_paths() {
  std::lock_guard<std::mutex> lock(m_);
  std::optional<PathResult> r = std::move(path_result_);
  path_result_.reset();
  return r;
}

void RenderSession::cancel() {
  cancel_ = true;
  wait();
}

void RenderSession::wait() {
  if (thread_.joinable()) thread_.join();
}

RenderStatus RenderSession::status() const {
  std::lock_guard<std::mutex> lock(m_);
  return status_;
}

bool RenderSession::frame(Image& out, std::uint64_t& version) const {
  std::lock_guard<std::mutex> lock(m_);
  if (version == version_) return false;
  out = shown_;
  version = version_;
  return true;
}

Image RenderSession::image() const {
  std::lock_guard<std::mutex> lock(m_);
  return shown_;
}

void RenderSession::fail(const std::string& message) {
  std::lock_guard<std::mutex> lock(m_);
  status_.state = RenderState::Failed;
  status_.error = message;
}

std::shared_ptr<const LoadedScene> RenderSession::scene_for(const RenderRequest& r) {
  {
    std::lock_guard<std::mutex> lock(m_);
    if (scene_ && scene_path_ == r.scene && !r.reload) return scene_;
  }
  SceneDesc desc = parse_scene_file(r.scene);
  check_features(desc);
  auto loaded = std::make_shared<const LoadedScene>(load_scene(std::move(desc)));
  std::lock_guard<std::mutex> lock(m_);
  scene_ = loaded;
  scene_path_ = r.scene;
  return loaded;
}

bool RenderSession::render_tiles(ModelRender& render, int threads, Image& work,
                                 const std::function<void(const Tile&)>& on_tile, Totals& totals) {
  const std::vector<Tile>& tiles = render.tiles();
  std::atomic<int> next{0};
  std::vector<RayCounts> counts(threads), replay_counts(threads);
  std::vector<double> trace_s(threads, 0), replay_s(threads, 0);
  run_workers(threads, cancel_, [&](int w) {
    for (int i; !cancel_ && (i = next.fetch_add(1)) < int(tiles.size());) {
      const Tile& t = tiles[i];
      auto a = Clock::now();
      if (!render.trace_tile(t, &cancel_, counts[w])) return;
      auto b = Clock::now();
      if (!render.replay_tile(t, work, &cancel_, replay_counts[w])) return;
      trace_s[w] += std::chrono::duration<double>(b - a).count();
      replay_s[w] += seconds_since(b);
      std::lock_guard<std::mutex> lock(m_);
      on_tile(t);
    }
  });
  if (cancel_) return false;
  for (int w = 0; w < threads; ++w) {
    totals.rays += counts[w];
    totals.seconds_trace += trace_s[w];
    totals.seconds_replay += replay_s[w];
  }
  return true;
}

void RenderSession::run(RenderRequest r, std::uint64_t generation) {
  struct Over {
    std::atomic<bool>& busy;
    ~Over() { busy = false; }
  } over{busy_};
  auto t0 = Clock::now();
  auto cancelled = [&] {
    std::lock_guard<std::mutex> lock(m_);
    status_.seconds_wall = seconds_since(t0);
    status_.rendering_reference = false;
    status_.state = RenderState::Cancelled;
  };
  try {
    if (r.scene.empty()) throw std::runtime_error("no scene: open one with File > Open");
    const EngineEntry* engine = find_engine(r.model, r.impl, r.precision);
    if (!engine) throw std::runtime_error("model " + config_name(r.model, r.impl, r.precision) + " is not built");
    std::shared_ptr<const LoadedScene> scene = scene_for(r);
    RenderSettings s;
    s.width = r.width > 0 ? r.width : scene->desc.width;
    s.height = r.height > 0 ? r.height : scene->desc.height;
    s.max_depth = r.depth >= 0 ? r.depth : scene->desc.max_depth;
    auto tb = Clock::now();
    std::unique_ptr<ModelRender> render = engine->make(scene, s);
    double bsp = seconds_since(tb);
    int threads = worker_count(r.threads, int(render->tiles().size()));
    {
      std::lock_guard<std::mutex> lock(m_);
      settings_ = s;
      shown_ = make_image(s.width, s.height);
      ++version_;
      status_.state = RenderState::Rendering;
      status_.width = s.width, status_.height = s.height, status_.depth = s.max_depth, status_.threads = threads;
      status_.tiles_total = int(render->tiles().size());
      status_.seconds_bsp_build = bsp;
    }
    Image work = make_image(s.width, s.height);
    Totals totals;
    bool done = render_tiles(
        *render, threads, work,
        [&](const Tile& t) {
          for (int y = t.y0; y < t.y1; ++y) std::copy_n(work.at(t.x0, y), 3 * (t.x1 - t.x0), shown_.at(t.x0, y));
          ++version_;
          ++status_.tiles_done;
        },
        totals);
    if (!done) return cancelled();
    SettingsKey key{r.scene, r.precision, s.width, s.height, s.max_depth, threads};
    bool need_reference;
    {
      std::lock_guard<std::mutex> lock(m_);
      status_.rays = totals.rays;
      status_.seconds_trace = totals.seconds_trace;
      status_.seconds_replay = totals.seconds_replay;
      if (r.model == baseline()) last_3dla_[key] = {totals.seconds_trace, shown_};
      need_reference = compare_ && !last_3dla_.count(key);
      status_.rendering_reference = need_reference;
    }
    if (need_reference) {
      // The compare view's 3dla at the same settings, on as many threads (its
      // time is the ratio's denominator), cancelled with the image's render.
      const EngineEntry* reference = find_engine(baseline(), "", r.precision);
      if (!reference) throw std::runtime_error("model " + config_name(baseline(), "", r.precision) + " is not built");
      std::unique_ptr<ModelRender> reference_render = reference->make(scene, s);
      {
        std::lock_guard<std::mutex> lock(m_);
        status_.reference_tiles_total = int(reference_render->tiles().size());
      }
      Image reference_image = make_image(s.width, s.height);
      Totals reference_totals;
      if (!render_tiles(
              *reference_render, threads, reference_image, [&](const Tile&) { ++status_.reference_tiles_done; },
              reference_totals))
        return cancelled();
      std::lock_guard<std::mutex> lock(m_);
      last_3dla_[key] = {reference_totals.seconds_trace, std::move(reference_image)};
      status_.rendering_reference = false;
    }
    std::lock_guard<std::mutex> lock(m_);
    status_.seconds_wall = seconds_since(t0);
    if (auto it = last_3dla_.find(key); it != last_3dla_.end() && it->second.first > 0)
      status_.ratio_to_3dla = status_.seconds_trace / it->second.first;
    status_.state = RenderState::Done;
  } catch (const std::exception& e) {
    fail(e.what());
  }
  (void)generation;
}

std::optional<Comparison> RenderSession::comparison() const {
  std::lock_guard<std::mutex> lock(m_);
  if (status_.state != RenderState::Done) return std::nullopt;
  SettingsKey key{request_.scene, request_.precision, status_.width, status_.height, status_.depth, status_.threads};
  auto it = last_3dla_.find(key);
  if (it == last_3dla_.end()) return std::nullopt;
  Comparison c;
  c.current = shown_;
  c.reference = it->second.second;
  c.reference_config = config_name(baseline(), "", request_.precision);
  c.difference = difference_image(c.reference, c.current, 16);
  c.pixels_over_2 = compare_images(c.reference, c.current).pixels_over_2_of_255;
  return c;
}

std::vector<RayPath> RenderSession::ray_paths(int x, int y, std::uint64_t* generation) {
  std::shared_ptr<const LoadedScene> scene;
  RenderSettings s;
  RenderRequest r;
  {
    std::lock_guard<std::mutex> lock(m_);
    // While a scene loads, settings_ are still the last render's.
    if (generation) *generation = status_.state == RenderState::Loading ? 0 : status_.generation;
    if (!scene_ || settings_.width == 0) throw std::runtime_error("no scene rendered yet");
    scene = scene_;
    s = settings_;
    r = request_;
  }
  if (x < 0 || y < 0 || x >= s.width || y >= s.height)
    throw std::out_of_range("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " +
                            std::to_string(s.width) + "x" + std::to_string(s.height) + " image");
  // The renderers of the ray paths are the calling thread's alone, kept while
  // the scene and the settings stay.
  PathKey key{scene.get(), r.impl, r.precision, s.width, s.height, s.max_depth};
  if (key != path_key_) path_renders_.clear();
  path_key_ = key;
  std::vector<RayPath> out;
  for (const ModelInfo& m : models()) {
    const std::string model(m.name);
    const EngineEntry* e = find_engine(model, r.impl, r.precision);
    if (!e) continue;
    std::string name = config_name(model, r.impl, r.precision);
    std::unique_ptr<ModelRender>& slot = path_renders_[name];
    if (!slot) slot = e->make(scene, s);
    RayPath p = slot->ray_path(x, y);
    p.config = name;
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace rt::viewer
