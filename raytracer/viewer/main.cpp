// rtview [SCENE] [--model M] [--impl I] [--precision P] [--size WxH] [--depth N]
//        [--threads N] [--compare] [--save-when-done OUT.png] [--inspect X,Y]
// The interactive viewer of the five models (docs/viewer.md).
#include <FL/Fl.H>

#include <cstdio>
#include <cstdlib>
#include <string>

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
  auto* win = new rt::viewer::ViewerWindow(1100, 780);
  struct {
    Fl_Choice* choice;
    const std::string& value;
    const char* what;
  } choices[] = {{win->model_, model, "--model: not one of 3dla 3dga 4dla 4dga 5dga"},
                 {win->impl_, impl, "--impl: not specialized or generic"},
                 {win->precision_, precision, "--precision: not double or float"}};
  for (const auto& c : choices) {
    if (c.value.empty()) continue;
    int k = pick(c.choice, c.value);
    if (k < 0) return usage(std::string(c.what) + ": '" + c.value + "'");
    c.choice->value(k);
  }
  if (!size.empty()) {
    auto x = size.find('x');
    int w = 0, h = 0;
    if (x == std::string::npos || !to_int(size.substr(0, x), 1, 1 << 16, w) ||
        !to_int(size.substr(x + 1), 1, 1 << 16, h))
      return usage("--size: '" + size + "' is not WxH");
    win->width_->value(std::to_string(w).c_str());
    win->height_->value(std::to_string(h).c_str());
  }
  win->depth_->value(depth);
  win->threads_->value(threads);
  win->save_when_done = save;
  if (!inspect.empty()) {
    auto comma = inspect.find(',');
    int x = 0, y = 0;
    if (comma == std::string::npos || !to_int(inspect.substr(0, comma), 0, 1 << 16, x) ||
        !to_int(inspect.substr(comma + 1), 0, 1 << 16, y))
      return usage("--inspect: '" + inspect + "' is not X,Y");
    win->inspect_when_done = {x, y};
  }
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
