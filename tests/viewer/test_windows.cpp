// The two windows in a real X server (run by with_xvfb.sh, which starts Xvfb):
// rtview's framebuffer against the command line, cancellation, the error
// dialog, the controls, the compare view and the ray path; gaigen-ui's
// Generate against the gaigen command, and a bad spec's line highlighted.
#include <FL/Fl.H>
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>

#include "assets/image.hpp"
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
    win->threads_->value(2);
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
  win->model_->value(win->model_->find_index("5dga"));
  win->model_->do_callback();
  ASSERT_TRUE(render_done());
  EXPECT_EQ(win->session().status().config, "5dga specialized double");
  EXPECT_NE(win->status_text().find("x 3dla"), std::string::npos) << win->status_text();
  auto c = win->session().comparison();
  ASSERT_TRUE(c);
  EXPECT_EQ(c->pixels_over_2, rt::compare_images(c->reference, c->current).pixels_over_2_of_255);
  EXPECT_EQ(win->compare_text(), "difference x16: " + std::to_string(c->pixels_over_2) + " pixels over 2/255");
  win->width_->value("32");
  win->height_->value("24");
  win->width_->do_callback();
  ASSERT_TRUE(render_done());
  EXPECT_EQ(win->view()->image_width(), 32);
  EXPECT_EQ(win->session().status().width, 32);
  EXPECT_NE(win->status_text().find("no 3dla render at these settings"), std::string::npos) << win->status_text();
}

TEST_F(RtviewWindow, ClickingAPixelShowsItsRaysInEveryModel) {
  win->open(kSmallScene);
  ASSERT_TRUE(render_done());
  // A click in the middle of the image view, at its zoom.
  auto* v = win->view();
  int zoom = std::max(1, std::min((v->w() - 4) / 64, (v->h() - 4) / 48));
  Fl::e_x = v->x() + 2 + 32 * zoom + zoom / 2;
  Fl::e_y = v->y() + 2 + 30 * zoom + zoom / 2;
  v->handle(FL_PUSH);
  EXPECT_NE(win->path_text().find("tracing pixel (32, 30)"), std::string::npos) << win->path_text();
  ASSERT_TRUE(pump_until([&] { return win->path_text().find("ray 0:") != std::string::npos; })) << win->path_text();
  std::string t = win->path_text();
  EXPECT_NE(t.find("pixel (32, 30)"), std::string::npos) << t;
  for (const char* m :
       {"3dla double", "3dga specialized double", "4dla double", "4dga specialized double", "5dga specialized double"})
    EXPECT_NE(t.find(m), std::string::npos) << m;
  EXPECT_NE(t.find("largest distance between hit points"), std::string::npos);
}

TEST_F(RtviewWindow, CancelLeavesNoThreadRunning) {
  int before = thread_count();
  win->open(kSmallScene);
  ASSERT_TRUE(render_done());
  win->model_->value(win->model_->find_index("5dga"));
  win->impl_->value(win->impl_->find_index("generic"));
  win->width_->value("640");
  win->height_->value("480");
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
