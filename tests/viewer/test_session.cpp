// rtview's logic without a window: the render session (progressive tiles off
// the calling thread, cancellation, the ratio to 3dla, the compare view,
// errors) and the ray paths of a pixel.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>

#include "assets/image.hpp"
#include "test_support.hpp"
#include "viewer/ray_path.hpp"
#include "viewer/session.hpp"

using namespace rt::viewer;
using namespace viewer_test;

namespace {

RenderRequest small(const std::string& model, const std::string& impl = "specialized",
                    const std::string& precision = "double") {
  RenderRequest r;
  r.scene = kSmallScene;
  r.model = model, r.impl = impl, r.precision = precision;
  r.threads = 2;
  return r;
}

// Every channel of `image` as write_png stores it equals the PNG's byte.
void expect_equal_to_png(const rt::Image& image, const std::string& png) {
  ASSERT_EQ(png.find("failed"), std::string::npos) << png;
  rt::Image ref = rt::read_png(png);
  ASSERT_EQ(image.width, ref.width);
  ASSERT_EQ(image.height, ref.height);
  std::size_t differ = 0;
  for (std::size_t k = 0; k < ref.rgb.size(); ++k)
    differ += to_byte(image.rgb[k]) != std::uint8_t(ref.rgb[k] * 255.0f + 0.5f);
  EXPECT_EQ(differ, 0u) << "channels that differ from " << png;
}

}  // namespace

TEST(Session, RendersWhatTheCommandLineRenders) {
  RenderSession s;
  s.start(small("3dla"));
  s.wait();
  RenderStatus st = s.status();
  ASSERT_EQ(st.state, RenderState::Done) << st.error;
  EXPECT_EQ(st.width, 64);
  EXPECT_EQ(st.height, 48);
  EXPECT_EQ(st.tiles_done, st.tiles_total);
  EXPECT_EQ(st.rays.primary, 64u * 48u);
  EXPECT_GT(st.rays.shadow, 0u);
  EXPECT_GT(st.seconds_trace, 0);
  EXPECT_GT(st.seconds_replay, 0);
  ASSERT_TRUE(st.ratio_to_3dla);  // itself: the last 3dla render at these settings
  EXPECT_DOUBLE_EQ(*st.ratio_to_3dla, 1.0);
  expect_equal_to_png(s.image(), command_line_render(kSmallScene, "--model 3dla", "session_3dla"));
}

TEST(Session, GaModelAtAnotherSizeAndDepthMatchesTheCommandLine) {
  RenderSession s;
  RenderRequest r = small(ga_model(), "generic", "float");
  r.width = 40, r.height = 30, r.depth = 2;
  s.start(r);
  s.wait();
  ASSERT_EQ(s.status().state, RenderState::Done) << s.status().error;
  expect_equal_to_png(s.image(), command_line_render(kSmallScene,
                                                     "--model " + ga_model() +
                                                         " --impl generic --precision float --size 40x30 "
                                                         "--depth 2",
                                                     "session_ga"));
}

TEST(Session, RatioAndComparisonAgainstTheLast3dlaRender) {
  RenderSession s;
  s.start(small(plain_model()));
  s.wait();
  EXPECT_FALSE(s.status().ratio_to_3dla);  // no 3dla render yet
  EXPECT_FALSE(s.comparison());
  s.start(small("3dla"));
  s.wait();
  s.start(small(plain_model()));
  s.wait();
  RenderStatus st = s.status();
  ASSERT_EQ(st.state, RenderState::Done);
  ASSERT_TRUE(st.ratio_to_3dla);
  EXPECT_GT(*st.ratio_to_3dla, 0);
  auto c = s.comparison();
  ASSERT_TRUE(c);
  EXPECT_EQ(c->reference_config, "3dla double");
  rt::ImageDiff d = rt::compare_images(c->reference, c->current);
  EXPECT_EQ(c->pixels_over_2, d.pixels_over_2_of_255);
  EXPECT_EQ(c->difference.width, 64);
  // Other settings have no 3dla render.
  RenderRequest other = small(plain_model());
  other.depth = 1;
  s.start(other);
  s.wait();
  EXPECT_FALSE(s.status().ratio_to_3dla);
}

