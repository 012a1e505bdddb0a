#include "display.hpp"

#include <FL/Fl.H>
#include <FL/x.H>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>

namespace five_models::fltk {

namespace {
const char* fatal_program = "";

void fatal(const char* format, ...) {
  std::fprintf(stderr, "%s: error: ", fatal_program);
  va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
  std::fprintf(stderr, "\n");
  std::exit(1);
}
}  // namespace

void open_display_or_exit(const char* program) {
  fatal_program = program;
  const char* d = std::getenv("DISPLAY");
  if (!d || !*d) {
    std::fprintf(stderr, "%s: error: no X display (DISPLAY is not set); tests/viewer/with_xvfb.sh runs one in Xvfb\n",
                 program);
    std::exit(1);
  }
  Fl::fatal = fatal;
  fl_open_display();
}

void print_window_id(const char* program, Fl_Window* window) {
  std::printf("%s: window 0x%lx\n", program, (unsigned long)fl_xid(window));
  std::fflush(stdout);
}

}  // namespace five_models::fltk
