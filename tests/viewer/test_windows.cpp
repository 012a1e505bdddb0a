// The two windows in a real X server (run by with_xvfb.sh, which starts Xvfb):
// rtview's framebuffer against the command line, cancellation, the error
// dialog, the controls, the compare view and the ray path; gaigen-ui's
// Generate against the gaigen command, and a bad spec's line highlighted.
#include <FL/Fl.H>
#include <gtest/gtest.h>
// After GoogleTest: it includes the X headers, whose None is a macro.
#include <FL/fl_draw.H>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "assets/image.hpp"
#include "core/scene.hpp"
#include "test_support.hpp"
#include "viewer/window.hpp"
#include "window.hpp"

using namespace viewer_test;

namespace {

// Runs the event loop until `done` or 60 s have passed.
template <class Pred>
bool pump_until(Pred done) {
  auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    Fl::wait(0.02);
  }
  Fl::wait(0.1);  // one more poll of the window's timer
  return true;
}

// Runs the event loop for `seconds`.
void pump_for(double seconds) {
  auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < until) Fl::wait(0.02);
}

// A left click at screen point (x, y) of widget `w`.
void click(Fl_Widget* w, int x, int y) {
  Fl::e_x = x, Fl::e_y = y;
  Fl::e_keysym = FL_Button + FL_LEFT_MOUSE;
  w->handle(FL_PUSH);
}

// Types `text` into widget `w` as the keyboard would: focus, then one key per character.
void type(Fl_Widget* w, const std::string& text) {
  Fl::focus(w);
  for (char c : text) {
    char key[2] = {c, 0};
    Fl::e_keysym = (unsigned char)c;
    Fl::e_text = key;
    Fl::e_length = 1;
    Fl::handle(FL_KEYBOARD, w->window());
  }
  Fl::e_text = const_cast<char*>("");
  Fl::e_length = 0;
}

void press_enter(Fl_Widget* w) {
  Fl::focus(w);
  Fl::e_keysym = FL_Enter;
  Fl::e_text = const_cast<char*>("\r");
  Fl::e_length = 1;
  Fl::handle(FL_KEYBOARD, w->window());
}

// A window of type W, shown, and gone after the test.
template <class W>
class WindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_NE(std::getenv("DISPLAY"), nullptr) << "run through with_xvfb.sh";
    win = std::make_unique<W>(1100, 780);
    win->show();
    Fl::wait(0.1);
  }
  void TearDown() override {
    win->hide();
    win.reset();
    Fl::wait(0.05);
  }
  std::unique_ptr<W> win;
};

class RtviewWindow : public WindowTest<rt::viewer::ViewerWindow> {
 protected:
  void SetUp() override {
    WindowTest::SetUp();
    if (HasFatalFailure()) return;
    win->threads_->set_typed("2");
  }
  // Pumps events until the render is over, then lets the window's timer
  // callback take the last tiles and the status (as the next tick would).
  bool render_done() {
    bool over = pump_until([&] {
      auto s = win->session().status().state;
      return s == rt::viewer::RenderState::Done || s == rt::viewer::RenderState::Failed;
    });
    win->poll();
    return over && win->session().status().state == rt::viewer::RenderState::Done;
  }
  // small.scene in a model on a generated algebra with the compare view on.
  bool render_ga_compared() {
    win->set_compare(true);
    win->model_->value(win->model_->find_index(ga_model().c_str()));
    win->open(kSmallScene);
    return render_done();
  }
};

}  // namespace

