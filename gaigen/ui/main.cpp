// gaigen-ui [SPEC] [--out DIR] [--generate] [--profile FILE] [--help] [--version]:
// the generator's window (docs/viewer.md).
#include <FL/Fl.H>

#include <cstdio>
#include <string>

#include "command.hpp"
#include "fltk/display.hpp"
#include "window.hpp"

int main(int argc, char** argv) {
  std::string spec, out, profile;
  bool generate = false;
  five_models::cli::Command cmd("gaigen-ui",
                                "Edits an algebra spec and generates its code, in a window (docs/viewer.md).");
  cmd.option("SPEC", spec, "the spec to open").type_name("FILE");
  cmd.option("--out", out, "the output folder field").type_name("DIR");
  cmd.option("--profile", profile, "the profile field (and load the profile)").type_name("FILE");
  cmd.flag("--generate", generate,
           "press Generate once SPEC is open and print the X window's id ('gaigen-ui: window 0x...', for xwd -id)");
  if (int status = cmd.parse(argc, argv); status >= 0) return status;
  five_models::fltk::open_display_or_exit("gaigen-ui");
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
    five_models::fltk::print_window_id("gaigen-ui", win);
  }
  return Fl::run();
}
