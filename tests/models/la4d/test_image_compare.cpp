// rt_image_compare (raytracer/tools/image_compare.hpp) and the imgdiff
// command: the counts on hand-made images, the PNG quantisation, the
// difference image, and imgdiff's output and exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <string>

#include "assets/image.hpp"
#include "tools/image_compare.hpp"

namespace {

rt::Image gray(int w, int h, float v) {
  rt::Image img = rt::make_image(w, h);
  for (float& c : img.rgb) c = v;
  return img;
}

TEST(ImageCompare, IdenticalImagesHaveNoDifference) {
  rt::Image a = gray(8, 4, 0.5f);
  rt::ImageDiff d = rt::compare_images(a, a);
  EXPECT_EQ(d.pixels, 32u);
  EXPECT_EQ(d.nan_or_black_where_reference_is_not, 0u);
  EXPECT_EQ(d.pixels_over_2_of_255, 0u);
  EXPECT_EQ(d.mean_abs_diff, 0);
  EXPECT_EQ(d.max_abs_diff, 0);
}

TEST(ImageCompare, CountsChannelsOnTheEightBitValues) {
  rt::Image a = gray(10, 10, 100 / 255.f), b = a;
  b.at(1, 1)[2] = 103 / 255.f;     // 3 off in one channel: counted
  b.at(2, 2)[0] = 98 / 255.f;      // 2 off: not counted
  b.at(3, 3)[1] = 100.4f / 255.f;  // rounds to the same byte
  rt::ImageDiff d = rt::compare_images(a, b);
  EXPECT_EQ(d.pixels_over_2_of_255, 1u);
  EXPECT_DOUBLE_EQ(d.max_abs_diff, 3);
  EXPECT_DOUBLE_EQ(d.mean_abs_diff, 5.0 / 300);
  EXPECT_DOUBLE_EQ(d.fraction_over_2_of_255(), 0.01);
  // Out-of-range values are clamped as write_png does.
  rt::Image c = gray(1, 1, 1.f), e = gray(1, 1, 7.f);
  EXPECT_EQ(rt::compare_images(c, e).max_abs_diff, 0);
}

TEST(ImageCompare, NanOrBlackOnlyWhereTheReferenceIsNot) {
  rt::Image ref = gray(4, 1, 0.5f), img = ref;
  ref.at(0, 0)[0] = ref.at(0, 0)[1] = ref.at(0, 0)[2] = 0;  // black in both: not counted
  img.at(0, 0)[0] = img.at(0, 0)[1] = img.at(0, 0)[2] = 0;
  img.at(1, 0)[0] = img.at(1, 0)[1] = img.at(1, 0)[2] = 0.001f;  // black after quantisation
  img.at(2, 0)[1] = std::numeric_limits<float>::quiet_NaN();
  rt::ImageDiff d = rt::compare_images(ref, img);
  EXPECT_EQ(d.nan_or_black_where_reference_is_not, 2u);
  EXPECT_EQ(d.pixels_over_2_of_255, 2u);  // NaN counts as 0
  // Black in the reference but not in the image is a difference, not this count.
  EXPECT_EQ(rt::compare_images(img, ref).nan_or_black_where_reference_is_not, 0u);
}

TEST(ImageCompare, DifferentSizesThrow) {
  EXPECT_THROW(rt::compare_images(gray(2, 3, 0), gray(3, 2, 0)), std::invalid_argument);
  EXPECT_THROW(rt::difference_image(gray(2, 3, 0), gray(2, 2, 0), 1), std::invalid_argument);
}

TEST(ImageCompare, DifferenceImageIsAmplifiedAndMarksNan) {
  rt::Image a = gray(2, 1, 0.5f), b = a;
  b.at(0, 0)[0] = a.at(0, 0)[0] + 4 / 255.f;
  b.at(1, 0)[2] = std::numeric_limits<float>::quiet_NaN();
  rt::Image d = rt::difference_image(a, b, 10);
  EXPECT_NEAR(d.at(0, 0)[0], 40 / 255.f, 1e-6);
  EXPECT_EQ(d.at(0, 0)[1], 0);
  EXPECT_EQ(d.at(1, 0)[0], 1);  // magenta
  EXPECT_EQ(d.at(1, 0)[1], 0);
  EXPECT_EQ(d.at(1, 0)[2], 1);
}

TEST(ImageCompare, APngRoundTripHasNoDifference) {
  rt::Image a = rt::make_image(16, 16);
  for (std::size_t i = 0; i < a.rgb.size(); ++i) a.rgb[i] = float(std::fmod(i * 0.3719, 1.0));
  auto path = std::filesystem::temp_directory_path() / "rt_image_compare_roundtrip.png";
  rt::write_png(path.string(), a);
  rt::ImageDiff d = rt::compare_images(a, rt::read_png(path.string()));
  std::filesystem::remove(path);
  EXPECT_EQ(d.max_abs_diff, 0);
}

// ---- the imgdiff command ----

struct Result {
  int rc;
  std::string out;
};

Result run(const std::string& args) {
  std::string cmd = std::string(IMGDIFF) + " " + args + " 2>&1";
  Result r{-1, {}};
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) r.out += buf;
  int status = pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class Imgdiff : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() / ("imgdiff_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    rt::Image a = gray(20, 10, 0.5f), b = a;
    b.at(3, 4)[1] = 0.6f;
    b.at(5, 5)[0] = b.at(5, 5)[1] = b.at(5, 5)[2] = 0;
    rt::write_png(f("a.png"), a);
    rt::write_png(f("b.png"), b);
    rt::write_png(f("small.png"), gray(4, 4, 0.5f));
    std::FILE* t = std::fopen(f("text.png").c_str(), "w");
    std::fputs("not a png\n", t);
    std::fclose(t);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::string f(const std::string& name) const { return (dir / name).string(); }
  std::filesystem::path dir;
};

TEST_F(Imgdiff, PrintsTheCountsAndWritesTheDifference) {
  Result r = run(f("a.png") + " " + f("b.png") + " --diff " + f("d.png") + " --gain 4");
  EXPECT_EQ(r.rc, 0) << r.out;
  EXPECT_NE(r.out.find("pixels                               200"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("nan_or_black_where_reference_is_not  1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("pixels_over_2_of_255                 2 (1.0000%)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("max_abs_diff                         128 /255"), std::string::npos) << r.out;
  rt::Image d = rt::read_png(f("d.png"));
  EXPECT_EQ(d.width, 20);
  EXPECT_NEAR(d.at(3, 4)[1], 4 * 25 / 255.f, 0.5 / 255);  // bytes 128 and 153
  EXPECT_EQ(d.at(5, 5)[0], 1);
  // Identical images: exit 0 too.
  EXPECT_EQ(run(f("a.png") + " " + f("a.png")).rc, 0);
}

TEST_F(Imgdiff, BadUsageIsExitTwo) {
  EXPECT_EQ(run("").rc, 2);
  EXPECT_EQ(run(f("a.png")).rc, 2);
  EXPECT_EQ(run(f("a.png") + " " + f("b.png") + " " + f("b.png")).rc, 2);
  EXPECT_EQ(run(f("a.png") + " " + f("b.png") + " --colour").rc, 2);
  EXPECT_EQ(run(f("a.png") + " " + f("b.png") + " --diff").rc, 2);
  EXPECT_EQ(run(f("a.png") + " " + f("b.png") + " --gain 2").rc, 2);
  Result r = run(f("a.png") + " " + f("b.png") + " --diff " + f("d.png") + " --gain zero");
  EXPECT_EQ(r.rc, 2);
  EXPECT_NE(r.out.find("--gain"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(f("d.png")));
}

TEST_F(Imgdiff, UnreadableOrDifferentSizeIsExitOne) {
  Result r = run(f("a.png") + " " + f("missing.png"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find(f("missing.png") + ":"), std::string::npos) << r.out;
  r = run(f("text.png") + " " + f("a.png"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find(f("text.png") + ": not a PNG"), std::string::npos) << r.out;
  r = run(f("a.png") + " " + f("small.png") + " --diff " + f("d.png"));
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.out.find(f("small.png") + ": size 4x4 differs from"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(f("d.png")));
}

}  // namespace