TEST_F(RtviewWindow, FramebufferEqualsTheCommandLineRender) {
  win->open(kSmallScene);
  ASSERT_TRUE(render_done()) << win->session().status().error;
  std::string png = command_line_render(kSmallScene, "--model 3dla", "window_3dla");
  rt::Image ref = rt::read_png(png);
  const auto& fb = win->view()->rgb();
  ASSERT_EQ(win->view()->image_width(), ref.width);
  ASSERT_EQ(win->view()->image_height(), ref.height);
  ASSERT_EQ(fb.size(), ref.rgb.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < fb.size(); ++k) differ += fb[k] != std::uint8_t(ref.rgb[k] * 255.0f + 0.5f);
  EXPECT_EQ(differ, 0u);
  // File > Save writes the same pixels.
  std::string saved = (fresh_dir("window_save") / "saved.png").string();
  ASSERT_TRUE(win->save(saved));
  EXPECT_EQ(rt::read_png(saved).rgb, ref.rgb);
  EXPECT_NE(win->status_text().find("3dla double"), std::string::npos) << win->status_text();
  EXPECT_NE(win->status_text().find("without BSP"), std::string::npos);
  EXPECT_NE(win->status_text().find("1.00x 3dla"), std::string::npos) << win->status_text();
}

TEST_F(RtviewWindow, ControlsRerenderAndTheCompareViewCounts) {
  win->open(kSmallScene);
  ASSERT_TRUE(render_done());
  win->set_compare(true);
  win->model_->value(win->model_->find_index(ga_model().c_str()));
  win->model_->do_callback();
  ASSERT_TRUE(render_done());
  EXPECT_EQ(win->session().status().config, ga_model() + " specialized double");
  EXPECT_NE(win->status_text().find("x 3dla"), std::string::npos) << win->status_text();
  auto c = win->session().comparison();
  ASSERT_TRUE(c);
  EXPECT_EQ(c->pixels_over_2, rt::compare_images(c->reference, c->current).pixels_over_2_of_255);
  EXPECT_EQ(win->compare_text(), "difference x16: " + std::to_string(c->pixels_over_2) + " pixels over 2/255");
  // Without the compare view, nothing renders 3dla at other settings.
  win->set_compare(false);
  win->size_->set_typed("32x24");
  win->size_->do_callback();
  ASSERT_TRUE(render_done());
  EXPECT_EQ(win->view()->image_width(), 32);
  EXPECT_EQ(win->session().status().width, 32);
  EXPECT_NE(win->status_text().find("no 3dla render at these settings"), std::string::npos) << win->status_text();
}

TEST_F(RtviewWindow, TheCompareViewKeepsItsReferenceAcrossAPrecisionChange) {
  ASSERT_TRUE(render_ga_compared()) << win->session().status().error;
  EXPECT_EQ(win->reference_text(), "3dla double");
  win->precision_->value(win->precision_->find_index("float"));
  win->precision_->do_callback();
  ASSERT_TRUE(render_done());
  EXPECT_EQ(win->session().status().config, ga_model() + " specialized float");
  EXPECT_EQ(win->reference_text(), "3dla float");
  // The reference pane shows 3dla float's render, the command line's.
  rt::Image ref = rt::read_png(command_line_render(kSmallScene, "--model 3dla --precision float", "window_ref_float"));
  ASSERT_EQ(win->reference_view()->image_width(), ref.width);
  std::size_t differ = 0;
  for (std::size_t k = 0; k < ref.rgb.size(); ++k)
    differ += win->reference_view()->rgb()[k] != std::uint8_t(ref.rgb[k] * 255.0f + 0.5f);
  EXPECT_EQ(differ, 0u);
  EXPECT_EQ(win->difference_view()->image_width(), 64);
  auto c = win->session().comparison();
  ASSERT_TRUE(c);
  EXPECT_EQ(win->compare_text(), "difference x16: " + std::to_string(c->pixels_over_2) + " pixels over 2/255");
  EXPECT_NE(win->status_text().find("x 3dla"), std::string::npos) << win->status_text();
}

