// Scene-format errors: each class names file:line and what is wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "assets/error.hpp"
#include "core/scene.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kHead = "image 32 24\nmaterial m\n  diffuse 1 0 0\nend\n";

std::string error_of(const std::string& text, const std::string& file = "t.scene") {
  try {
    rt::LoadedScene s = rt::load_scene(rt::parse_scene(text, file));
  } catch (const rt::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

class Dir : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = fs::temp_directory_path() / ("rt_parser_" + std::to_string(::getpid()) + "_" +
                                       ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
  fs::path dir;
};

TEST(Parser, ParsesAGoodScene) {
  auto s = rt::parse_scene(kHead +
                               "camera\n position 0 1 5\n look_at 0 0 0\n up 0 1 0\n fov 40\nend\n"
                               "light\n position 1 2 3\n color 1 1 1\nend\n"
                               "object o\n sphere 1 8 12\n material m\n rotate 0 1 0 90\n translate 1 2 3\nend\n",
                           "t.scene");
  EXPECT_EQ(s.width, 32);
  EXPECT_EQ(s.height, 24);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].material, 0);
  EXPECT_NEAR(s.objects[0].motion.t[1], 2, 1e-12);
  EXPECT_EQ(s.lights.size(), 1u);
  EXPECT_DOUBLE_EQ(s.camera.fov_degrees, 40);
}

TEST(Parser, UnknownKeyword) {
  EXPECT_EQ(error_of(kHead + "colour 1 2 3\n"), "t.scene:5: unknown keyword 'colour' in the scene");
  EXPECT_EQ(error_of(kHead + "object o\n sphere 1 8 8\n spin 3\nend\n"), "t.scene:7: unknown keyword 'spin' in object");
}

TEST(Parser, MalformedNumber) {
  EXPECT_EQ(error_of(kHead + "ambient 0.1 0.2 O.3\n"), "t.scene:5: malformed number 'O.3'");
  EXPECT_EQ(error_of("image 32x 24\n"), "t.scene:1: malformed integer '32x'");
  EXPECT_EQ(error_of(kHead + "ambient 0.1 nan 0.3\n"), "t.scene:5: malformed number 'nan'");
}

TEST(Parser, WrongNumberOfValues) {
  EXPECT_EQ(error_of(kHead + "ambient 0.1 0.2\n"), "t.scene:5: 'ambient' takes 3 values, got 2");
}

TEST(Parser, UndefinedMaterial) {
  EXPECT_EQ(error_of(kHead + "object o\n sphere 1 8 8\n material glas\nend\n"),
            "t.scene:7: material 'glas' is not defined");
}

TEST(Parser, ZeroSizeImage) {
  EXPECT_EQ(error_of("image 0 240\n"), "t.scene:1: image size must be positive, got 0x240");
}

TEST(Parser, DegenerateCamera) {
  EXPECT_EQ(error_of(kHead + "camera\n position 0 5 0\n look_at 0 0 0\n up 0 1 0\nend\n"),
            "t.scene:5: camera up is parallel to the view direction");
}

TEST(Parser, MissingEnd) {
  EXPECT_EQ(error_of(kHead + "object o\n sphere 1 8 8\n"), "t.scene:5: 'object' block has no 'end'");
}

TEST_F(Dir, MissingSceneFile) {
  std::string p = (dir / "nope.scene").string();
  try {
    rt::parse_scene_file(p);
    FAIL();
  } catch (const rt::InputError& e) {
    EXPECT_EQ(std::string(e.what()), p + ": cannot read file: No such file or directory");
  }
}

TEST_F(Dir, MissingMeshFile) {
  std::string scene = write("s.scene", kHead + "object o\n obj missing.obj\nend\n");
  try {
    rt::parse_scene_file(scene);
    FAIL();
  } catch (const rt::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              scene + ":6: " + (dir / "missing.obj").string() + ": cannot read file: No such file or directory");
  }
}

TEST_F(Dir, QuotedPathWithBlanksAndHash) {
  fs::create_directories(dir / "my models #1");
  write("my models #1/tri \"a\".obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  std::string scene =
      write("s.scene", kHead + "object o\n mesh \"my models #1/tri \\\"a\\\".obj\"  # a comment\nend\n");
  auto s = rt::parse_scene_file(scene);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].mesh.file, (dir / "my models #1/tri \"a\".obj").string());
}

TEST(Parser, QuotingErrorsAreLocated) {
  EXPECT_EQ(error_of(kHead + "object o\n mesh \"open.obj\nend\n"), "t.scene:6:7: the quote has no closing '\"'");
  EXPECT_EQ(error_of(kHead + "object o\n mesh \"a\"b\nend\n"), "t.scene:6:10: a blank must follow the closing '\"'");
  EXPECT_EQ(error_of(kHead + "object o\n mesh a\"b\nend\n"),
            "t.scene:6:8: a '\"' inside a word (quote the whole word)");
  EXPECT_EQ(error_of(kHead + "ambient \"0.1\" 0.2\n"), "t.scene:5: 'ambient' takes 3 values, got 2");
}

TEST_F(Dir, MissingTexture) {
  std::string scene = write("s.scene", "material m\n texture nothere_xyz.png\nend\nobject o\n sphere 1 8 8\nend\n");
  try {
    rt::load_scene(rt::parse_scene_file(scene));
    FAIL();
  } catch (const rt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(scene + ":2: texture: "), std::string::npos) << e.what();
  }
}

TEST_F(Dir, TextureNotAPng) {
  write("fake.png", "this is not a png\n");
  std::string scene =
      write("s.scene", "material m\n diffuse 1 1 1\n bump fake.png 0.1\nend\nobject o\n box 1 1 1\nend\n");
  try {
    rt::load_scene(rt::parse_scene_file(scene));
    FAIL();
  } catch (const rt::InputError& e) {
    std::string w = e.what();
    EXPECT_EQ(w.rfind(scene + ":3: texture: ", 0), 0u) << w;
    EXPECT_NE(w.find("not a PNG"), std::string::npos) << w;
  }
}

TEST_F(Dir, BadObjFile) {
  write("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 9\n");
  std::string scene = write("s.scene", kHead + "object o\n obj bad.obj\nend\n");
  try {
    rt::load_scene(rt::parse_scene_file(scene));
    FAIL();
  } catch (const rt::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(scene + ":5: object 'o': ", 0), 0u) << e.what();
  }
}

}  // namespace

namespace {

TEST(Parser, AtMost255Objects) {
  std::string text = kHead;
  for (int i = 0; i < 256; ++i) text += "object o" + std::to_string(i) + "\n box 1 1 1\nend\n";
  EXPECT_EQ(error_of(text), "t.scene:" + std::to_string(5 + 3 * 255) + ": more than 255 objects");
}

}  // namespace
