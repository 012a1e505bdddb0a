// Every class of bad spec gets "file:line:column: what is wrong", exit status
// 1, and no output file. Each spec in bad/ states its expected message on its
// first line: "# expect: LINE:COLUMN: MESSAGE".
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run_command.hpp"

namespace fs = std::filesystem;

namespace {

TEST(BadSpec, EveryClassGivesItsMessageAndNoOutput) {
  int specs = 0;
  for (const auto& entry : fs::directory_iterator(BAD_SPEC_DIR)) {
    if (entry.path().extension() != ".gaspec") continue;
    ++specs;
    SCOPED_TRACE(entry.path().filename().string());
    std::ifstream in(entry.path());
    std::string first;
    std::getline(in, first);
    const std::string prefix = "# expect: ";
    ASSERT_EQ(first.rfind(prefix, 0), 0u) << "the spec does not state its expected message";
    std::string expected = entry.path().string() + ":" + first.substr(prefix.size());
    fs::path out = fs::path(TEST_TMP_DIR) / entry.path().stem();
    fs::remove_all(out);
    Outcome r = run_command(std::string(GAIGEN_EXE) + " " + entry.path().string() + " --out " + out.string());
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.output.find(expected), std::string::npos) << "expected: " << expected << "\ngot: " << r.output;
    EXPECT_TRUE(!fs::exists(out) || fs::is_empty(out)) << "output was written for a bad spec";
  }
  EXPECT_GE(specs, 10);
}

TEST(BadSpec, MissingFileAndBadCommandLine) {
  Outcome missing = run_command(std::string(GAIGEN_EXE) + " /nonexistent.gaspec --out " + TEST_TMP_DIR);
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.output.find("/nonexistent.gaspec"), std::string::npos);
  EXPECT_EQ(run_command(std::string(GAIGEN_EXE)).status, 2);
  EXPECT_EQ(run_command(std::string(GAIGEN_EXE) + " x.gaspec --bogus").status, 2);
}

TEST(GoodSpec, WritesHeaderSourceAndTestingHeader) {
  fs::path spec = fs::path(TEST_TMP_DIR) / "tiny.gaspec";
  fs::create_directories(TEST_TMP_DIR);
  std::ofstream(spec) << "algebra tiny\nbasis a b\nmetric a.a = 1\nmetric a.b = 1/2\nmetric b.b = -1\n"
                         "type v = a b\nfunction gp v v\n";
  fs::path out = fs::path(TEST_TMP_DIR) / "tiny";
  fs::remove_all(out);
  Outcome r = run_command(std::string(GAIGEN_EXE) + " " + spec.string() + " --out " + out.string() + " --summary");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "tiny.hpp"));
  EXPECT_TRUE(fs::exists(out / "tiny.cpp"));
  EXPECT_TRUE(fs::exists(out / "tiny_testing.hpp"));
  EXPECT_NE(r.output.find("gp(v, v) ->"), std::string::npos);
}

}  // namespace

namespace {

TEST(BadSpec, EmptyFileIsLocatedAtLineOne) {
  fs::path spec = fs::path(TEST_TMP_DIR) / "empty.gaspec";
  fs::create_directories(TEST_TMP_DIR);
  std::ofstream(spec).close();
  Outcome r = run_command(std::string(GAIGEN_EXE) + " " + spec.string() + " --summary");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(spec.string() + ":1:1: the spec has no 'algebra NAME' statement"), std::string::npos)
      << r.output;
}

TEST(GoodSpec, AByteOrderMarkIsAccepted) {
  fs::path spec = fs::path(TEST_TMP_DIR) / "bom.gaspec";
  fs::create_directories(TEST_TMP_DIR);
  std::ofstream(spec) << "\xEF\xBB\xBF"
                         "algebra bom\nbasis e1\nmetric e1.e1 = 1\ntype v = e1\nfunction gp v v\n";
  Outcome r = run_command(std::string(GAIGEN_EXE) + " " + spec.string() + " --summary");
  EXPECT_EQ(r.status, 0) << r.output;
}

}  // namespace