TEST_F(RtviewWindow, ALargeImageFitsItsPaneAndClicksFindTheirPixel) {
  win->set_compare(true);  // three panes across: each narrower than the image
  win->size_->set_typed("640x480");
  win->open(kSmallScene);
  ASSERT_TRUE(render_done());
  Fl::flush();
  auto* v = win->view();
  int aw = v->w() - 4, ah = v->h() - 4;
  ASSERT_LT(aw, 640);
  // Fitted: the whole image in the pane, its aspect ratio kept, centred.
  double s = std::min(aw / 640.0, ah / 480.0);
  EXPECT_DOUBLE_EQ(v->scale(), s);
  double ox = std::floor((aw - 640 * s) / 2), oy = std::floor((ah - 480 * s) / 2);
  EXPECT_GE(ox, 0);
  EXPECT_GE(oy, 0);
  // The pixel under a screen pixel is the one its centre falls in; the
  // first and the last drawn screen pixels are the image's corners.
  int ax = v->x() + 2, ay = v->y() + 2;
  auto expected = [&](int sx, int sy) {
    return std::pair{int(std::floor((sx - ax + 0.5 - ox) / s)), int(std::floor((sy - ay + 0.5 - oy) / s))};
  };
  auto screen = [&](int px, int py) {  // the screen pixel at the centre of image pixel (px, py)
    return std::pair{ax + int(ox + (px + 0.5) * s), ay + int(oy + (py + 0.5) * s)};
  };
  int last_x = ax + int(ox + 640 * s) - 1, last_y = ay + int(oy + 480 * s) - 1;
  EXPECT_EQ(expected(ax + int(ox), ay + int(oy)), std::pair(0, 0));
  EXPECT_EQ(expected(last_x, last_y), std::pair(639, 479));
  win->make_current();
  for (auto [sx, sy] :
       {std::pair{ax + int(ox), ay + int(oy)}, {last_x, last_y}, screen(600, 450), screen(17, 401), screen(320, 3)}) {
    int gx = -1, gy = -1;
    EXPECT_TRUE(v->pixel_at(sx, sy, gx, gy));
    EXPECT_EQ(std::pair(gx, gy), expected(sx, sy)) << "at screen " << sx << "," << sy;
    // And that is the pixel drawn there.
    uchar drawn[3];
    fl_read_image(drawn, sx, sy, 1, 1);
    const std::uint8_t* p = &v->rgb()[3 * (std::size_t(gy) * 640 + gx)];
    EXPECT_EQ(std::vector<int>(drawn, drawn + 3), std::vector<int>(p, p + 3)) << "at screen " << sx << "," << sy;
  }
  // A click reports that pixel's rays.
  auto [sx, sy] = screen(600, 450);
  auto [ex, ey] = expected(sx, sy);
  EXPECT_LE(std::abs(ex - 600) + std::abs(ey - 450), 2);
  click(v, sx, sy);
  std::string tracing = "tracing pixel (" + std::to_string(ex) + ", " + std::to_string(ey) + ")";
  EXPECT_NE(win->path_text().find(tracing), std::string::npos) << win->path_text();
  ASSERT_TRUE(pump_until([&] { return win->path_text().find("ray 0:") != std::string::npos; }));
  // 1:1: one screen pixel per image pixel, every pane alike; a step right is a pixel right.
  win->actual_size_views();
  EXPECT_EQ(v->scale(), 1);
  EXPECT_EQ(win->reference_view()->scale(), 1);
  int cx = v->x() + v->w() / 2, cy = v->y() + v->h() / 2, px0, py0, px1, py1;
  ASSERT_TRUE(v->pixel_at(cx, cy, px0, py0));
  EXPECT_NEAR(px0, 320, 2);  // the image point that was at the centre stays there
  EXPECT_NEAR(py0, 240, 2);
  ASSERT_TRUE(v->pixel_at(cx + 5, cy + 7, px1, py1));
  EXPECT_EQ(std::pair(px1 - px0, py1 - py0), std::pair(5, 7));
  // Dragging with the right button pans the image under the pointer, in every pane.
  Fl::e_x = cx, Fl::e_y = cy, Fl::e_keysym = FL_Button + FL_RIGHT_MOUSE;
  v->handle(FL_PUSH);
  Fl::e_state = FL_BUTTON3;
  Fl::e_x = cx - 20, Fl::e_y = cy - 10;
  v->handle(FL_DRAG);
  Fl::e_state = 0;
  ASSERT_TRUE(v->pixel_at(cx, cy, px1, py1));
  EXPECT_EQ(std::pair(px1 - px0, py1 - py0), std::pair(20, 10));
  ASSERT_TRUE(win->difference_view()->pixel_at(win->difference_view()->x() + v->w() / 2, cy, px1, py1));
  EXPECT_EQ(std::pair(px1 - px0, py1 - py0), std::pair(20, 10));
  // Zoom in: the next whole scale.
  win->zoom_views(1);
  EXPECT_EQ(v->scale(), 2);
  win->fit_views();
  EXPECT_DOUBLE_EQ(v->scale(), s);
  // The window is resizable, and the panes follow it.
  int pane_w = v->w();
  win->resize(win->x(), win->y(), 1240, 900);
  EXPECT_GT(v->w(), pane_w);
  EXPECT_GT(v->scale(), s);
  EXPECT_LE(v->y() + v->h(), win->status_box()->y());
}

