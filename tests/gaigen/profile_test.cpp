// Profile-guided regeneration (docs/profile-format.md): an instrumented build
// writes a profile, gaigen --profile adds a specialization for each fallback,
// --only-used keeps the functions that were called, several profiles merge,
// and every bad profile is a located error that leaves the output untouched.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "run_command.hpp"

namespace fs = std::filesystem;

namespace {

const char* spec = R"(algebra prof
basis e1 e2 e3
metric e1.e1 = 1
metric e2.e2 = 1
metric e3.e3 = 1
float double float
type vector   = e1 e2 e3
type bivector = e1^e2 e2^e3 e1^e3
function gp vector vector
function op vector vector
function dual bivector
)";

// Calls gp(vector, vector) in double, op(bivector, vector) in float (a
// fallback) and the dual of its result (a fallback on a fallback's result),
// and, with an argument, lc(vector, bivector) in double too.
const char* program = R"(#include "prof.hpp"
int main(int argc, char**) {
  prof::f64::vector v{1, 2, 3};
  auto s = gp(v, v);
  prof::f32::vector w{1, 0, 0};
  auto t = op(prof::f32::bivector{0, 1, 0}, w);
  float d = float(dual(t));
  if (argc > 1) { auto u = lc(v, prof::f64::bivector{1, 0, 0}); (void)u; }
  return s.scalar == 14 && t.get(prof::blade::e1_e2_e3) == 1 && d == 1 ? 0 : 1;
}
)";

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct ProfileTest : ::testing::Test {
  // One directory per test: ctest runs them in parallel.
  fs::path dir = fs::path(TEST_TMP_DIR) / "profile" / ::testing::UnitTest::GetInstance()->current_test_info()->name();
  void SetUp() override {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "prof.gaspec") << spec;
  }
  Outcome gaigen(const std::string& args) {
    return run_command(std::string(GAIGEN_EXE) + " " + (dir / "prof.gaspec").string() + " " + args);
  }
  // Compiles the program against the generation in gen, into gen/main.
  void build_program(const fs::path& gen) {
    std::ofstream(gen / "main.cpp") << program;
    Outcome c = run_command(std::string(CXX_COMPILER) + " -std=c++20 -O0 -Wall -Wextra -Wshadow -Werror -I" +
                            gen.string() + " " + (gen / "main.cpp").string() + " " + (gen / "prof.cpp").string() +
                            " -o " + (gen / "main").string());
    EXPECT_EQ(c.status, 0) << c.output.substr(0, 3000);
  }
  // Builds the program against an instrumented generation and runs it; returns the profile.
  fs::path profile(const std::string& name, bool with_lc) {
    fs::path gen = dir / ("gen_" + name);
    Outcome g = gaigen("--instrument --out " + gen.string());
    EXPECT_EQ(g.status, 0) << g.output;
    build_program(gen);
    fs::path out = dir / (name + ".profile");
    Outcome r = run_command("cd " + gen.string() + " && GAIGEN_PROFILE_OUT=" + (dir / (name + ".{algebra}")).string() +
                            " ./main" + (with_lc ? " x" : ""));
    EXPECT_EQ(r.status, 0) << r.output;
    fs::rename(dir / (name + ".prof"), out);
    return out;
  }
};

TEST_F(ProfileTest, UninstrumentedCodeHasNoTraceOfProfiling) {
  ASSERT_EQ(gaigen("--out " + (dir / "plain").string()).status, 0);
  for (const char* file : {"prof.hpp", "prof.cpp"})
    for (const char* trace : {"profile_", "observe_", "write_profile", "GAIGEN_PROFILE_OUT"})
      EXPECT_EQ(read(dir / "plain" / file).find(trace), std::string::npos) << file << " has " << trace;
}

TEST_F(ProfileTest, ProfileRecordsCallsFallbacksAndSuggestsSpecLines) {
  std::string p = read(profile("one", false));
  EXPECT_EQ(p.rfind("gaigen-profile 2\nalgebra prof\n", 0), 0u) << p;
  EXPECT_NE(p.find("called 1 double gp vector vector\n"), std::string::npos) << p;
  EXPECT_NE(p.find("uncalled double op vector vector\n"), std::string::npos) << p;
  // Each fallback has an id; a fallback on another's result names it.
  EXPECT_NE(p.find("fallback 1 float @1 op bivector vector\n"), std::string::npos) << p;
  EXPECT_NE(p.find("fallback 1 float @2 dual @1\n"), std::string::npos) << p;
  EXPECT_EQ(p.find("suggest function dual"), std::string::npos) << p;
  EXPECT_NE(p.find("generic 1 float e1^e2^e3\n"), std::string::npos) << p;
  EXPECT_NE(p.find("suggest function op bivector vector\n"), std::string::npos) << p;
  EXPECT_NE(p.find("same 2 double vector e2 0x1p+1\n"), std::string::npos) << p;  // v = {1, 2, 3}, twice an argument
  EXPECT_EQ(p.substr(p.size() - 4), "end\n");
}

