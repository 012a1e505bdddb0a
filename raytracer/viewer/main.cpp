// rtview [SCENE] [--model M] [--impl I] [--precision P] [--size WxH] [--depth N]
//        [--threads N] [--compare] [--then-precision P] [--save-when-done OUT.png] [--inspect X,Y]
//        [--help] [--version]
// The interactive viewer of the five models (docs/viewer.md).
#include <FL/Fl.H>

#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "app/config.hpp"
#include "command.hpp"
#include "fltk/display.hpp"
#include "viewer/window.hpp"

namespace {
int pick(Fl_Choice* c, const std::string& value) { return c->find_index(value.c_str()); }
// The registry's models, for --model.
std::vector<std::string> model_names() {
  std::vector<std::string> out;
  for (const rt::ModelInfo& m : rt::models()) out.emplace_back(m.name);
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  std::string scene, save, model, impl, precision, size, inspect, then_precision;
  int depth = -1, threads = 0;
  bool compare = false;
  five_models::cli::Command cmd("rtview",
                                "The interactive viewer of the models: renders SCENE in a window, tile by tile "
                                "(docs/viewer.md).");
  cmd.option("SCENE", scene, "the scene to open").type_name("FILE");
  cmd.option("--model", model, "the model").type_name("M").one_of(model_names()).default_str("the window's");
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
  cmd.flag("--compare", compare, "the compare view (with 3dla at the same settings, rendered after the image)");
  cmd.option("--then-precision", then_precision, "once the render is done, switch to this precision and render again")
      .type_name("P")
      .one_of({"double", "float"});
  cmd.option("--save-when-done", save,
             "once the render is done, save it and print 'rtview: saved OUT.png' and the X window's id "
             "('rtview: window 0x...', for xwd -id)")
      .type_name("OUT.png");
  cmd.option("--inspect", inspect, "once the render is done, show pixel X,Y's rays").type_name("X,Y");
  if (int status = cmd.parse(argc, argv); status >= 0) return status;
  // Every argument is checked before the window exists.
  int w = 0, h = 0, x = 0, y = 0;
  if (!size.empty() && !rt::viewer::parse_int_pair(size, 'x', 1, w, h))
    return cmd.usage_error("--size: expected WxH, got '" + size + "'");
  if (!inspect.empty() && !rt::viewer::parse_int_pair(inspect, ',', 0, x, y))
    return cmd.usage_error("--inspect: expected X,Y, got '" + inspect + "'");
  five_models::fltk::open_display_or_exit("rtview");

  auto* win = new rt::viewer::ViewerWindow(1100, 780);
  for (auto [choice, value] : {std::pair{win->model_, model}, {win->impl_, impl}, {win->precision_, precision}})
    if (!value.empty()) choice->value(pick(choice, value));
  if (!size.empty()) win->size_->set_typed(std::to_string(w) + "x" + std::to_string(h));
  if (depth >= 0) win->depth_->set_typed(std::to_string(depth));
  if (threads > 0) win->threads_->set_typed(std::to_string(threads));
  win->save_when_done = save;
  win->then_precision = then_precision;
  if (!inspect.empty()) win->inspect_when_done(x, y);
  win->set_compare(compare);
  win->show();
  if (!scene.empty()) win->open(scene);
  return Fl::run();
}