TEST_F(RtviewWindow, TypingASizeGivesNoDialogUntilTheRender) {
  win->open(kSmallScene);
  ASSERT_TRUE(render_done());
  std::uint64_t generation = win->session().status().generation;
  // The width, then on to another field and back, then the height.
  win->size_->set_typed("");
  type(win->size_, "40");
  Fl::focus(win->depth_);
  pump_for(0.3);
  type(win->size_, "x30");
  Fl::focus(win->threads_);
  pump_for(0.3);
  EXPECT_FALSE(win->error_shown()) << win->error_text();
  EXPECT_EQ(win->session().status().generation, generation);  // nothing rendered yet
  EXPECT_EQ(std::string(win->size_->value()), "40x30");
  EXPECT_TRUE(win->size_->typed());
  press_enter(win->size_);
  ASSERT_TRUE(render_done()) << win->session().status().error;
  EXPECT_FALSE(win->error_shown()) << win->error_text();
  EXPECT_EQ(win->session().status().width, 40);
  EXPECT_EQ(win->session().status().height, 30);
  // A size that is not WxH is reported when the user renders, not before.
  win->size_->set_typed("");
  type(win->size_, "40x");
  Fl::focus(win->depth_);
  pump_for(0.2);
  EXPECT_FALSE(win->error_shown());
  press_enter(win->size_);
  EXPECT_TRUE(win->error_shown());
  EXPECT_NE(win->error_text().find("size: expected WxH"), std::string::npos) << win->error_text();
}

TEST_F(RtviewWindow, TheFieldsShowTheValuesInEffect) {
  const std::string paper = std::string(PROJECT_DIR) + "/scenes/paper.scene";
  rt::SceneDesc desc = rt::parse_scene_file(paper);
  win->threads_->set_typed("");  // all cores
  win->open(paper);
  ASSERT_TRUE(pump_until([&] { return win->session().status().state != rt::viewer::RenderState::Loading; }));
  win->poll();
  rt::viewer::RenderStatus st = win->session().status();
  ASSERT_EQ(st.state, rt::viewer::RenderState::Rendering) << st.error;
  win->session().cancel();
  EXPECT_EQ(std::string(win->size_->value()), std::to_string(desc.width) + "x" + std::to_string(desc.height));
  EXPECT_EQ(std::string(win->size_->value()), "320x240");
  EXPECT_EQ(std::string(win->depth_->value()), std::to_string(desc.max_depth));
  EXPECT_EQ(std::string(win->threads_->value()), std::to_string(st.threads));
  EXPECT_GT(st.threads, 0);
  // Taken from the scene, not typed: grey, and a render keeps following the scene.
  for (rt::viewer::SettingField* f : {win->size_, win->depth_, win->threads_}) {
    EXPECT_FALSE(f->typed()) << f->label();
    EXPECT_EQ(f->textcolor(), FL_DARK3) << f->label();
  }
  // A typed value is the user's (black), and stays when the scene changes.
  win->depth_->set_typed("2");
  win->open(kSmallScene);
  ASSERT_TRUE(render_done());
  EXPECT_EQ(win->session().status().depth, 2);
  EXPECT_TRUE(win->depth_->typed());
  EXPECT_NE(win->depth_->textcolor(), FL_DARK3);
  EXPECT_EQ(std::string(win->size_->value()), "64x48");  // small.scene's
  EXPECT_FALSE(win->size_->typed());
}

