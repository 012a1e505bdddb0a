#pragma once
// The X display, opened before any window: where there is none, the program
// says so and exits 1 (FLTK's own message is "Can't open display: ").
#include <FL/Fl.H>
#include <FL/x.H>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>

namespace rt::viewer {

inline const char* display_program = "";

inline void display_fatal(const char* format, ...) {
  std::fprintf(stderr, "%s: error: ", display_program);
  va_list args;
  va_start(args, format);
  std::vfprintf(stderr, format, args);
  va_end(args);
  std::fprintf(stderr, "\n");
  std::exit(1);
}

inline void open_display_or_exit(const char* program) {
  display_program = program;
  const char* d = std::getenv("DISPLAY");
  if (!d || !*d) {
    std::fprintf(stderr, "%s: error: no X display (DISPLAY is not set); tests/viewer/with_xvfb.sh runs one in Xvfb\n",
                 program);
    std::exit(1);
  }
  Fl::fatal = display_fatal;
  fl_open_display();
}

}  // namespace rt::viewer
