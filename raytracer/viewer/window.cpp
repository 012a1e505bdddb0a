#include "viewer/window.hpp"

#include <FL/Fl.H>
#include <FL/Fl_File_Chooser.H>
#include <FL/fl_draw.H>
#include <FL/x.H>

#include <algorithm>
#include <cstdio>
#include <exception>

#include "assets/image.hpp"

namespace rt::viewer {

namespace {
const char* const kModels[] = {"3dla", "3dga", "4dla", "4dga", "5dga"};
const char* const kImpls[] = {"specialized", "generic"};
const char* const kPrecisions[] = {"double", "float"};
constexpr double kPollSeconds = 0.05;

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
void error_ok_cb(Fl_Widget* b, void*) { b->window()->hide(); }

}  // namespace

ImageView::ImageView(int x, int y, int w, int h, const char* label) : Fl_Widget(x, y, w, h, label) {
  box(FL_DOWN_BOX);
  color(FL_BLACK);
}

void ImageView::set(const Image& image) {
  iw_ = image.width, ih_ = image.height;
  rgb_.resize(image.rgb.size());
  std::transform(image.rgb.begin(), image.rgb.end(), rgb_.begin(), to_byte);
  redraw();
}

void ImageView::clear() {
  iw_ = ih_ = 0;
  rgb_.clear();
  redraw();
}

int ImageView::zoom() const {
  if (iw_ <= 0 || ih_ <= 0) return 1;
  return std::max(1, std::min((w() - 4) / iw_, (h() - 4) / ih_));
}

void ImageView::draw() {
  draw_box();
  if (rgb_.empty()) return;
  int z = zoom();
  fl_push_clip(x() + 2, y() + 2, w() - 4, h() - 4);
  if (z == 1) {
    fl_draw_image(rgb_.data(), x() + 2, y() + 2, iw_, ih_, 3);
  } else {
    std::vector<std::uint8_t> big(std::size_t(iw_) * z * ih_ * z * 3);
    for (int y = 0; y < ih_ * z; ++y)
      for (int x = 0; x < iw_ * z; ++x)
        std::copy_n(&rgb_[3 * (std::size_t(y / z) * iw_ + x / z)], 3, &big[3 * (std::size_t(y) * iw_ * z + x)]);
    fl_draw_image(big.data(), x() + 2, y() + 2, iw_ * z, ih_ * z, 3);
  }
  fl_pop_clip();
}

int ImageView::handle(int event) {
  if (event == FL_PUSH && !rgb_.empty()) {
    int z = zoom(), px = (Fl::event_x() - x() - 2) / z, py = (Fl::event_y() - y() - 2) / z;
    if (px >= 0 && py >= 0 && px < iw_ && py < ih_ && on_click) on_click(px, py);
    return 1;
  }
  return Fl_Widget::handle(event);
}

ViewerWindow::ViewerWindow(int w, int h) : Fl_Double_Window(w, h, "rtview") {
  menu_ = new Fl_Menu_Bar(0, 0, w, 25);
  menu_->add("&File/&Open scene...", FL_CTRL + 'o', open_cb, this);
  menu_->add("&File/&Save PNG...", FL_CTRL + 's', save_cb, this);
  menu_->add("&File/&Quit", FL_CTRL + 'q', quit_cb, this);

  int y = 32;
  model_ = new Fl_Choice(50, y, 70, 24, "model");
  for (const char* m : kModels) model_->add(m);
  impl_ = new Fl_Choice(165, y, 110, 24, "impl");
  for (const char* i : kImpls) impl_->add(i);
  precision_ = new Fl_Choice(345, y, 75, 24, "precision");
  for (const char* p : kPrecisions) precision_->add(p);
  width_ = new Fl_Int_Input(460, y, 50, 24, "size");
  height_ = new Fl_Int_Input(525, y, 50, 24, "x");
  depth_ = new Fl_Spinner(625, y, 50, 24, "depth");
  depth_->range(-1, 64);
  depth_->value(-1);
  depth_->tooltip("recursion depth; -1: the scene's");
  threads_ = new Fl_Spinner(740, y, 50, 24, "threads");
  threads_->range(0, 256);
  threads_->value(0);
  threads_->tooltip("render threads; 0: all cores");
  width_->tooltip("image width; empty: the scene's");
  height_->tooltip("image height; empty: the scene's");
  for (Fl_Choice* c : {model_, impl_, precision_}) {
    c->value(0);
    c->callback(rerender_cb, this);
  }
  for (Fl_Int_Input* in : {width_, height_}) {
    in->when(FL_WHEN_ENTER_KEY | FL_WHEN_RELEASE);
    in->callback(rerender_cb, this);
  }
  for (Fl_Spinner* s : {depth_, threads_}) s->callback(rerender_cb, this);
  render_ = new Fl_Button(800, y, 70, 24, "Render");
  render_->callback(rerender_cb, this);
  cancel_ = new Fl_Button(875, y, 70, 24, "Cancel");
  cancel_->callback(cancel_cb, this);
  compare_ = new Fl_Light_Button(950, y, 100, 24, "Compare");
  compare_->callback(compare_cb, this);

  view_ = new ImageView(5, 62, w - 10, 420);
  view_->on_click = [this](int px, int py) { inspect(px, py); };
  reference_ = new ImageView(5, 62, 10, 420);
  difference_ = new ImageView(5, 62, 10, 420);
  current_label_ = new Fl_Box(5, 484, 10, 18);
  reference_label_ = new Fl_Box(5, 484, 10, 18);
  difference_label_ = new Fl_Box(5, 484, 10, 18);
  progress_ = new Fl_Progress(5, 504, w - 10, 16);
  progress_->selection_color(FL_BLUE);
  status_ = new Fl_Box(5, 522, w - 10, 22);
  status_->align(FL_ALIGN_LEFT | FL_ALIGN_INSIDE);
  path_buffer_ = new Fl_Text_Buffer();
  path_ = new Fl_Text_Display(5, 548, w - 10, h - 553);
  path_->buffer(path_buffer_);
  path_->textfont(FL_COURIER);
  path_->textsize(12);
  path_buffer_->text("Click a pixel to see its rays in every model.");
  end();
  resizable(view_);
  layout_views();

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

void ViewerWindow::layout_views() {
  bool on = compare_->value() != 0;
  int W = w() - 10, third = (W - 10) / 3;
  if (on) {
    view_->resize(5, 62, third, 420);
    reference_->resize(10 + third, 62, third, 420);
    difference_->resize(15 + 2 * third, 62, third, 420);
    current_label_->resize(5, 484, third, 18);
    reference_label_->resize(10 + third, 484, third, 18);
    difference_label_->resize(15 + 2 * third, 484, third, 18);
    reference_->show(), difference_->show(), reference_label_->show(), difference_label_->show();
    current_label_->show();
  } else {
    view_->resize(5, 62, W, 420);
    reference_->hide(), difference_->hide(), reference_label_->hide(), difference_label_->hide();
    current_label_->hide();
  }
  redraw();
}

void ViewerWindow::set_compare(bool on) {
  compare_->value(on);
  compared_generation_ = 0;  // fill the views on the next poll
  layout_views();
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
  r.model = kModels[std::max(0, model_->value())];
  r.impl = kImpls[std::max(0, impl_->value())];
  r.precision = kPrecisions[std::max(0, precision_->value())];
  r.width = std::atoi(width_->value());
  r.height = std::atoi(height_->value());
  if ((r.width > 0) != (r.height > 0)) {
    show_error("size: give both the width and the height, or neither (the scene's size)");
    return;
  }
  r.depth = int(depth_->value());
  r.threads = int(threads_->value());
  r.reload = reload_ || session_.status().state == RenderState::Failed;
  reload_ = false;
  if (is_ga(r.model))
    impl_->activate();
  else
    impl_->deactivate();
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
  path_pending_ = true;
  session_.request_ray_paths(x, y);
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

void ViewerWindow::poll() {
  if (auto paths = session_.take_ray_paths()) {
    path_pending_ = false;
    path_buffer_->text(paths->error.empty() ? format_paths(paths->paths, paths->x, paths->y).c_str()
                                            : paths->error.c_str());
  }
  RenderStatus st = session_.status();  // before the frame: a Done status means every tile is published
  Image frame;
  if (session_.frame(frame, frame_version_)) view_->set(frame);
  progress_->maximum(float(std::max(1, st.tiles_total)));
  progress_->value(float(st.tiles_done));
  char buf[512];
  if (st.state == RenderState::Done) {
    char ratio_text[64];
    std::snprintf(ratio_text, sizeof ratio_text, "%.2fx 3dla", st.ratio_to_3dla.value_or(0));
    std::string ratio = st.ratio_to_3dla ? ratio_text : "no 3dla render at these settings yet";
    std::snprintf(buf, sizeof buf,
                  "%s  %dx%d depth %d, %d threads: %llu rays; full %.3f s, without BSP %.3f s (thread-seconds), "
                  "BSP build %.3f s; %s",
                  st.config.c_str(), st.width, st.height, st.depth, st.threads, (unsigned long long)st.rays.total(),
                  st.seconds_trace, st.seconds_replay, st.seconds_bsp_build, ratio.c_str());
  } else if (st.state == RenderState::Failed) {
    std::snprintf(buf, sizeof buf, "%s: failed: %s", st.config.c_str(), st.error.c_str());
  } else if (st.state == RenderState::Idle) {
    std::snprintf(buf, sizeof buf, "open a scene (File > Open)");
  } else {
    std::snprintf(buf, sizeof buf, "%s: %s, %d of %d tiles", st.config.c_str(), state_name(st.state).c_str(),
                  st.tiles_done, st.tiles_total);
  }
  if (status_line_ != buf) {
    status_line_ = buf;
    status_->copy_label(buf);
  }
  if (st.state == RenderState::Failed && st.generation != reported_generation_) {
    reported_generation_ = st.generation;
    view_->clear();
    show_error(st.error);
  }
  if (st.state == RenderState::Done && st.generation != compared_generation_) {
    compared_generation_ = st.generation;
    if (compare_->value()) {
      current_line_ = st.config;
      current_label_->copy_label(current_line_.c_str());
      if (auto c = session_.comparison()) {
        reference_->set(c->reference);
        difference_->set(c->difference);
        reference_label_->copy_label(c->reference_config.c_str());
        compare_line_ = "difference x16: " + std::to_string(c->pixels_over_2) + " pixels over 2/255";
      } else {
        reference_->clear();
        difference_->clear();
        reference_label_->copy_label("3dla: not rendered at these settings yet");
        compare_line_ = "";
      }
      difference_label_->copy_label(compare_line_.c_str());
    }
    if (!then_models.empty()) {
      model_->value(std::max(0, model_->find_index(then_models.front().c_str())));
      then_models.erase(then_models.begin());
      rerender();
      return;
    }
    if (inspect_when_done) {
      inspect(inspect_when_done->first, inspect_when_done->second);
      inspect_when_done.reset();
    }
  }
  // The hooks' last step, once the render, the models after it and the ray path are shown.
  if (st.state == RenderState::Done && !save_when_done.empty() && then_models.empty() && !inspect_when_done &&
      !path_pending_) {
    std::string path = save_when_done;
    save_when_done.clear();
    if (save(path)) std::printf("rtview: saved %s\nrtview: window 0x%lx\n", path.c_str(), (unsigned long)fl_xid(this));
    std::fflush(stdout);
  }
}

}  // namespace rt::viewer