TEST_F(ProfileTest, RegenerationAddsFallbacksAndOnlyUsedKeepsWhatWasCalled) {
  fs::path one = profile("one", false), two = profile("two", true);
  Outcome added = gaigen("--profile " + one.string() + " --summary");
  ASSERT_EQ(added.status, 0) << added.output;
  EXPECT_NE(added.output.find("op(bivector, vector) ->"), std::string::npos) << added.output;
  EXPECT_NE(added.output.find("dual(bivector) ->"), std::string::npos);
  EXPECT_NE(added.output.find("dual(grades_3) -> F"), std::string::npos) << added.output;  // @2, on @1's result type
  EXPECT_EQ(added.output.find("lc(vector, bivector)"), std::string::npos);
  // Two profiles merge: the union of their fallbacks.
  Outcome merged = gaigen("--profile " + one.string() + " --profile " + two.string() + " --summary");
  EXPECT_NE(merged.output.find("lc(vector, bivector) ->"), std::string::npos) << merged.output;
  EXPECT_NE(merged.output.find("op(bivector, vector) ->"), std::string::npos);
  // Only what was called: gp, and the fallbacks; not op(vector, vector) nor dual.
  Outcome only = gaigen("--only-used " + one.string() + " " + two.string() + " --summary");
  ASSERT_EQ(only.status, 0) << only.output;
  EXPECT_NE(only.output.find("specialized functions (4)"), std::string::npos) << only.output;
  EXPECT_NE(only.output.find("gp(vector, vector) ->"), std::string::npos);
  EXPECT_EQ(only.output.find("dual(bivector)"), std::string::npos);
  // The regenerated code runs the program without any fallback left.
  fs::path gen = dir / "regenerated";
  ASSERT_EQ(
      gaigen("--instrument --profile " + one.string() + " --profile " + two.string() + " --out " + gen.string()).status,
      0);
  build_program(gen);
  ASSERT_EQ(run_command("cd " + gen.string() + " && GAIGEN_PROFILE_OUT=again.profile ./main x").status, 0);
  EXPECT_EQ(read(gen / "again.profile").find("fallback "), std::string::npos) << read(gen / "again.profile");
}

// A fallback's generic result converts to a specialized type implicitly; a
// conversion that drops a coordinate that is not zero counts as 'lossy'.
TEST_F(ProfileTest, LossyConversionsAreCounted) {
  const fs::path gen = dir / "plain";
  ASSERT_EQ(gaigen("--out " + gen.string()).status, 0);
  std::ofstream(gen / "lossy.cpp") << R"(#include "prof.hpp"
#include <cstdio>
int main() {
  using namespace prof::f64;
  vector kept = gp(vector{1, 0, 0}, bivector{1, 0, 0});   // e1 (e1^e2) = e2: nothing dropped
  vector lost = gp(vector{0, 0, 1}, bivector{1, 0, 0});   // e3 (e1^e2) = e1^e2^e3: dropped
  unsigned long long lossy = 0;
  for (const auto& r : prof::fallback_report())
    if (r.function == std::string("lossy") && r.arguments == "vector") lossy += r.count;
  std::printf("%g %g %llu\n", kept.e2, lost.e1 + lost.e2 + lost.e3, lossy);
  return 0;
}
)";
  Outcome c =
      run_command(std::string(CXX_COMPILER) + " -std=c++20 -O0 -Wall -Wextra -Werror -I" + gen.string() + " " +
                  (gen / "lossy.cpp").string() + " " + (gen / "prof.cpp").string() + " -o " + (gen / "lossy").string());
  ASSERT_EQ(c.status, 0) << c.output.substr(0, 3000);
  Outcome r = run_command((gen / "lossy").string());
  EXPECT_EQ(r.output, "1 0 1\n");
}

struct BadProfile {
  const char* name;
  const char* text;
  const char* line_column;
  const char* message;
};