TEST_F(RtviewWindow, ThePixelsRaysFollowTheSettings) {
  win->open(kSmallScene);
  ASSERT_TRUE(render_done());
  win->inspect(32, 30);
  ASSERT_TRUE(pump_until([&] { return win->path_text().find("ray 0:") != std::string::npos; })) << win->path_text();
  EXPECT_NE(win->path_text().find("3dla double"), std::string::npos);
  win->precision_->value(win->precision_->find_index("float"));
  win->precision_->do_callback();
  EXPECT_EQ(win->path_text().find("ray 0:"), std::string::npos) << "the old rays are still listed";
  ASSERT_TRUE(render_done());
  ASSERT_TRUE(pump_until([&] { return win->path_text().find("ray 0:") != std::string::npos; })) << win->path_text();
  std::string t = win->path_text();
  EXPECT_NE(t.find("pixel (32, 30)"), std::string::npos) << t;
  EXPECT_NE(t.find("3dla float"), std::string::npos) << t;
  EXPECT_EQ(t.find("double"), std::string::npos) << t;
  // A pixel outside the new image: the list is cleared.
  win->size_->set_typed("16x12");
  win->rerender();
  ASSERT_TRUE(render_done());
  EXPECT_EQ(win->path_text().find("ray 0:"), std::string::npos) << win->path_text();
  EXPECT_NE(win->path_text().find("Click a pixel"), std::string::npos) << win->path_text();
}

TEST_F(RtviewWindow, TheStatusLineFitsTheWindow) {
  ASSERT_TRUE(render_ga_compared()) << win->session().status().error;
  std::string text = win->status_text();
  EXPECT_NE(text.find("x 3dla"), std::string::npos) << text;
  Fl_Box* box = win->status_box();
  // Its text as FLTK lays it out: wrapped to the box, all of it inside.
  fl_font(box->labelfont(), box->labelsize());
  int w = box->w() - 6, h = 0;
  fl_measure(text.c_str(), w, h, 0);
  EXPECT_LE(w, box->w()) << text;
  EXPECT_LE(h, box->h()) << text;
  EXPECT_TRUE(box->align() & FL_ALIGN_WRAP);
}

TEST_F(RtviewWindow, ClickingAPixelShowsItsRaysInEveryModel) {
  win->open(kSmallScene);
  ASSERT_TRUE(render_done());
  // A click in the middle of the image view, at its zoom: the largest whole
  // one at which the 64x48 image fits the pane, centred.
  auto* v = win->view();
  int aw = v->w() - 4, ah = v->h() - 4, zoom = std::max(1, std::min(aw / 64, ah / 48));
  click(v, v->x() + 2 + (aw - 64 * zoom) / 2 + 32 * zoom + zoom / 2,
        v->y() + 2 + (ah - 48 * zoom) / 2 + 30 * zoom + zoom / 2);
  EXPECT_NE(win->path_text().find("tracing pixel (32, 30)"), std::string::npos) << win->path_text();
  ASSERT_TRUE(pump_until([&] { return win->path_text().find("ray 0:") != std::string::npos; })) << win->path_text();
  std::string t = win->path_text();
  EXPECT_NE(t.find("pixel (32, 30)"), std::string::npos) << t;
  for (const rt::ModelInfo& m : rt::models()) {
    const std::string label = rt::viewer::config_name(std::string(m.name), "specialized", "double");
    EXPECT_NE(t.find(label), std::string::npos) << label;
  }
  EXPECT_NE(t.find("largest distance between hit points"), std::string::npos);
}

