#include "viewer/window.hpp"

#include <FL/Fl.H>
#include <FL/Fl_File_Chooser.H>
#include <FL/fl_draw.H>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "assets/image.hpp"
#include "fltk/display.hpp"

namespace rt::viewer {

namespace {
const char* const kImpls[] = {"specialized", "generic"};
const char* const kPrecisions[] = {"double", "float"};
constexpr double kPollSeconds = 0.05;
constexpr int kMinWidth = 980, kMinHeight = 560;
const char* const kClickText = "Click a pixel to see its rays in every model.";

// The scale one step up (direction 1) or down (-1) from `s` among 1/16 ..
// 1/2, 1, 2 .. 32.
double next_scale(double s, int direction) {
  constexpr double e = 1e-9;
  if (direction > 0)
    return s >= 1 - e ? std::min(32.0, std::floor(s + e) + 1) : 1 / std::max(1.0, std::ceil(1 / s - e) - 1);
  return s > 1 + e ? std::ceil(s - e) - 1 : 1 / std::min(16.0, std::floor(1 / s + e) + 1);
}

void poll_cb(void* w) {
  static_cast<ViewerWindow*>(w)->poll();
  Fl::repeat_timeout(kPollSeconds, poll_cb, w);
}
void rerender_cb(Fl_Widget*, void* w) { static_cast<ViewerWindow*>(w)->rerender(); }
void cancel_cb(Fl_Widget*, void* w) { static_cast<ViewerWindow*>(w)->session().cancel(); }
void compare_cb(Fl_Widget* b, void* w) {
  static_cast<ViewerWindow*>(w)->set_compare(static_cast<Fl_Light_Button*>(b)->value() != 0);
}
void open_cb(Fl_Widget*, void* w) {
  if (const char* f = fl_file_chooser("Open a scene", "*.scene", nullptr)) static_cast<ViewerWindow*>(w)->open(f);
}
void save_cb(Fl_Widget*, void* w) {
  if (const char* f = fl_file_chooser("Save the image as PNG", "*.png", nullptr))
    static_cast<ViewerWindow*>(w)->save(f);
}
void quit_cb(Fl_Widget*, void* w) { static_cast<ViewerWindow*>(w)->hide(); }
void fit_cb(Fl_Widget*, void* w) { static_cast<ViewerWindow*>(w)->fit_views(); }
void actual_cb(Fl_Widget*, void* w) { static_cast<ViewerWindow*>(w)->actual_size_views(); }
void zoom_in_cb(Fl_Widget*, void* w) { static_cast<ViewerWindow*>(w)->zoom_views(1); }
void zoom_out_cb(Fl_Widget*, void* w) { static_cast<ViewerWindow*>(w)->zoom_views(-1); }
void error_ok_cb(Fl_Widget* b, void*) { b->window()->hide(); }

}  // namespace

ImageView::ImageView(int x, int y, int w, int h, const char* label) : Fl_Widget(x, y, w, h, label) {
  box(FL_DOWN_BOX);
  color(FL_BLACK);
}

void ImageView::set(const Image& image) {
  bool resized = image.width != iw_ || image.height != ih_;
  iw_ = image.width, ih_ = image.height;
  rgb_.resize(image.rgb.size());
  std::transform(image.rgb.begin(), image.rgb.end(), rgb_.begin(), to_byte);
  if (resized) clamp();
  redraw();
}

void ImageView::clear() {
  iw_ = ih_ = 0;
  rgb_.clear();
  redraw();
}

double ImageView::scale() const {
  if (!fit_) return scale_;
  if (iw_ <= 0 || ih_ <= 0) return 1;
  double s = std::min(double(w() - 4) / iw_, double(h() - 4) / ih_);
  return s >= 1 ? std::floor(s) : std::max(s, 1e-3);
}

double ImageView::origin_x() const { return fit_ ? std::floor((w() - 4 - iw_ * scale()) / 2) : ox_; }
double ImageView::origin_y() const { return fit_ ? std::floor((h() - 4 - ih_ * scale()) / 2) : oy_; }

// Centred along an axis where the image is smaller than the pane; otherwise
// no gap at either edge.
void ImageView::clamp() {
  if (fit_) return;
  auto axis = [](double& o, double image, double pane) {
    o = image <= pane ? std::floor((pane - image) / 2) : std::clamp(o, pane - image, 0.0);
  };
  axis(ox_, iw_ * scale_, w() - 4);
  axis(oy_, ih_ * scale_, h() - 4);
}

void ImageView::fit() {
  fit_ = true;
  redraw();
}

// The image point at (px, py) from the pane's inner top-left stays there.
void ImageView::scale_about(double scale, double px, double py) {
  double s = this->scale(), ix = (px - origin_x()) / s, iy = (py - origin_y()) / s;
  fit_ = false;
  scale_ = scale;
  ox_ = std::round(px - ix * scale), oy_ = std::round(py - iy * scale);
  clamp();
  redraw();
}

void ImageView::set_scale(double scale) { scale_about(scale, (w() - 4) / 2.0, (h() - 4) / 2.0); }

void ImageView::zoom(int steps, int sx, int sy) {
  double s = scale();
  for (; steps > 0; --steps) s = next_scale(s, 1);
  for (; steps < 0; ++steps) s = next_scale(s, -1);
  scale_about(s, sx - x() - 2, sy - y() - 2);
}

void ImageView::copy_view(const ImageView& other) {
  fit_ = other.fit_, scale_ = other.scale_, ox_ = other.ox_, oy_ = other.oy_;
  clamp();
  redraw();
}

void ImageView::resize(int x, int y, int w, int h) {
  Fl_Widget::resize(x, y, w, h);
  clamp();
}

bool ImageView::pixel_at(int sx, int sy, int& px, int& py) const {
  if (rgb_.empty()) return false;
  double s = scale();
  // The screen pixel's centre, in image pixels.
  px = int(std::floor((sx - x() - 2 + 0.5 - origin_x()) / s));
  py = int(std::floor((sy - y() - 2 + 0.5 - origin_y()) / s));
  return px >= 0 && py >= 0 && px < iw_ && py < ih_;
}

void ImageView::draw() {
  draw_box();
  if (rgb_.empty()) return;
  int aw = w() - 4, ah = h() - 4;
  double s = scale(), ox = origin_x(), oy = origin_y();
  // Nearest neighbour: each screen pixel of the pane takes the image pixel under its centre.
  auto source = [s](int c, double o) { return int(std::floor((c + 0.5 - o) / s)); };
  std::vector<int> cols, rows;
  int c0 = -1, r0 = -1;
  for (int c = 0; c < aw; ++c)
    if (int i = source(c, ox); i >= 0 && i < iw_) {
      if (c0 < 0) c0 = c;
      cols.push_back(i);
    }
  for (int r = 0; r < ah; ++r)
    if (int j = source(r, oy); j >= 0 && j < ih_) {
      if (r0 < 0) r0 = r;
      rows.push_back(j);
    }
  if (cols.empty() || rows.empty()) return;
  std::vector<std::uint8_t> shown(cols.size() * rows.size() * 3);
  std::uint8_t* out = shown.data();
  for (int j : rows)
    for (int i : cols) out = std::copy_n(&rgb_[3 * (std::size_t(j) * iw_ + i)], 3, out);
  fl_push_clip(x() + 2, y() + 2, aw, ah);
  fl_draw_image(shown.data(), x() + 2 + c0, y() + 2 + r0, int(cols.size()), int(rows.size()), 3);
  fl_pop_clip();
}

int ImageView::handle(int event) {
  switch (event) {
    case FL_ENTER:
    case FL_LEAVE:
    case FL_MOVE:
      return 1;  // so that the wheel comes here
    case FL_PUSH:
      drag_x_ = Fl::event_x(), drag_y_ = Fl::event_y();
      if (Fl::event_button() == FL_LEFT_MOUSE) {
        int px, py;
        if (pixel_at(Fl::event_x(), Fl::event_y(), px, py) && on_click) on_click(px, py);
      }
      return 1;
    case FL_DRAG:
      if (Fl::event_state() & (FL_BUTTON2 | FL_BUTTON3)) {
        if (fit_) scale_ = scale(), ox_ = origin_x(), oy_ = origin_y(), fit_ = false;
        ox_ += Fl::event_x() - drag_x_, oy_ += Fl::event_y() - drag_y_;
        drag_x_ = Fl::event_x(), drag_y_ = Fl::event_y();
        clamp();
        redraw();
        if (on_view_change) on_view_change();
      }
      return 1;
    case FL_MOUSEWHEEL:
      if (rgb_.empty() || Fl::event_dy() == 0) return 0;
      zoom(Fl::event_dy() < 0 ? 1 : -1, Fl::event_x(), Fl::event_y());
      if (on_view_change) on_view_change();
      return 1;
  }
  return Fl_Widget::handle(event);
}

SettingField::SettingField(int x, int y, int w, int h, const char* label, std::string default_tip,
                           std::string typed_tip)
    : Fl_Input(x, y, w, h, label), default_tip_(std::move(default_tip)), typed_tip_(std::move(typed_tip)) {
  mark(false);
}

void SettingField::mark(bool typed) {
  typed_ = typed;
  textcolor(typed ? FL_FOREGROUND_COLOR : FL_DARK3);
  textfont(typed ? FL_HELVETICA : FL_HELVETICA_ITALIC);
  tooltip(typed ? typed_tip_.c_str() : default_tip_.c_str());
  redraw();
}

void SettingField::show_default(const std::string& v) {
  if (typed_) return;
  value(v.c_str());
  mark(false);
}

void SettingField::set_typed(const std::string& v) {
  value(v.c_str());
  mark(!v.empty());
}

int SettingField::handle(int event) {
  std::string before = value();
  int used = Fl_Input::handle(event);
  if (before != value()) mark(value()[0] != '\0');
  return used;
}

ViewerWindow::ViewerWindow(int w, int h) : Fl_Double_Window(w, h, "rtview") {
  menu_ = new Fl_Menu_Bar(0, 0, w, 25);
  menu_->add("&File/&Open scene...", FL_CTRL + 'o', open_cb, this);
  menu_->add("&File/&Save PNG...", FL_CTRL + 's', save_cb, this);
  menu_->add("&File/&Quit", FL_CTRL + 'q', quit_cb, this);
  menu_->add("&View/&Fit to the pane", FL_CTRL + '0', fit_cb, this);
  menu_->add("&View/&Actual pixels (1:1)", FL_CTRL + '1', actual_cb, this);
  menu_->add("&View/Zoom &in", FL_CTRL + '=', zoom_in_cb, this);
  menu_->add("&View/Zoom &out", FL_CTRL + '-', zoom_out_cb, this);

  int y = 32;
  model_ = new Fl_Choice(50, y, 70, 24, "model");
  for (const ModelInfo& m : models()) model_->add(std::string(m.name).c_str());
  impl_ = new Fl_Choice(165, y, 110, 24, "impl");
  for (const char* name : kImpls) impl_->add(name);
  precision_ = new Fl_Choice(345, y, 75, 24, "precision");
  for (const char* p : kPrecisions) precision_->add(p);
  size_ = new SettingField(460, y, 80, 24, "size", "the scene's size; type WxH for another",
                           "image size WxH; empty: the scene's");
  depth_ = new SettingField(585, y, 36, 24, "depth", "the scene's recursion depth; type one for another (0..64)",
                            "recursion depth (0..64); empty: the scene's");
  threads_ =
      new SettingField(682, y, 36, 24, "threads", "the render threads in use (all cores); type a number for another",
                       "render threads; empty: all cores");
  for (Fl_Choice* c : {model_, impl_, precision_}) {
    c->value(0);
    c->callback(rerender_cb, this);
  }
  // A field is read when the user renders (Enter, Render, or another control), never when it loses focus.
  for (SettingField* f : {size_, depth_, threads_}) {
    f->when(FL_WHEN_ENTER_KEY_ALWAYS);
    f->callback(rerender_cb, this);
  }
  render_ = new Fl_Button(728, y, 70, 24, "Render");
  render_->callback(rerender_cb, this);
  cancel_ = new Fl_Button(803, y, 70, 24, "Cancel");
  cancel_->callback(cancel_cb, this);
  compare_ = new Fl_Light_Button(878, y, 100, 24, "Compare");
  compare_->callback(compare_cb, this);

  view_ = new ImageView(5, 62, w - 10, 420);
  view_->on_click = [this](int px, int py) { inspect(px, py); };
  reference_ = new ImageView(5, 62, 10, 420);
  difference_ = new ImageView(5, 62, 10, 420);
  // The three panes show the same part of their images at the same scale.
  for (ImageView* v : {view_, reference_, difference_})
    v->on_view_change = [this, v] {
      for_each_view([v](ImageView& o) {
        if (&o != v) o.copy_view(*v);
      });
    };
  current_label_ = new Fl_Box(5, 484, 10, 18);
  reference_label_ = new Fl_Box(5, 484, 10, 18);
  difference_label_ = new Fl_Box(5, 484, 10, 18);
  progress_ = new Fl_Progress(5, 504, w - 10, 16);
  progress_->selection_color(FL_BLUE);
  status_ = new Fl_Box(5, 522, w - 10, 36);
  status_->align(FL_ALIGN_TOP_LEFT | FL_ALIGN_INSIDE | FL_ALIGN_WRAP);
  path_buffer_ = new Fl_Text_Buffer();
  path_ = new Fl_Text_Display(5, 560, w - 10, h - 565);
  path_->buffer(path_buffer_);
  path_->textfont(FL_COURIER);
  path_->textsize(12);
  path_buffer_->text(kClickText);
  end();
  // Resizable: layout() places every widget for the window's size.
  resizable(nullptr);
  size_range(kMinWidth, kMinHeight);
  layout();

  error_ = new Fl_Window(520, 160, "rtview: error");
  error_box_ = new Fl_Box(10, 10, 500, 100);
  error_box_->align(FL_ALIGN_LEFT | FL_ALIGN_TOP | FL_ALIGN_INSIDE | FL_ALIGN_WRAP);
  auto* ok = new Fl_Button(420, 120, 90, 28, "OK");
  ok->callback(error_ok_cb);
  error_->end();
  error_->set_modal();
  Fl::add_timeout(kPollSeconds, poll_cb, this);
}

ViewerWindow::~ViewerWindow() {
  Fl::remove_timeout(poll_cb, this);
  session_.cancel();
  delete error_;
  path_->buffer(nullptr);
  delete path_buffer_;
}

void ViewerWindow::resize(int x, int y, int w, int h) {
  Fl_Double_Window::resize(x, y, w, h);
  layout();
}

// From the bottom up: the ray paths (a quarter of the height), the status
// (two lines), the progress bar, the panes' labels; the panes take the rest,
// one or three across.
void ViewerWindow::layout() {
  int W = w(), H = h(), inner = W - 10;
  menu_->resize(0, 0, W, 25);
  int path_h = std::max(120, (H - 62) / 4);
  path_->resize(5, H - 5 - path_h, inner, path_h);
  status_->resize(5, path_->y() - 2 - 36, inner, 36);
  progress_->resize(5, status_->y() - 2 - 16, inner, 16);
  int label_y = progress_->y() - 2 - 18, pane_h = label_y - 2 - 62;
  bool on = compare_->value() != 0;
  int third = (inner - 10) / 3;
  if (on) {
    ImageView* views[] = {view_, reference_, difference_};
    Fl_Box* labels[] = {current_label_, reference_label_, difference_label_};
    for (int k = 0; k < 3; ++k) {
      views[k]->resize(5 + k * (third + 5), 62, third, pane_h);
      labels[k]->resize(5 + k * (third + 5), label_y, third, 18);
      views[k]->show(), labels[k]->show();
    }
  } else {
    view_->resize(5, 62, inner, pane_h);
    reference_->hide(), difference_->hide(), reference_label_->hide(), difference_label_->hide();
    current_label_->hide();
  }
  init_sizes();
  redraw();
}

void ViewerWindow::for_each_view(const std::function<void(ImageView&)>& f) {
  for (ImageView* v : {view_, reference_, difference_}) f(*v);
}

void ViewerWindow::fit_views() {
  for_each_view([](ImageView& v) { v.fit(); });
}

void ViewerWindow::actual_size_views() {
  view_->set_scale(1);
  for_each_view([this](ImageView& v) { v.copy_view(*view_); });
}

void ViewerWindow::zoom_views(int steps) {
  view_->zoom(steps, view_->x() + view_->w() / 2, view_->y() + view_->h() / 2);
  for_each_view([this](ImageView& v) { v.copy_view(*view_); });
}

void ViewerWindow::set_compare(bool on) {
  compare_->value(on);
  session_.set_compare(on);  // a render under way renders the reference after its image
  compared_generation_ = 0;  // fill the views on the next poll
  layout();
  // The compare view renders its own 3dla reference: render again for it.
  if (on && session_.status().state == RenderState::Done && !session_.comparison()) rerender();
}

void ViewerWindow::open(const std::string& scene) {
  scene_ = scene;
  reload_ = true;  // read the file again, even if it is the one loaded
  copy_label(("rtview: " + scene).c_str());
  rerender();
}

void ViewerWindow::rerender() {
  RenderRequest r;
  r.scene = scene_;
  r.model = models()[std::max(0, model_->value())].name;
  r.impl = kImpls[std::max(0, impl_->value())];
  r.precision = kPrecisions[std::max(0, precision_->value())];
  // An empty field is the default (the scene's, or all cores).
  std::string size = size_->typed_value(), depth = depth_->typed_value(), threads = threads_->typed_value();
  if (!size.empty() && !parse_int_pair(size, 'x', 1, r.width, r.height))
    return show_error("size: expected WxH (as 640x480), or empty for the scene's; got '" + size + "'");
  if (!depth.empty() && !parse_int(depth, 0, r.depth))
    return show_error("depth: expected a number (0..64), or empty for the scene's; got '" + depth + "'");
  if (!threads.empty() && (!parse_int(threads, 1, r.threads) || r.threads > 256))
    return show_error("threads: expected a number (1..256), or empty for all cores; got '" + threads + "'");
  r.reload = reload_ || session_.status().state == RenderState::Failed;
  reload_ = false;
  if (is_ga(r.model))
    impl_->activate();
  else
    impl_->deactivate();
  if (pixel_) {
    pixel_stale_ = true;
    path_buffer_->text(("pixel (" + std::to_string(pixel_->first) + ", " + std::to_string(pixel_->second) +
                        "): traced again at the new settings once the render is done")
                           .c_str());
  }
  if (compare_->value()) {
    reference_->clear(), difference_->clear();
    reference_line_ = "3dla " + r.precision + ": after the image";
    compare_line_.clear();
    reference_label_->copy_label(reference_line_.c_str());
    difference_label_->copy_label("");
  }
  session_.start(r);
}

bool ViewerWindow::save(const std::string& path) {
  try {
    Image image = session_.image();
    if (image.width == 0) throw std::runtime_error("nothing rendered yet");
    write_png(path, image);
    return true;
  } catch (const std::exception& e) {
    show_error(path + ": " + e.what());
    return false;
  }
}

void ViewerWindow::inspect(int x, int y) {
  // Off the UI thread: the first click after a change builds every model's world.
  path_buffer_->text(
      ("tracing pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") in every model...").c_str());
  pixel_ = {x, y};
  pixel_stale_ = false;
  path_pending_ = true;
  session_.request_ray_paths(x, y);
}

void ViewerWindow::inspect_when_done(int x, int y) {
  pixel_ = {x, y};
  pixel_stale_ = true;
}

std::string ViewerWindow::path_text() const {
  char* t = path_buffer_->text();
  std::string s = t;
  free(t);
  return s;
}

bool ViewerWindow::error_shown() const { return error_->shown() && error_->visible(); }

void ViewerWindow::show_error(const std::string& message) {
  error_message_ = message;
  error_box_->copy_label(message.c_str());
  error_->hotspot(this);
  error_->show();
}

std::string ViewerWindow::status_line(const RenderStatus& st) const {
  char buf[512];
  if (st.state == RenderState::Done) {
    char ratio[64];
    std::snprintf(ratio, sizeof ratio, "%.2fx 3dla", st.ratio_to_3dla.value_or(0));
    std::snprintf(buf, sizeof buf,
                  "%s, %dx%d, depth %d, %d threads: %llu rays\n"
                  "full %.3f s, without BSP %.3f s (thread-seconds), BSP build %.3f s; %s",
                  st.config.c_str(), st.width, st.height, st.depth, st.threads, (unsigned long long)st.rays.total(),
                  st.seconds_trace, st.seconds_replay, st.seconds_bsp_build,
                  st.ratio_to_3dla ? ratio : "no 3dla render at these settings yet");
  } else if (st.state == RenderState::Failed) {
    std::snprintf(buf, sizeof buf, "%s: failed: %s", st.config.c_str(), st.error.c_str());
  } else if (st.state == RenderState::Idle) {
    std::snprintf(buf, sizeof buf, "open a scene (File > Open)");
  } else if (st.rendering_reference) {
    std::snprintf(buf, sizeof buf, "%s: image done\nrendering the compare view's 3dla reference, %d of %d tiles",
                  st.config.c_str(), st.reference_tiles_done, st.reference_tiles_total);
  } else {
    std::snprintf(buf, sizeof buf, "%s: %s, %d of %d tiles", st.config.c_str(), state_name(st.state).c_str(),
                  st.tiles_done, st.tiles_total);
  }
  return buf;
}

// The values in effect, in the fields the user left to their defaults.
void ViewerWindow::show_fields(const RenderStatus& st) {
  if (st.width == 0 || st.generation == fields_generation_) return;
  fields_generation_ = st.generation;
  size_->show_default(std::to_string(st.width) + "x" + std::to_string(st.height));
  depth_->show_default(std::to_string(st.depth));
  threads_->show_default(std::to_string(st.threads));
}

void ViewerWindow::show_compare(const RenderStatus& st) {
  current_line_ = st.config;
  current_label_->copy_label(current_line_.c_str());
  if (auto c = session_.comparison()) {
    reference_->set(c->reference);
    difference_->set(c->difference);
    reference_line_ = c->reference_config;
    compare_line_ = "difference x16: " + std::to_string(c->pixels_over_2) + " pixels over 2/255";
  } else {
    reference_->clear();
    difference_->clear();
    reference_line_ = "3dla: not rendered at these settings";
    compare_line_.clear();
  }
  reference_label_->copy_label(reference_line_.c_str());
  difference_label_->copy_label(compare_line_.c_str());
}

void ViewerWindow::poll() {
  RenderStatus st = session_.status();  // before the frame: a Done status means every tile is published
  if (auto paths = session_.take_ray_paths()) {
    path_pending_ = false;
    // Rays of other settings are dropped: the pixel is traced again once the render is done.
    if (paths->generation != st.generation) pixel_stale_ = true;
    if (!pixel_stale_)
      path_buffer_->text(paths->error.empty() ? format_paths(paths->paths, paths->x, paths->y).c_str()
                                              : paths->error.c_str());
  }
  Image frame;
  if (session_.frame(frame, frame_version_)) view_->set(frame);
  if (st.rendering_reference) {
    progress_->maximum(float(std::max(1, st.reference_tiles_total)));
    progress_->value(float(st.reference_tiles_done));
  } else {
    progress_->maximum(float(std::max(1, st.tiles_total)));
    progress_->value(float(st.tiles_done));
  }
  if (std::string line = status_line(st); status_line_ != line) {
    status_line_ = line;
    status_->copy_label(line.c_str());
  }
  if (st.state == RenderState::Rendering || st.state == RenderState::Done) show_fields(st);
  if (st.state == RenderState::Failed && st.generation != reported_generation_) {
    reported_generation_ = st.generation;
    view_->clear();
    show_error(st.error);
  }
  if (st.state == RenderState::Done && st.generation != compared_generation_) {
    compared_generation_ = st.generation;
    if (compare_->value()) show_compare(st);
    if (!then_precision.empty()) {
      precision_->value(std::max(0, precision_->find_index(then_precision.c_str())));
      then_precision.clear();
      rerender();
      return;
    }
    if (pixel_stale_) {
      if (pixel_->first < st.width && pixel_->second < st.height) {
        inspect(pixel_->first, pixel_->second);
      } else {
        pixel_.reset();
        pixel_stale_ = false;
        path_buffer_->text(kClickText);
      }
    }
  }
  // The hooks' last step, once the render, the one after it and the ray path are shown.
  if (st.state == RenderState::Done && !save_when_done.empty() && then_precision.empty() && !pixel_stale_ &&
      !path_pending_) {
    std::string path = save_when_done;
    save_when_done.clear();
    if (save(path)) {
      std::printf("rtview: saved %s\n", path.c_str());
      five_models::fltk::print_window_id("rtview", this);
    }
  }
}

}  // namespace rt::viewer
