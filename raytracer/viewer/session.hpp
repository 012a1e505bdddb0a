#pragma once
// The viewer's logic, without a widget: a render session renders a scene with
// one model configuration off the calling thread, tile by tile, publishes the
// finished tiles, can be cancelled at any time, and remembers the last 3dla
// render of each setting for the ratio and the compare view (with Compare on,
// it renders that 3dla reference itself when it has none). The window
// (window.hpp) polls it; the tests drive it directly.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "assets/image.hpp"
#include "core/render.hpp"
#include "core/scene.hpp"
#include "tools/image_compare.hpp"
#include "viewer/model_render.hpp"

namespace rt::viewer {

struct RenderRequest {
  std::string scene;  // path of the scene file
  std::string model = "3dla", impl = "specialized", precision = "double";
  int width = 0, height = 0;  // 0: the scene's size
  int depth = -1;             // -1: the scene's depth
  int threads = 0;            // 0: all cores
  bool reload = false;        // read the scene file again even if it is the one loaded
};

// An integer in lo..65536, all of `s`.
bool parse_int(const std::string& s, int lo, int& out);
// "AsepB" (as "640x480" or "12,30") with A and B integers in lo..65536.
bool parse_int_pair(const std::string& s, char sep, int lo, int& a, int& b);

enum class RenderState { Idle, Loading, Rendering, Done, Cancelled, Failed };

struct RenderStatus {
  RenderState state = RenderState::Idle;
  std::uint64_t generation = 0;  // one per start()
  std::string config;            // the configuration's label, Config::label()
  int width = 0, height = 0, depth = 0, threads = 0;
  int tiles_done = 0, tiles_total = 0;
  bool rendering_reference = false;  // the image is done; the 3dla reference of the compare view is under way
  int reference_tiles_done = 0, reference_tiles_total = 0;
  RayCounts rays;                       // of the full trace
  double seconds_bsp_build = 0;         // the model's world (meshes moved, trees built)
  double seconds_trace = 0;             // the full trace: BSP traversal, every ray (thread-seconds)
  double seconds_replay = 0;            // the render without BSP, replaying the trace (thread-seconds)
  double seconds_wall = 0;              // from start to the last tile
  std::optional<double> ratio_to_3dla;  // seconds_trace / the last 3dla's at the same settings
  std::string error;                    // Failed: "file:line: what is wrong"
};

// The three images of the compare view: the current render, 3dla's at the
// same settings, their difference x16, and the count of pixels over 2/255.
struct Comparison {
  Image current, reference, difference;
  std::size_t pixels_over_2 = 0;
  std::string reference_config;
};

class RenderSession {
 public:
  RenderSession() = default;
  RenderSession(const RenderSession&) = delete;
  RenderSession& operator=(const RenderSession&) = delete;
  ~RenderSession();

  // Starts a render; a render under way is cancelled first (and waited for:
  // its tiles stop at the next row). An unknown configuration is a Failed
  // status, not an exception. Returns the new generation.
  std::uint64_t start(const RenderRequest& request);
  // Stops the render under way and waits for all its threads to end.
  void cancel();
  // Waits until the render is over (Done, Cancelled or Failed).
  void wait();
  bool busy() const { return busy_.load(); }

  RenderStatus status() const;
  // The image so far (finished tiles; the rest black). `version` changes
  // whenever a tile is added; returns false if it has not changed since.
  bool frame(Image& out, std::uint64_t& version) const;
  Image image() const;

  // Compare view of the current image (after Done) with the last 3dla render
  // at the same settings; nothing when there is none yet.
  std::optional<Comparison> comparison() const;

  // The rays of pixel (x, y) of the last render's settings in each of the five
  // models (the request's impl and precision for the GA models), side by
  // side. Builds each model's world the first time (cached until the scene or
  // settings change). Throws std::runtime_error when no scene is loaded.
  // `generation`, when given, is set to the render whose settings they are.
  std::vector<RayPath> ray_paths(int x, int y, std::uint64_t* generation = nullptr);
  // The same on a thread of its own (a request under way is waited for
  // first), for the window: take_ray_paths() hands over the result once.
  // Do not call ray_paths() while a request is under way.
  struct PathResult {
    int x = 0, y = 0;
    std::uint64_t generation = 0;  // of the render whose settings they are
    std::vector<RayPath> paths;
    std::string error;  // ray_paths()'s exception, if any
  };
  void request_ray_paths(int x, int y);
  std::optional<PathResult> take_ray_paths();

  const RenderRequest& request() const { return request_; }

  // The compare view: while on, a render is followed by 3dla's at the same
  // settings unless one is kept (read when the image is done, so turning it
  // on during a render counts).
  void set_compare(bool on) { compare_ = on; }
  bool compare() const { return compare_.load(); }

 private:
  using SettingsKey =
      std::tuple<std::string, std::string, int, int, int, int>;  // scene, precision, w, h, depth, threads
  struct Totals {
    RayCounts rays;
    double seconds_trace = 0, seconds_replay = 0;  // thread-seconds
  };
  void run(RenderRequest request, std::uint64_t generation);
  // Renders every tile of `render` into `work` on `threads` threads, calling
  // `on_tile` under m_ after each; false when cancelled.
  bool render_tiles(ModelRender& render, int threads, Image& work, const std::function<void(const Tile&)>& on_tile,
                    Totals& totals);
  void fail(const std::string& message);
  std::shared_ptr<const LoadedScene> scene_for(const RenderRequest& r);

  mutable std::mutex m_;
  std::thread thread_;
  std::atomic<bool> cancel_{false}, busy_{false}, compare_{false};
  RenderRequest request_;
  RenderStatus status_;
  Image shown_;
  std::uint64_t version_ = 0;
  // The scene as loaded (shared by every model), and the file it came from.
  std::shared_ptr<const LoadedScene> scene_;
  std::string scene_path_;
  RenderSettings settings_;
  std::map<SettingsKey, std::pair<double, Image>> last_3dla_;  // trace seconds and image per setting
  // For ray_paths(), on the thread that calls it: config -> renderer, and what they were built for.
  using PathKey = std::tuple<const LoadedScene*, std::string, std::string, int, int, int>;
  std::map<std::string, std::unique_ptr<ModelRender>> path_renders_;
  PathKey path_key_;
  std::thread path_thread_;
  std::optional<PathResult> path_result_;  // under m_
};

std::string config_name(const std::string& model, const std::string& impl, const std::string& precision);
std::string state_name(RenderState s);

}  // namespace rt::viewer