TEST_F(RtviewWindow, CancelLeavesNoThreadRunning) {
  int before = thread_count();
  win->open(kSmallScene);
  ASSERT_TRUE(render_done());
  win->model_->value(win->model_->find_index(ga_model().c_str()));
  win->impl_->value(win->impl_->find_index("generic"));
  win->size_->set_typed("640x480");
  win->rerender();
  ASSERT_TRUE(pump_until([&] { return win->session().status().tiles_done >= 2; }));
  EXPECT_GT(thread_count(), before);
  Fl_Widget* cancel = nullptr;
  for (int i = 0; i < win->children(); ++i)
    if (win->child(i)->label() && std::string(win->child(i)->label()) == "Cancel") cancel = win->child(i);
  ASSERT_TRUE(cancel);
  cancel->do_callback();
  EXPECT_EQ(win->session().status().state, rt::viewer::RenderState::Cancelled);
  EXPECT_EQ(thread_count(), before);
  Fl::wait(0.1);
  EXPECT_NE(win->status_text().find("cancelled"), std::string::npos) << win->status_text();
}

TEST_F(RtviewWindow, ASceneErrorGivesTheDialogNotAnExit) {
  std::string bad = std::string(RT_TEST_DATA_DIR) + "/bad-keyword.scene";
  win->open(bad);
  ASSERT_TRUE(pump_until([&] { return win->error_shown(); }));
  EXPECT_NE(win->error_text().find("bad-keyword.scene:"), std::string::npos) << win->error_text();
  EXPECT_TRUE(win->shown());
  // The viewer goes on: the next scene renders.
  win->open(kSmallScene);
  EXPECT_TRUE(render_done());
}

namespace {
using GaigenUiWindow = WindowTest<gaigen::ui::GaigenWindow>;
const std::string kE3ga = std::string(PROJECT_DIR) + "/algebras/e3ga.gaspec";
}  // namespace

TEST_F(GaigenUiWindow, GenerateWritesWhatTheCommandWrites) {
  auto cli = fresh_dir("ui_cli"), ui = fresh_dir("ui_window");
  Outcome r = run_command(std::string(GAIGEN_EXE) + " " + kE3ga + " --out " + cli.string());
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(win->open(kE3ga));
  EXPECT_GT(win->types_->size(), 3);
  EXPECT_GT(win->functions_->size(), 3);
  EXPECT_EQ(win->editor_text(), read_file(kE3ga));
  win->out_dir_->value(ui.c_str());
  win->generate_->do_callback();
  for (const char* f : {"e3ga.hpp", "e3ga.cpp", "e3ga_testing.hpp"}) {
    std::string a = read_file(cli / f);
    EXPECT_FALSE(a.empty());
    EXPECT_TRUE(a == read_file(ui / f)) << f << " differs from the command's";
  }
  EXPECT_NE(win->log_text().find("generated code: e3ga.hpp"), std::string::npos) << win->log_text();
}

