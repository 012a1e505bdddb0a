#pragma once
// rtview's window (FLTK 1.3): the controls, the progressive image, the compare
// view, the status line and progress bar, the ray path of a clicked pixel, the
// error dialog. All rendering is the RenderSession's, off the UI thread; the
// window polls it on a timer. The public members are what the X tests drive.
#include <FL/Fl_Box.H>
#include <FL/Fl_Button.H>
#include <FL/Fl_Choice.H>
#include <FL/Fl_Double_Window.H>
#include <FL/Fl_Input.H>
#include <FL/Fl_Light_Button.H>
#include <FL/Fl_Menu_Bar.H>
#include <FL/Fl_Progress.H>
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

// An RGB image in a pane: fitted to it by default (keeping its aspect ratio,
// nearest-neighbour: an integer zoom when it is smaller than the pane), or at
// a scale of the user's (1:1, zoom in and out), panned by dragging with the
// middle or right button. The wheel zooms about the pointer. A left click
// reports the image pixel under it, at any scale.
class ImageView : public Fl_Widget {
 public:
  ImageView(int x, int y, int w, int h, const char* label = nullptr);
  void set(const Image& image);
  void clear();
  int image_width() const { return iw_; }
  int image_height() const { return ih_; }
  const std::vector<std::uint8_t>& rgb() const { return rgb_; }  // what is drawn: 8-bit, as write_png stores it
  std::function<void(int, int)> on_click;
  std::function<void()> on_view_change;  // the user zoomed or panned this view

  // The view: fitted, or `scale` screen pixels per image pixel with the
  // image's top-left at `origin` from the pane's inner top-left.
  void fit();
  void set_scale(double scale);  // about the pane's centre
  // One step up (steps > 0) or down the scales 1/16 .. 1/2, 1, 2 .. 32 (every
  // pixel then as large as every other), keeping the image point under (sx, sy).
  void zoom(int steps, int sx, int sy);
  void copy_view(const ImageView& other);
  bool fitted() const { return fit_; }
  double scale() const;
  // The image pixel under screen point (sx, sy); false outside the image.
  bool pixel_at(int sx, int sy, int& px, int& py) const;
  int handle(int event) override;
  void resize(int x, int y, int w, int h) override;

 protected:
  void draw() override;

 private:
  void scale_about(double scale, double px, double py);
  double origin_x() const;
  double origin_y() const;
  void clamp();
  std::vector<std::uint8_t> rgb_;
  int iw_ = 0, ih_ = 0;
  bool fit_ = true;
  double scale_ = 1, ox_ = 0, oy_ = 0;  // when not fitted
  int drag_x_ = 0, drag_y_ = 0;
};

// A setting of the render: what the user typed (black), or, while it is
// empty or untouched, the value in effect shown in grey (the scene's, or the
// thread count used). Emptied, it is the default again.
class SettingField : public Fl_Input {
 public:
  // The tooltips: while the default is shown, and once the user typed a value.
  SettingField(int x, int y, int w, int h, const char* label, std::string default_tip, std::string typed_tip);
  void show_default(const std::string& value);  // unless the user typed a value
  void set_typed(const std::string& value);     // as the user would
  bool typed() const { return typed_; }
  std::string typed_value() const { return typed_ ? value() : ""; }
  int handle(int event) override;

 private:
  void mark(bool typed);
  bool typed_ = false;
  std::string default_tip_, typed_tip_;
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
  // this), traced off the UI thread; poll() shows it when it is ready. After
  // each new render the same pixel is traced again at the new settings.
  void inspect(int x, int y);
  // Trace pixel (x, y) once the render under way is done.
  void inspect_when_done(int x, int y);
  // The view of the image panes (View menu): fitted, 1:1, or zoomed by a factor.
  void fit_views();
  void actual_size_views();
  void zoom_views(int steps);
  // Called by the timer: takes the session's new tiles, status and errors.
  void poll();

  RenderSession& session() { return session_; }
  ImageView* view() { return view_; }
  bool error_shown() const;
  std::string error_text() const { return error_message_; }
  std::string status_text() const { return status_->label() ? status_->label() : ""; }
  std::string path_text() const;
  std::string compare_text() const { return compare_line_; }      // under the difference image
  std::string reference_text() const { return reference_line_; }  // under the 3dla image
  Fl_Box* status_box() { return status_; }
  ImageView* reference_view() { return reference_; }
  ImageView* difference_view() { return difference_; }
  void set_compare(bool on);
  void resize(int x, int y, int w, int h) override;
  // Once the render under way is done, save it to this path (a test's hook).
  std::string save_when_done;
  // Once the first render is done, switch to this precision and render again
  // (before the hook above; the screenshots use it).
  std::string then_precision;

  Fl_Choice *model_, *impl_, *precision_;
  SettingField *size_, *depth_, *threads_;  // WxH, the recursion depth, the render threads
  Fl_Light_Button* compare_;

 private:
  void show_error(const std::string& message);
  void layout();
  void show_fields(const RenderStatus& st);
  void show_compare(const RenderStatus& st);
  std::string status_line(const RenderStatus& st) const;
  void for_each_view(const std::function<void(ImageView&)>& f);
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
  std::string scene_, error_message_, status_line_, compare_line_, current_line_, reference_line_;
  bool reload_ = false, path_pending_ = false;
  // The pixel whose rays are listed, and whether to trace it again once the render is done.
  std::optional<std::pair<int, int>> pixel_;
  bool pixel_stale_ = false;
  std::uint64_t frame_version_ = 0, reported_generation_ = 0, compared_generation_ = 0, fields_generation_ = 0;
};

}  // namespace rt::viewer
