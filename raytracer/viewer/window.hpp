#pragma once
// rtview's window (FLTK 1.3): the controls, the progressive image, the compare
// view, the status line and progress bar, the ray path of a clicked pixel, the
// error dialog. All rendering is the RenderSession's, off the UI thread; the
// window polls it on a timer. The public members are what the X tests drive.
#include <FL/Fl_Box.H>
#include <FL/Fl_Button.H>
#include <FL/Fl_Choice.H>
#include <FL/Fl_Double_Window.H>
#include <FL/Fl_Int_Input.H>
#include <FL/Fl_Light_Button.H>
#include <FL/Fl_Menu_Bar.H>
#include <FL/Fl_Progress.H>
#include <FL/Fl_Spinner.H>
#include <FL/Fl_Text_Buffer.H>
#include <FL/Fl_Text_Display.H>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "viewer/ray_path.hpp"
#include "viewer/session.hpp"

namespace rt::viewer {

// An RGB image shown at an integer zoom; a click reports the pixel.
class ImageView : public Fl_Widget {
 public:
  ImageView(int x, int y, int w, int h, const char* label = nullptr);
  void set(const Image& image);
  void clear();
  int image_width() const { return iw_; }
  int image_height() const { return ih_; }
  const std::vector<std::uint8_t>& rgb() const { return rgb_; }  // what is drawn: 8-bit, as write_png stores it
  std::function<void(int, int)> on_click;
  int handle(int event) override;  // FL_PUSH: on_click(pixel)

 protected:
  void draw() override;

 private:
  int zoom() const;
  std::vector<std::uint8_t> rgb_;
  int iw_ = 0, ih_ = 0;
};

class ViewerWindow : public Fl_Double_Window {
 public:
  ViewerWindow(int w, int h);
  ~ViewerWindow() override;

  // Opens a scene and renders it (File > Open does this).
  void open(const std::string& scene);
  // Reads the controls and renders; a render under way is cancelled.
  void rerender();
  // Writes the current image as PNG (File > Save); false and a dialog on failure.
  bool save(const std::string& path);
  // The ray path of pixel (x, y), in every model (a click on the image does
  // this), traced off the UI thread; poll() shows it when it is ready.
  void inspect(int x, int y);
  // Called by the timer: takes the session's new tiles, status and errors.
  void poll();

  RenderSession& session() { return session_; }
  ImageView* view() { return view_; }
  bool error_shown() const;
  std::string error_text() const { return error_message_; }
  std::string status_text() const { return status_->label() ? status_->label() : ""; }
  std::string path_text() const;
  std::string compare_text() const { return compare_line_; }  // under the difference image
  void set_compare(bool on);
  // Once the render under way is done, save it to this path (a test's hook).
  std::string save_when_done;
  std::optional<std::pair<int, int>> inspect_when_done;
  std::vector<std::string> then_models;  // once a render is done, render these models in turn (before the hooks above)
                                         // // and then show this pixel's rays

  Fl_Choice *model_, *impl_, *precision_;
  Fl_Int_Input *width_, *height_;
  Fl_Spinner *depth_, *threads_;
  Fl_Light_Button* compare_;

 private:
  void show_error(const std::string& message);
  void layout_views();
  RenderSession session_;
  Fl_Menu_Bar* menu_;
  Fl_Button *render_, *cancel_;
  ImageView *view_, *reference_, *difference_;
  Fl_Box *current_label_, *reference_label_, *difference_label_;
  Fl_Progress* progress_;
  Fl_Box* status_;
  Fl_Text_Buffer* path_buffer_;
  Fl_Text_Display* path_;
  Fl_Window* error_;
  Fl_Box* error_box_;
  std::string scene_, error_message_, status_line_, compare_line_, current_line_;
  bool reload_ = false, path_pending_ = false;
  std::uint64_t frame_version_ = 0, reported_generation_ = 0, compared_generation_ = 0;
};

}  // namespace rt::viewer
