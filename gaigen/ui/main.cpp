// gaigen-ui [SPEC] [--out DIR] [--generate] [--profile FILE]: the generator's
// window (docs/viewer.md).
#include <FL/Fl.H>
#include <FL/x.H>

#include <cstdio>
#include <string>

#include "viewer/display.hpp"
#include "window.hpp"

namespace {
int usage(const std::string& error) {
  if (!error.empty()) std::fprintf(stderr, "gaigen-ui: error: %s\n", error.c_str());
  std::fprintf(error.empty() ? stdout : stderr,
               "usage: gaigen-ui [SPEC] [--out DIR] [--generate] [--profile FILE]\n"
               "Edits an algebra spec and generates its code (docs/viewer.md). --out fills the output folder,\n"
               "--profile the profile field (and loads it); --generate presses Generate once SPEC is open and\n"
               "prints the X window's id ('gaigen-ui: window 0x...', for xwd -id).\n");
  return error.empty() ? 0 : 2;
}
}  // namespace

int main(int argc, char** argv) {
  std::string spec, out, profile;
  bool generate = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--help" || a == "-h") return usage("");
    if (a == "--generate") {
      generate = true;
    } else if (a == "--out" || a == "--profile") {
      if (i + 1 >= argc) return usage(a + " needs a value");
      (a == "--out" ? out : profile) = argv[++i];
    } else if ((!a.empty() && a[0] == '-') || !spec.empty()) {
      return usage("unexpected argument '" + a + "'");
    } else {
      spec = a;
    }
  }
  rt::viewer::open_display_or_exit("gaigen-ui");
  auto* win = new gaigen::ui::GaigenWindow(1100, 780);
  win->out_dir_->value(out.c_str());
  win->show();
  if (!spec.empty() && !win->open(spec)) std::fprintf(stderr, "gaigen-ui: %s\n", win->log_text().c_str());
  if (!profile.empty()) {
    win->profile_path_->value(profile.c_str());
    win->load_profile();
  }
  if (generate) {
    Fl::wait(0.2);
    win->generate();
    std::printf("gaigen-ui: window 0x%lx\n", (unsigned long)fl_xid(win));
    std::fflush(stdout);
  }
  return Fl::run();
}