TEST_F(GaigenUiWindow, ABadSpecHighlightsItsLine) {
  ASSERT_TRUE(win->open(kE3ga));
  EXPECT_EQ(win->highlighted_line(), 0);
  std::string text = win->editor_text();
  // Line 4 of the text becomes a type of an unknown blade.
  std::size_t at = 0;
  for (int i = 0; i < 3; ++i) at = text.find('\n', at) + 1;
  text.insert(at, "type broken = e1 e7\n");
  win->set_editor_text(text);
  EXPECT_EQ(win->highlighted_line(), 4);
  EXPECT_EQ(win->document().error()->line, 4);
  EXPECT_NE(std::string(win->error_->label()).find("e3ga.gaspec:4:"), std::string::npos) << win->error_->label();
  // Generate refuses it, with the location.
  win->out_dir_->value(fresh_dir("ui_bad").c_str());
  win->generate_->do_callback();
  EXPECT_NE(win->log_text().find("e3ga.gaspec:4:"), std::string::npos) << win->log_text();
  // Fixed, the highlight goes.
  text.erase(at, std::string("type broken = e1 e7\n").size());
  win->set_editor_text(text);
  EXPECT_EQ(win->highlighted_line(), 0);
}

TEST_F(GaigenUiWindow, ABadSpecFileOpensWithTheCommandsErrorLineHighlighted) {
  const std::string bad = std::string(PROJECT_DIR) + "/tests/gaigen/bad/duplicate_type.gaspec";
  Outcome r = run_command(std::string(GAIGEN_EXE) + " " + bad + " --summary");
  ASSERT_EQ(r.status, 1) << r.output;
  gaigen::ui::ErrorAt cli = gaigen::ui::locate(r.output.substr(0, r.output.find('\n')), bad);
  ASSERT_GT(cli.line, 1) << r.output;
  ASSERT_TRUE(win->open(bad));
  EXPECT_EQ(win->highlighted_line(), cli.line);
  EXPECT_EQ(std::string(win->error_->label()), r.output.substr(0, r.output.find('\n')));
  EXPECT_EQ(win->editor_text(), read_file(bad));
}

TEST_F(GaigenUiWindow, EditingThroughTheListsKeepsTheTextInSync) {
  win->new_spec();
  int types = win->types_->size();
  win->type_name_->value("pair");
  win->type_blades_->value("e1 e2");
  win->add_type_->do_callback();
  EXPECT_EQ(win->types_->size(), types + 1);
  EXPECT_NE(win->editor_text().find("type pair = e1 e2"), std::string::npos);
  win->function_words_->value("op pair pair");
  win->add_function_->do_callback();
  EXPECT_NE(win->editor_text().find("function op pair pair"), std::string::npos);
  win->functions_->value(win->functions_->size());
  win->remove_function_->do_callback();
  EXPECT_EQ(win->editor_text().find("function op pair pair"), std::string::npos);
  win->metric_a_->value("e3");
  win->metric_b_->value("e3");
  win->metric_value_->value("-1");
  win->set_metric_->do_callback();
  EXPECT_NE(win->editor_text().find("metric e3.e3 = -1"), std::string::npos);
  EXPECT_EQ(win->editor_text(), win->document().text());
}

TEST_F(GaigenUiWindow, LoadProfileListsAndApplies) {
  win->new_spec();
  auto path = fresh_dir("ui_profile") / "untitled.profile";
  {
    std::ofstream out(path);
    out << "gaigen-profile 2\nalgebra untitled\ngenerator 1.0.0\nspec-hash " << win->document().spec().hash
        << "\nfallback 40 double @1 gp vector bivector\nuncalled double gp vector vector\nend\n";
  }
  win->profile_path_->value(path.c_str());
  win->load_profile_->do_callback();
  ASSERT_TRUE(win->apply_profile_->active()) << win->log_text();
  bool listed = false;
  for (int i = 1; i <= win->report_->size(); ++i)
    listed = listed ||
             std::string(win->report_->text(i)).find("40 calls  double  @1  gp vector bivector") != std::string::npos;
  EXPECT_TRUE(listed);
  win->remove_unused_->value(1);
  win->apply_profile_->do_callback();
  EXPECT_NE(win->editor_text().find("function gp vector bivector"), std::string::npos) << win->editor_text();
  EXPECT_EQ(win->editor_text().find("function gp vector vector"), std::string::npos);
  EXPECT_TRUE(win->document().ok());
}