TEST(Session, WithCompareOnItRendersItsOwnReference) {
  RenderSession s;
  s.set_compare(true);
  // A change of precision, then of implementation, with Compare on: each
  // render brings 3dla's at its own settings, the command line's image.
  for (auto [impl, precision] : {std::pair{"specialized", "double"}, {"specialized", "float"}, {"generic", "float"}}) {
    s.start(small(ga_model(), impl, precision));
    s.wait();
    RenderStatus st = s.status();
    ASSERT_EQ(st.state, RenderState::Done) << st.error;
    EXPECT_FALSE(st.rendering_reference);
    ASSERT_TRUE(st.ratio_to_3dla) << impl << " " << precision;
    EXPECT_GT(*st.ratio_to_3dla, 0);
    auto c = s.comparison();
    ASSERT_TRUE(c) << impl << " " << precision;
    EXPECT_EQ(c->reference_config, std::string("3dla ") + precision);
    expect_equal_to_png(c->reference,
                        command_line_render(kSmallScene, std::string("--model 3dla --precision ") + precision,
                                            std::string("session_reference_") + precision));
    expect_equal_to_png(
        c->current,
        command_line_render(kSmallScene, "--model " + ga_model() + " --impl " + impl + " --precision " + precision,
                            "session_current"));
    rt::Image diff = rt::difference_image(c->reference, c->current, 16);
    EXPECT_EQ(c->difference.rgb, diff.rgb);
    EXPECT_EQ(c->pixels_over_2, rt::compare_images(c->reference, c->current).pixels_over_2_of_255);
  }
  // The reference of each setting is kept: Compare off, the ratio is still there.
  s.set_compare(false);
  s.start(small(plain_model(), "none", "float"));
  s.wait();
  EXPECT_TRUE(s.status().ratio_to_3dla);
  EXPECT_EQ(s.comparison()->reference_config, "3dla float");
}

