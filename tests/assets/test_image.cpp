#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <vector>

#include "assets/error.hpp"
#include "assets/image.hpp"
#include "test_support.hpp"

namespace rt {
namespace {

// The names in a directory, hidden ones too, sorted.
std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

Image gradient_image(int w, int h) {
  Image image = make_image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = image.at(x, y);
      p[0] = float(x) / (w - 1);
      p[1] = float(y) / (h - 1);
      p[2] = float((x * 7 + y * 13) % 256) / 255.0f;
    }
  return image;
}

TEST(Png, RoundTripIsExactToOneLevel) {
  test::ScratchDir dir;
  const Image original = gradient_image(37, 23);  // odd sizes catch row-stride mistakes
  write_png(dir.file("round.png"), original);
  const Image back = read_png(dir.file("round.png"));
  ASSERT_EQ(back.width, 37);
  ASSERT_EQ(back.height, 23);
  ASSERT_EQ(back.rgb.size(), original.rgb.size());
  for (std::size_t k = 0; k < back.rgb.size(); ++k) ASSERT_NEAR(back.rgb[k], original.rgb[k], 1.0 / 255 + 1e-6);
  EXPECT_EQ(entries(dir.file("")), std::vector<std::string>{"round.png"});  // no temporary left
}

TEST(Png, WritingClampsAndRounds) {
  test::ScratchDir dir;
  Image image = make_image(2, 1);
  image.at(0, 0)[0] = -0.5f;   // clamps to 0
  image.at(0, 0)[1] = 7.0f;    // clamps to 1
  image.at(0, 0)[2] = 0.5f;    // 127.5 + 0.5 -> 128
  image.at(1, 0)[0] = 0.001f;  // 0.255 + 0.5 -> 0
  write_png(dir.file("c.png"), image);
  const Image back = read_png(dir.file("c.png"));
  EXPECT_EQ(back.at(0, 0)[0], 0.0f);
  EXPECT_EQ(back.at(0, 0)[1], 1.0f);
  EXPECT_FLOAT_EQ(back.at(0, 0)[2], 128.0f / 255.0f);
  EXPECT_EQ(back.at(1, 0)[0], 0.0f);
}

TEST(Png, NotAPngFileIsAnInputError) {
  test::ScratchDir dir;
  const std::string path = dir.write("fake.png", "this is plain text, not an image\n");
  try {
    read_png(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not a PNG"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

TEST(Png, TruncatedPngIsAnInputError) {
  test::ScratchDir dir;
  write_png(dir.file("whole.png"), gradient_image(64, 64));
  const auto size = std::filesystem::file_size(dir.file("whole.png"));
  std::filesystem::copy_file(dir.file("whole.png"), dir.file("cut.png"));
  std::filesystem::resize_file(dir.file("cut.png"), size / 2);
  EXPECT_THROW(read_png(dir.file("cut.png")), InputError);
}

TEST(Png, MissingFileIsAnInputErrorNamingIt) {
  test::ScratchDir dir;
  const std::string path = dir.file("nowhere.png");
  try {
    read_png(path);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  }
}

TEST(Png, FailedWriteLeavesNoFile) {
  test::ScratchDir dir;
  const std::string path = dir.file("missing_dir/out.png");
  EXPECT_THROW(write_png(path, gradient_image(4, 4)), std::runtime_error);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
}

TEST(Png, WriteReplacesAnExistingFile) {
  test::ScratchDir dir;
  const std::string path = dir.write("old.png", "old contents");
  write_png(path, gradient_image(3, 3));
  EXPECT_EQ(read_png(path).width, 3);
}

// The temporary name is unique: a file of the user's called OUT.tmp is not touched.
TEST(Png, WriteLeavesTheUsersTmpFileAlone) {
  test::ScratchDir dir;
  const std::string path = dir.file("out.png");
  dir.write("out.png.tmp", "mine");
  write_png(path, gradient_image(3, 3));
  EXPECT_EQ(read_png(path).width, 3);
  EXPECT_EQ((entries(dir.file(""))), (std::vector<std::string>{"out.png", "out.png.tmp"}));
  std::ifstream in(dir.file("out.png.tmp"));
  std::string text;
  in >> text;
  EXPECT_EQ(text, "mine");
}

// Checked from the header: a huge claimed size is refused before any pixel is allocated.
TEST(Png, SizeOverTheLimitIsRefused) {
  test::ScratchDir dir;
  write_png(dir.file("wide.png"), gradient_image(40, 30));
  try {
    read_png(dir.file("wide.png"), 1000);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("image of 40x30 pixels, over the limit of 1000 pixels"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace rt
