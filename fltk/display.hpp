#pragma once
// What both windows (rtview, gaigen-ui) need of FLTK beyond their widgets:
// the X display, opened before any window, and the line that tells a script
// which X window to take a screenshot of.
#include <FL/Fl_Window.H>

namespace five_models::fltk {

// Opens the X display; where there is none, says so as `program: error: ...`
// and exits 1 (FLTK's own message is "Can't open display: "). FLTK's later
// fatal errors are reported the same way.
void open_display_or_exit(const char* program);

// Prints "PROGRAM: window 0x..." (the X window's id, for xwd -id; the
// screenshots wait for this line) and flushes standard output.
void print_window_id(const char* program, Fl_Window* window);

}  // namespace five_models::fltk