TEST(Session, CompareTurnedOnDuringARenderBringsTheReference) {
  RenderSession s;
  RenderRequest r = small(plain_model());
  r.width = 320, r.height = 240;
  s.start(r);
  while (s.status().tiles_done < 1 && s.busy()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  s.set_compare(true);
  RenderStatus st = s.status();
  ASSERT_LT(st.tiles_done, st.tiles_total) << "the image was done before Compare was turned on";
  s.wait();
  ASSERT_EQ(s.status().state, RenderState::Done) << s.status().error;
  auto c = s.comparison();
  ASSERT_TRUE(c);
  EXPECT_EQ(c->reference_config, "3dla double");
  EXPECT_EQ(c->pixels_over_2, rt::compare_images(c->reference, c->current).pixels_over_2_of_255);
}

TEST(Session, CancelStopsTheReferenceToo) {
  int before = thread_count();
  RenderSession s;
  RenderRequest r = small(plain_model());
  r.width = 640, r.height = 480;
  s.set_compare(true);
  s.start(r);
  auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!(s.status().rendering_reference && s.status().reference_tiles_done >= 2) &&
         s.status().state != RenderState::Failed && s.status().state != RenderState::Done &&
         std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  RenderStatus st = s.status();
  ASSERT_TRUE(st.rendering_reference) << rt::viewer::state_name(st.state) << " " << st.error;
  EXPECT_EQ(st.tiles_done, st.tiles_total);  // the image is done
  s.cancel();
  st = s.status();
  EXPECT_EQ(st.state, RenderState::Cancelled);
  EXPECT_FALSE(st.rendering_reference);
  EXPECT_LT(st.reference_tiles_done, st.reference_tiles_total);
  EXPECT_FALSE(s.busy());
  EXPECT_EQ(thread_count(), before);
  EXPECT_FALSE(s.comparison());
  // Nothing of the cancelled reference is kept.
  s.set_compare(false);
  r.width = 32, r.height = 24;
  s.start(r);
  s.wait();
  EXPECT_FALSE(s.status().ratio_to_3dla);
}

TEST(Session, CancelStopsEveryThread) {
  int before = thread_count();
  RenderSession s;
  RenderRequest r = small(ga_model(), "generic", "double");
  r.width = 640, r.height = 480;  // long enough to cancel in the middle
  s.set_compare(true);            // and the reference is not started
  s.start(r);
  auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (s.status().tiles_done < 2 && s.status().state != RenderState::Failed &&
         std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_EQ(s.status().state, RenderState::Rendering) << s.status().error;
  EXPECT_GT(thread_count(), before);
  s.cancel();
  RenderStatus st = s.status();
  EXPECT_EQ(st.state, RenderState::Cancelled);
  EXPECT_LT(st.tiles_done, st.tiles_total);
  EXPECT_EQ(st.reference_tiles_done, 0);
  EXPECT_FALSE(s.busy());
  EXPECT_EQ(thread_count(), before);
}

TEST(Session, ANewRenderCancelsTheOneUnderWay) {
  int before = thread_count();
  RenderSession s;
  RenderRequest big = small(ga_model(), "generic");
  big.width = 640, big.height = 480;
  std::uint64_t g1 = s.start(big);
  std::uint64_t g2 = s.start(small("3dla"));
  EXPECT_EQ(g2, g1 + 1);
  s.wait();
  EXPECT_EQ(s.status().state, RenderState::Done);
  EXPECT_EQ(s.status().config, "3dla double");
  EXPECT_EQ(s.status().width, 64);
  EXPECT_EQ(thread_count(), before);
}

TEST(Session, SceneErrorsAreAStatusWithTheirLine) {
  RenderSession s;
  RenderRequest r = small("3dla");
  r.scene = std::string(RT_TEST_DATA_DIR) + "/bad-keyword.scene";
  s.start(r);
  s.wait();
  RenderStatus st = s.status();
  EXPECT_EQ(st.state, RenderState::Failed);
  EXPECT_NE(st.error.find("bad-keyword.scene:"), std::string::npos) << st.error;
  r.scene = "/nonexistent/x.scene";
  s.start(r);
  s.wait();
  EXPECT_EQ(s.status().state, RenderState::Failed);
  EXPECT_NE(s.status().error.find("/nonexistent/x.scene"), std::string::npos) << s.status().error;
  // And the session goes on.
  s.start(small("3dla"));
  s.wait();
  EXPECT_EQ(s.status().state, RenderState::Done);
}

TEST(Session, IntegerFieldsParseWholly) {
  int a = 0, b = 0;
  EXPECT_TRUE(parse_int_pair("640x480", 'x', 1, a, b));
  EXPECT_EQ(std::pair(a, b), std::pair(640, 480));
  for (const char* bad : {"640", "640x", "x480", "0x10", "64x48x2", "6a0x480", "640x480 ", "99999x2"})
    EXPECT_FALSE(parse_int_pair(bad, 'x', 1, a, b)) << bad;
  EXPECT_TRUE(parse_int_pair("0,7", ',', 0, a, b));
  EXPECT_TRUE(parse_int("12", 0, a));
  EXPECT_EQ(a, 12);
  EXPECT_FALSE(parse_int("", 0, a));
  EXPECT_FALSE(parse_int("-1", 0, a));
}

TEST(Session, BadSettingsAreAStatus) {
  RenderSession s;
  RenderRequest r = small("3dla");
  r.depth = 65;
  s.start(r);
  s.wait();
  EXPECT_EQ(s.status().state, RenderState::Failed);
  EXPECT_NE(s.status().error.find("depth"), std::string::npos) << s.status().error;
  r = small("6dga");
  s.start(r);
  s.wait();
  EXPECT_EQ(s.status().state, RenderState::Failed);
  EXPECT_NE(s.status().error.find("6dga"), std::string::npos);
}

TEST(Session, EveryConfigurationIsBuilt) {
  for (const rt::Config& c : rt::configs())
    EXPECT_TRUE(find_engine(std::string(c.model), std::string(rt::impl_name(c.impl)),
                            std::string(rt::precision_name(c.precision))))
        << c.label();
  EXPECT_EQ(engines().size(), rt::configs().size());
}

TEST(RayPaths, ThePixelsRaysInEveryModel) {
  RenderSession s;
  EXPECT_THROW(s.ray_paths(0, 0), std::runtime_error);
  s.start(small("3dla"));
  s.wait();
  EXPECT_THROW(s.ray_paths(64, 0), std::out_of_range);
  // The centre of small.scene: the teapot, lit, with reflections.
  std::vector<RayPath> paths = s.ray_paths(32, 30);
  ASSERT_EQ(paths.size(), rt::models().size());
  const std::string last = config_name(std::string(rt::models().back().name), "specialized", "double");
  EXPECT_EQ(paths[0].config, "3dla double");
  EXPECT_EQ(paths.back().config, last);
  rt::Image image = s.image();
  for (const RayPath& p : paths) {
    ASSERT_GE(p.steps.size(), 2u) << p.config;
    EXPECT_EQ(p.steps[0].kind, rt::RayKind::Primary);
    EXPECT_TRUE(p.steps[0].hit);
  }
  // The 3dla path's colour is the rendered pixel's.
  for (int k = 0; k < 3; ++k) EXPECT_EQ(to_byte(paths[0].color[k]), to_byte(image.at(32, 30)[k]));
  std::vector<PathRow> rows = align_paths(paths);
  ASSERT_FALSE(rows.empty());
  EXPECT_FALSE(rows[0].differs);          // the same face in every model
  EXPECT_LT(rows[0].max_distance, 1e-6);  // and the same point, to double precision, on a 10-unit scene
  double far = 0;
  for (const RayPath& p : paths) far = std::max(far, std::abs(p.steps[0].point[2]) + std::abs(p.steps[0].point[0]));
  EXPECT_GT(far, 0.01);  // a real point, not the origin
  std::string text = format_paths(paths, 32, 30);
  EXPECT_NE(text.find("pixel (32, 30)"), std::string::npos);
  EXPECT_NE(text.find("ray 0: primary, depth 0"), std::string::npos) << text;
  EXPECT_NE(text.find(last), std::string::npos);
}

TEST(RayPaths, RequestedOffTheCallingThread) {
  RenderSession s;
  s.start(small("3dla"));
  s.wait();
  EXPECT_FALSE(s.take_ray_paths());
  s.request_ray_paths(32, 30);
  std::optional<RenderSession::PathResult> r;
  for (int i = 0; i < 6000 && !r; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    r = s.take_ray_paths();
  }
  ASSERT_TRUE(r);
  EXPECT_EQ(r->x, 32);
  EXPECT_TRUE(r->error.empty()) << r->error;
  EXPECT_EQ(r->paths.size(), rt::models().size());  // one per model of the registry
  EXPECT_FALSE(s.take_ray_paths());                 // handed over once
  s.request_ray_paths(99, 0);
  for (int i = 0; i < 6000 && !(r = s.take_ray_paths()); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ASSERT_TRUE(r);
  EXPECT_NE(r->error.find("outside the 64x48 image"), std::string::npos) << r->error;
}

TEST(RayPaths, AlignmentFlagsWhereModelsDiffer) {
  RayStep a;
  a.hit = true, a.face = 5, a.point = {0, 0, 0};
  RayStep b = a;
  b.point = {3, 4, 0};
  RayStep c = a;
  c.face = 6, c.point = {0, 0, 1};
  RayPath p1{"one", {a, a}, {}}, p2{"two", {b}, {}}, p3{"three", {c, a}, {}};
  std::vector<PathRow> rows = align_paths({p1, p2});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[0].max_distance, 5.0);
  EXPECT_FALSE(rows[0].differs);  // same face, other point
  EXPECT_TRUE(rows[1].differs);   // "two" has no second ray
  EXPECT_FALSE(rows[1].steps[1]);
  rows = align_paths({p1, p3});
  EXPECT_TRUE(rows[0].differs);  // another face
  EXPECT_DOUBLE_EQ(rows[0].max_distance, 1.0);
  EXPECT_NE(format_paths({p1, p2}, 1, 2).find("(no such ray)"), std::string::npos);
}
