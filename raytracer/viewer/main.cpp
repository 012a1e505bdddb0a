// rtview [SCENE] [--model M] [--impl I] [--precision P] [--size WxH] [--depth N]
//        [--threads N] [--compare] [--save-when-done OUT.png] [--inspect X,Y]
// The interactive viewer of the five models (docs/viewer.md).
#include <FL/Fl.H>

#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <string>
#include <utility>

#include "viewer/display.hpp"
#include "viewer/window.hpp"

namespace {
int usage(const std::string& error) {
  if (!error.empty()) std::fprintf(stderr, "rtview: error: %s\n", error.c_str());
  std::fprintf(stderr,
               "usage: rtview [SCENE] [--model 3dla|3dga|4dla|4dga|5dga] [--impl specialized|generic]\n"
               "              [--precision double|float] [--size WxH] [--depth N] [--threads N] [--compare]\n"
               "              [--save-when-done OUT.png] [--inspect X,Y]\n"
               "--compare: the compare view (3dla is rendered first when the model is another).\n"
               "--save-when-done: once the render is done, save it and print 'rtview: saved OUT.png' and\n"
               "the X window's id ('rtview: window 0x...', for xwd -id); --inspect: then show pixel X,Y's rays.\n"
               "Renders SCENE in a window, tile by tile; see docs/viewer.md.\n");
  return error.empty() ? 0 : 2;
}
bool to_int(const std::string& s, int lo, int hi, int& out) {
  char* end = nullptr;
  long v = std::strtol(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || v < lo || v > hi) return false;
  out = int(v);
  return true;
}
// "AsepB" with both in lo..65536.
bool to_pair(const std::string& s, char sep, int lo, int& a, int& b) {
  auto at = s.find(sep);
  return at != std::string::npos && to_int(s.substr(0, at), lo, 1 << 16, a) && to_int(s.substr(at + 1), lo, 1 << 16, b);
}
int pick(Fl_Choice* c, const std::string& value) { return c->find_index(value.c_str()); }
}  // namespace

int main(int argc, char** argv) {
  std::string scene, save, model, impl, precision, size, inspect;
  int depth = -1, threads = 0;
  bool compare = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc) return false;
      out = argv[++i];
      return true;
    };
    std::string v;
    if (a == "--help" || a == "-h") return usage("");
    if (a == "--compare") {
      compare = true;
    } else if (a == "--model" || a == "--impl" || a == "--precision" || a == "--size" || a == "--save-when-done" ||
               a == "--depth" || a == "--threads" || a == "--inspect") {
      if (!value(v)) return usage(a + " needs a value");
      if (a == "--model") model = v;
      if (a == "--impl") impl = v;
      if (a == "--precision") precision = v;
      if (a == "--size") size = v;
      if (a == "--save-when-done") save = v;
      if (a == "--inspect") inspect = v;
      if (a == "--depth" && !to_int(v, 0, 64, depth)) return usage("--depth: '" + v + "' is not in 0..64");
      if (a == "--threads" && !to_int(v, 0, 256, threads)) return usage("--threads: '" + v + "' is not in 0..256");
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option '" + a + "'");
    } else if (scene.empty()) {
      scene = a;
    } else {
      return usage("more than one scene given");
    }
  }
  // Every argument is checked before the window exists.
  auto one_of = [](const std::string& v, std::initializer_list<const char*> names) {
    for (const char* n : names)
      if (v == n) return true;
    return v.empty();
  };
  if (!one_of(model, {"3dla", "3dga", "4dla", "4dga", "5dga"}))
    return usage("--model: '" + model + "' is not one of 3dla 3dga 4dla 4dga 5dga");
  if (!one_of(impl, {"specialized", "generic"})) return usage("--impl: '" + impl + "' is not specialized or generic");
  if (!one_of(precision, {"double", "float"})) return usage("--precision: '" + precision + "' is not double or float");
  int w = 0, h = 0, x = 0, y = 0;
  if (!size.empty() && !to_pair(size, 'x', 1, w, h)) return usage("--size: '" + size + "' is not WxH");
  if (!inspect.empty() && !to_pair(inspect, ',', 0, x, y)) return usage("--inspect: '" + inspect + "' is not X,Y");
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