const BadProfile bad_profiles[] = {
    {"empty", "", "1:1", "the profile is empty"},
    {"not a profile", "hello\n", "1:1", "not a gaigen profile"},
    {"old version", "gaigen-profile 1\nalgebra prof\n", "1:1", "the first line must be 'gaigen-profile 2'"},
    {"other algebra", "gaigen-profile 2\nalgebra c3ga\n", "2:9",
     "the profile is of algebra 'c3ga', the spec of 'prof'"},
    {"other spec", "gaigen-profile 2\nalgebra prof\nspec-hash fnv1a64:0000000000000000\n", "3:11",
     "from another version of the spec"},
    {"truncated", "gaigen-profile 2\nalgebra prof\nSPEC\ncalled 3 double gp vector vector\n", "4:1", "no 'end' line"},
    {"malformed", "gaigen-profile 2\nalgebra prof\nSPEC\nfallbak 3 double gp vector vector\nend\n", "4:1",
     "unknown profile line 'fallbak'"},
    {"unknown type", "gaigen-profile 2\nalgebra prof\nSPEC\nfallback 3 double @1 gp vector rotor\nend\n", "4:32",
     "unknown type 'rotor'"},
    {"unknown function", "gaigen-profile 2\nalgebra prof\nSPEC\nfallback 3 double @1 wedge vector vector\nend\n",
     "4:22", "unknown function 'wedge'"},
    {"bad count", "gaigen-profile 2\nalgebra prof\nSPEC\nfallback 3x double @1 gp vector vector\nend\n", "4:10",
     "count '3x' is not a number"},
    {"count overflow",
     "gaigen-profile 2\nalgebra prof\nSPEC\nfallback 18446744073709551616 double @1 gp vector vector\nend\n", "4:10",
     "overflows 64 bits"},
    {"bad id", "gaigen-profile 2\nalgebra prof\nSPEC\nfallback 3 double 1 gp vector vector\nend\n", "4:19",
     "'1' is not a fallback id"},
    {"id twice",
     "gaigen-profile 2\nalgebra prof\nSPEC\nfallback 3 double @1 gp vector vector\nfallback 3 double @1 op vector "
     "vector\nend\n",
     "5:19", "fallback @1 is defined twice (first at line 4)"},
    {"unknown reference", "gaigen-profile 2\nalgebra prof\nSPEC\nfallback 3 double @1 dual @9\nend\n", "4:27",
     "no fallback @9 in this profile"},
    {"reference outside a fallback", "gaigen-profile 2\nalgebra prof\nSPEC\ncalled 3 double dual @1\nend\n", "4:22",
     "can only be an argument in a 'fallback' line"},
    {"lossy of mv", "gaigen-profile 2\nalgebra prof\nSPEC\nlossy 3 double mv\nend\n", "4:16",
     "'mv' is not a specialized type"},
    {"bad float", "gaigen-profile 2\nalgebra prof\nSPEC\ncalled 1 half gp vector vector\nend\n", "4:10",
     "float type 'half'"},
    {"missing type", "gaigen-profile 2\nalgebra prof\nSPEC\ncalled 1 double gp vector\nend\n", "4:26",
     "the line is incomplete"},
    {"before header", "gaigen-profile 2\ncalled 1 double gp vector vector\nend\n", "2:1",
     "before the profile's 'algebra' and 'spec-hash' lines"},
};

TEST_F(ProfileTest, BadProfilesAreLocatedErrorsAndLeaveTheOutputUntouched) {
  Outcome summary = gaigen("--summary");
  ASSERT_EQ(summary.status, 0);
  ASSERT_EQ(gaigen("--out " + (dir / "out").string()).status, 0);
  const std::string before = read(dir / "out" / "prof.hpp");
  // The spec's hash, as an instrumented build writes it.
  ASSERT_EQ(gaigen("--instrument --out " + (dir / "inst").string()).status, 0);
  std::string header = read(dir / "inst" / "prof.hpp");
  size_t at = header.find("fnv1a64:");
  ASSERT_NE(at, std::string::npos);
  const std::string hash_line = "spec-hash " + header.substr(at, 24);
  for (const BadProfile& b : bad_profiles) {
    SCOPED_TRACE(b.name);
    std::string text = b.text;
    if (auto s = text.find("SPEC"); s != std::string::npos) text.replace(s, 4, hash_line);
    fs::path p = dir / "bad.profile";
    std::ofstream(p) << text;
    Outcome r = gaigen("--profile " + p.string() + " --out " + (dir / "out").string());
    EXPECT_EQ(r.status, 1) << r.output;
    const std::string where = p.string() + ":" + b.line_column + ": ";
    EXPECT_NE(r.output.find(where), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(b.message), std::string::npos) << r.output;
    EXPECT_EQ(read(dir / "out" / "prof.hpp"), before);
  }
  // Not a regular file: refused before reading (/dev/zero is one endless line).
  Outcome r = gaigen("--profile /dev/zero --out " + (dir / "out").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("/dev/zero: the profile is not a regular file"), std::string::npos) << r.output;
  EXPECT_EQ(read(dir / "out" / "prof.hpp"), before);
}

}  // namespace
