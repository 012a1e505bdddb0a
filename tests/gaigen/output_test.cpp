// gaigen writes its files all or nothing: interrupted by SIGINT or SIGTERM in
// the middle of writing, it leaves neither output nor a temporary file, and
// an existing output stays as it was.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "output.hpp"

namespace fs = std::filesystem;

namespace {

std::string contents(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Output, InterruptedWhileWritingLeavesNothingBehind) {
  for (int signal : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(signal);
    fs::path dir = fs::path(TEST_TMP_DIR) / "interrupted";
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "b.hpp") << "old";
    pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {  // interrupted once the first of three files is complete
      gaigen::write_files({{dir / "a.hpp", "new a"}, {dir / "b.hpp", "new b"}, {dir / "c.hpp", "new c"}},
                          [signal] { std::raise(signal); });
      _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == signal) << "the signal's default action, once cleaned up";
    std::vector<std::string> left;
    for (const auto& e : fs::directory_iterator(dir)) left.push_back(e.path().filename().string());
    EXPECT_EQ(left, std::vector<std::string>{"b.hpp"});
    EXPECT_EQ(contents(dir / "b.hpp"), "old");
  }
}

TEST(Output, WritesEveryFile) {
  fs::path dir = fs::path(TEST_TMP_DIR) / "written";
  fs::remove_all(dir);
  fs::create_directories(dir);
  gaigen::write_files({{dir / "a.hpp", "A"}, {dir / "b.cpp", "B"}});
  EXPECT_EQ(contents(dir / "a.hpp"), "A");
  EXPECT_EQ(contents(dir / "b.cpp"), "B");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);
}

}  // namespace
