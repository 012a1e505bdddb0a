// rtview [SCENE] [--model M] [--impl I] [--precision P] [--size WxH] [--depth N]
//        [--threads N] [--compare] [--save-when-done OUT.png] [--inspect X,Y] [--help] [--version]
// The interactive viewer of the five models (docs/viewer.md).
#include <FL/Fl.H>

#include <initializer_list>
#include <string>
#include <utility>

#include "command.hpp"
#include "viewer/display.hpp"
#include "viewer/window.hpp"

namespace {
// "AsepB" with A and B integers in lo..65536.
bool to_pair(const std::string& s, char sep, int lo, int& a, int& b) {
  auto to_int = [lo](const std::string& t, int& out) {
    std::size_t used = 0;
    try {
      long v = std::stol(t, &used);
      if (used != t.size() || v < lo || v > (1 << 16)) return false;
      out = int(v);
      return true;
    } catch (const std::exception&) {
      return false;
    }
  };
  auto at = s.find(sep);
  return at != std::string::npos && to_int(s.substr(0, at), a) && to_int(s.substr(at + 1), b);
}
int pick(Fl_Choice* c, const std::string& value) { return c->find_index(value.c_str()); }
}  // namespace

int main(int argc, char** argv) {
  std::string scene, save, model, impl, precision, size, inspect;
  int depth = -1, threads = 0;
  bool compare = false;
  five_models::cli::Command cmd("rtview",
                                "The interactive viewer of the five models: renders SCENE in a window, tile by tile "
                                "(docs/viewer.md).");
  cmd.option("SCENE", scene, "the scene to open").type_name("FILE");
  cmd.option("--model", model, "the model")
      .type_name("M")
      .one_of({"3dla", "3dga", "4dla", "4dga", "5dga"})
      .default_str("the window's");
  cmd.option("--impl", impl, "the implementation")
      .type_name("I")
      .one_of({"specialized", "generic"})
      .default_str("the window's");
  cmd.option("--precision", precision, "the float type")
      .type_name("P")
      .one_of({"double", "float"})
      .default_str("the window's");
  cmd.option("--size", size, "the image size").type_name("WxH").default_str("the window's");
  cmd.option("--depth", depth, "the recursion depth (0..64)").type_name("N").between(0, 64).default_str("the scene's");
  cmd.option("--threads", threads, "render threads (0..256, 0: all cores)")
      .type_name("N")
      .between(0, 256)
      .capture_default();
  cmd.flag("--compare", compare, "the compare view (3dla is rendered first when the model is another)");
  cmd.option("--save-when-done", save,
             "once the render is done, save it and print 'rtview: saved OUT.png' and the X window's id "
             "('rtview: window 0x...', for xwd -id)")
      .type_name("OUT.png");
  cmd.option("--inspect", inspect, "once the render is done, show pixel X,Y's rays").type_name("X,Y");
  if (int status = cmd.parse(argc, argv); status >= 0) return status;
  // Every argument is checked before the window exists.
  int w = 0, h = 0, x = 0, y = 0;
  if (!size.empty() && !to_pair(size, 'x', 1, w, h)) return cmd.usage_error("--size: expected WxH, got '" + size + "'");
  if (!inspect.empty() && !to_pair(inspect, ',', 0, x, y))
    return cmd.usage_error("--inspect: expected X,Y, got '" + inspect + "'");
  rt::viewer::open_display_or_exit("rtview");

  auto* win = new rt::viewer::ViewerWindow(1100, 780);
  for (auto [choice, value] : {std::pair{win->model_, model}, {win->impl_, impl}, {win->precision_, precision}})
    if (!value.empty()) choice->value(pick(choice, value));
  if (!size.empty()) {
    win->width_->value(std::to_string(w).c_str());
    win->height_->value(std::to_string(h).c_str());
  }
  win->depth_->value(depth);
  win->threads_->value(threads);
  win->save_when_done = save;
  if (!inspect.empty()) win->inspect_when_done = {x, y};
  if (compare) {
    win->set_compare(true);
    // The compare view needs 3dla at the same settings: render it first.
    if (win->model_->value() != win->model_->find_index("3dla")) {
      win->then_models.push_back(win->model_->text());
      win->model_->value(win->model_->find_index("3dla"));
    }
  }
  win->show();
  if (!scene.empty()) win->open(scene);
  return Fl::run();
}
