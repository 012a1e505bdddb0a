#include <gtest/gtest.h>

#include <cmath>

#include "assets/error.hpp"
#include "assets/obj_loader.hpp"
#include "test_support.hpp"

namespace rt {
namespace {

// A unit cube, quads wound counter-clockwise from outside, no normals or uvs.
const char* cube_obj = R"(# unit cube
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
f 1 4 3 2
f 5 6 7 8
f 1 2 6 5
f 2 3 7 6
f 3 4 8 7
f 4 1 5 8
)";

// A reader's message takes the line it names ("line 12", "Line: 12", as
// tinyobjloader and Assimp write it) into the located form, whatever its
// length.
TEST(LibraryError, TakesTheLineTheMessageNames) {
  auto what = [](const std::string& message) {
    return std::string(library_error("m.ply", message, "cannot read").what());
  };
  EXPECT_EQ(what("Expected an element at line 12."), "m.ply:12: Expected an element at line 12.");
  EXPECT_EQ(what("PLY: Line:  7 bad token\nmore"), "m.ply:7: PLY: Line:  7 bad token");
  EXPECT_EQ(what("an online 5 error"), "m.ply:5: an online 5 error");
  EXPECT_EQ(what("no number at line x, then line 3"), "m.ply:3: no number at line x, then line 3");
  EXPECT_EQ(what("unknown format  \n"), "m.ply: unknown format");
  EXPECT_EQ(what(" \n"), "m.ply: cannot read");
  // A line of ten or more digits is no line: the message is kept as it is.
  EXPECT_EQ(what("line 1234567890"), "m.ply: line 1234567890");
  const std::string digits(200000, '9'), spaces(200000, ' ');
  EXPECT_EQ(what("line " + digits), "m.ply: line " + digits);
  EXPECT_EQ(what("line:" + spaces + "4"), "m.ply:4: line:" + spaces + "4");
}

TEST(Obj, LoadsACubeAndTriangulates) {
  test::ScratchDir dir;
  const Mesh cube = load_obj(dir.write("cube.obj", cube_obj));
  EXPECT_EQ(cube.positions.size(), 8u);
  EXPECT_EQ(cube.triangles.size(), 12u);
  test::expect_well_formed(cube);
  test::expect_closed(cube);
  for (std::size_t v = 0; v < cube.positions.size(); ++v) {
    const Vec3d& p = cube.positions[v];
    const Vec3d from_centre{p[0] - 0.5, p[1] - 0.5, p[2] - 0.5};
    EXPECT_GT(detail::dot(cube.normals[v], from_centre), 0);  // computed smooth normals face out
    EXPECT_EQ(cube.uvs[v], (Vec2d{0, 0}));
  }
}

TEST(Obj, KeepsGivenNormalsAndUvs) {
  test::ScratchDir dir;
  const Mesh tri = load_obj(dir.write("tri.obj",
                                      "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                      "vt 0 0\nvt 1 0\nvt 0 1\n"
                                      "vn 0 0 2\n"
                                      "f 1/1/1 2/2/1 3/3/1\n"));
  ASSERT_EQ(tri.triangles.size(), 1u);
  EXPECT_EQ(tri.normals[1], (Vec3d{0, 0, 1}));  // normalised
  EXPECT_EQ(tri.uvs[1], (Vec2d{1, 0}));
}

TEST(Obj, ErrorsNameTheFile) {
  test::ScratchDir dir;
  const std::string missing = dir.file("absent.obj");
  try {
    load_obj(missing);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(missing + ": ", 0), 0u) << e.what();
  }
  const std::string bad = dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  try {
    load_obj(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(bad + ":", 0), 0u) << e.what();
  }
  EXPECT_THROW(load_obj(dir.write("empty.obj", "# nothing\n")), InputError);
}

TEST(Obj, ReadsSignedNumbersAndAUtf8ByteOrderMark) {
  test::ScratchDir dir;
  const Mesh tri = load_obj(dir.write("plus.obj", "\xEF\xBB\xBFv +1 +2. +3.0\nv -1 0 0\nv 0 +1e+1 0\nf 1 2 3\n"));
  ASSERT_EQ(tri.positions.size(), 3u);
  EXPECT_EQ(tri.positions[0], (Vec3d{1, 2, 3}));  // the first line too, after the mark
  EXPECT_EQ(tri.positions[2], (Vec3d{0, 10, 0}));
}

TEST(Obj, RefusesUtf16ByName) {
  test::ScratchDir dir;
  std::string utf16 = "\xFE\xFF";
  for (char c : std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")) utf16 += std::string(1, '\0') + c;
  const std::string path = dir.write("utf16.obj", utf16);
  try {
    load_obj(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": the file is encoded as UTF-16 (big-endian)"), std::string::npos)
        << e.what();
  }
  try {
    load_obj(dir.write("nul.obj", std::string("v 0 0 0\nv 1 0 0\0\n", 17)));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nul.obj:2: the file has a NUL byte"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rt
