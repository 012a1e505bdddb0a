// Every spec gaigen accepts generates code that compiles without warnings
// under -Wall -Wextra -Wshadow: names that the generated code or C++ claims
// are rejected at their line and column, and every other name compiles,
// even where it equals a parameter or local of the generated functions.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include "names.hpp"
#include "run_command.hpp"

namespace fs = std::filesystem;

namespace {

// A spec with one name in each role: the algebra, the basis, a type and a constant.
struct Names {
  std::string algebra = "hostile", basis = "p q r", type = "vec", constant = "unit";
};

std::string spec_text(const Names& n) {
  std::string first_basis = n.basis.substr(0, n.basis.find(' '));
  return "algebra " + n.algebra + "\nbasis " + n.basis + "\nmetric " + first_basis + "." + first_basis + " = 1\n" +
         "type " + n.type + " = " + first_basis + "\nconstant " + n.constant + " = 2 " + first_basis + "\n" +
         "function gp " + n.type + " " + n.type + "\n";
}

struct Rejected {
  const char* role;
  const char* name;
  const char* line_column;
  const char* message;
};

// Each row: the name in one role, where the error is, and what it says.
const Rejected rejected[] = {
    {"basis", "F", "2:7", "is a name the generated code declares"},
    {"basis", "name", "2:7", "is a name the generated code declares"},
    {"basis", "get", "2:7", "is a name the generated code declares"},
    {"basis", "blades", "2:7", "is a name the generated code declares"},
    {"basis", "int", "2:7", "is a C++ keyword"},
    {"basis", "class", "2:7", "is a C++ keyword"},
    {"basis", "EOF", "2:7", "is a macro"},
    {"basis", "stdin", "2:7", "is a macro"},
    {"basis", "x_", "2:7", "reserved"},
    {"basis", "p a b a_b", "2:13", "share the coordinate name 'a_b'"},
    {"basis", "p M PIf", "2:11", "coordinate name 'M_PIf'"},
    {"type", "double", "4:6", "is a C++ keyword"},
    {"type", "om", "4:6", "is a name the generated code declares"},
    {"type", "testing", "4:6", "is a name the generated code declares"},
    {"type", "grade0", "4:6", "is a name the generated code declares"},
    {"type", "grade12", "4:6", "is a name the generated code declares"},
    {"type", "mv", "4:6", "is a name the generated code declares"},
    {"type", "entry", "4:6", "is a name the generated code declares"},
    {"type", "gp_1_2", "4:6", "is a name the generated code declares"},
    {"type", "hostile", "4:6", "is also the algebra's name"},
    {"type", "p", "4:6", "is also the name of a basis blade"},
    {"type", "_x", "4:6", "reserved"},
    {"type", "x__y", "4:6", "reserved"},
    {"constant", "exp", "5:10", "is a name the generated code declares"},
    {"constant", "assert", "5:10", "is a macro"},
    {"algebra", "int", "1:9", "is a C++ keyword"},
    {"algebra", "std", "1:9", "standard namespace"},
    {"algebra", "cbrt", "1:9", "is a global name"},
    {"type", "sqrt", "4:6", "is a name the generated code declares"},
    {"algebra", "size_t", "1:9", "is a global name"},
    {"algebra", "printf", "1:9", "is a global name"},
    {"algebra", "EOF", "1:9", "is a macro"},
};

fs::path temporary(const std::string& name) {
  fs::path dir = fs::path(TEST_TMP_DIR) / "hostile" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(HostileNames, ReservedNamesAreRejectedAtTheirLineAndColumn) {
  int i = 0;
  for (const Rejected& row : rejected) {
    SCOPED_TRACE(std::string(row.role) + " " + row.name);
    Names n;
    std::string role = row.role;
    (role == "algebra" ? n.algebra : role == "basis" ? n.basis : role == "type" ? n.type : n.constant) = row.name;
    if (role == "basis") n.type = "vec";
    fs::path dir = temporary("rejected" + std::to_string(i++));
    std::ofstream(dir / "s.gaspec") << spec_text(n);
    Outcome r =
        run_command(std::string(GAIGEN_EXE) + " " + (dir / "s.gaspec").string() + " --out " + (dir / "out").string());
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find((dir / "s.gaspec").string() + ":" + row.line_column + ": "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(row.message), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir / "out")) << "output written for a rejected spec";
  }
}

// Names that equal the generated functions' parameters and locals, the
// generic source's locals, the struct members' parameters, and global
// functions of the C library (cbrt, y1, printf: the types and constants live
// in the algebra's namespace): accepted, and the code compiles with every
// warning an error.
const char* accepted_spec = R"(algebra x
basis a b c s
metric a.a = 1
metric b.b = -1
metric a.c = 1/3
metric c.c = 2
metric s.s = 1
float double float
type m      = a b c s
type r      = a^b a^c b^c a^s b^s c^s
type M      = scalar a^b a^c b^c a^s b^s c^s a^b^c^s
type A      = a b where a = 1
type B      = b^c
type T      = a^b^c b^c^s
type full   = scalar a b c s a^b a^c b^c a^s b^s c^s a^b^c a^b^s a^c^s b^c^s a^b^c^s
type alpha  = a^b^c^s
type sn     = scalar b^c
type n2     = c s
type vx     = b^a c^b
type args   = scalar
type size   = a
type gu     = b
type offset = c
type e      = s
type t      = a b
type f      = a^b b^c
type k      = scalar a b
type acc    = a c
type pseudoscalar = a^b^c^s
type y1     = a^c
type cbrt   = b c
constant g    = a + 2 b
constant h    = 1/3 a^b
constant i    = 3
constant j    = 1/7 c - b^c
constant unit = 1
constant printf = 2
function gp m m
function gp M m
function gp full full
function op m r
function lc m r
function rc r m
function sp r r
function hip m r
function add m A
function sub r B
function neg T
function scale full
function reverse M
function involution full
function conjugate M
function grade M 2
function grade full 3
function dual m
function undual T
function norm m
function norm2 r
function inverse m
function inverse M
function versor_inverse M
function apply_versor M m
function apply_unit_versor M r
function apply_versor m B
function exp B
function exp sn
function exp f
function exp r
function apply_om m
function apply_om A
function apply_om M
function gp A vx
function gp t e
function gp k acc
function add n2 args
function gp size gu
function op offset alpha
function gp y1 cbrt
function gp pseudoscalar m
)";

// The numbered names' matcher against the same patterns as a std::regex (on
// short names, where the regex is safe), on names made of their pieces.
TEST(HostileNames, NumberedNamesMatchTheirPatterns) {
  const std::regex numbered(
      "grade[0-9]+|call_[0-9]+|(gp|op|lc|rc|sp|hip)_[0-9]+_[0-9]+|(gp|op|lc|rc|sp|hip)_table|synthetic_[0-9a-f]+|"
      "grades(_[0-9])+");
  const char* heads[] = {"grade", "grades", "call", "gp", "op", "lc", "rc", "sp", "hip", "synthetic"};
  const char* pieces[] = {"grade", "grades", "call", "gp", "op", "lc", "rc", "sp", "hip", "synthetic", "table",
                          "_",     "_",      "0",    "7",  "12", "a",  "f",  "g",  "x",   "s"};
  std::mt19937 rng(32);
  int matched = 0;
  for (int i = 0; i < 200000; ++i) {
    std::string name = heads[rng() % std::size(heads)];
    for (int n = int(rng() % 5); n > 0; --n) name += pieces[rng() % std::size(pieces)];
    const bool expected = std::regex_match(name, numbered);
    matched += expected;
    ASSERT_EQ(gaigen::numbered_generated_name(name), expected) << name;
  }
  EXPECT_GT(matched, 500);
}

// A name of a hundred thousand characters is judged like a short one, and a
// spec that declares it gets its located error (a std::regex overflowed the
// stack on the fuzzer's 19,435-character grade777000...).
TEST(HostileNames, LongNamesAreJudgedWithoutOverflow) {
  const std::string digits(100000, '7');
  EXPECT_TRUE(gaigen::numbered_generated_name("grade" + digits));
  EXPECT_TRUE(gaigen::numbered_generated_name("gp_" + digits + "_" + digits));
  EXPECT_FALSE(gaigen::numbered_generated_name("grade" + digits + "x"));
  std::string grades = "grades";
  for (int i = 0; i < 50000; ++i) grades += "_3";
  EXPECT_TRUE(gaigen::numbered_generated_name(grades));
  fs::path dir = temporary("long_name");
  std::ofstream(dir / "s.gaspec") << "algebra lengthy\nbasis p\nmetric p.p = 1\ntype grade" << digits << " = p\n";
  Outcome g = run_command(std::string(GAIGEN_EXE) + " " + (dir / "s.gaspec").string() + " --out " + dir.string());
  EXPECT_EQ(g.status, 1) << g.output.substr(0, 2000);
  EXPECT_NE(g.output.find("s.gaspec:4:6: "), std::string::npos) << g.output.substr(0, 2000);
  EXPECT_NE(g.output.find("is a name the generated code declares"), std::string::npos) << g.output.substr(0, 2000);
}

TEST(HostileNames, AcceptedNamesCompileWithoutWarnings) {
  for (const char* basis : {"a b c s", "m r x g"}) {
    SCOPED_TRACE(basis);
    fs::path dir = temporary(std::string("accepted_") + basis[0]);
    std::string text = accepted_spec;
    if (std::string(basis) == "m r x g") {  // the same spec with locals as basis names and types named a, b, c, s
      text =
          "algebra y\nbasis m r x g\nmetric m.m = 1\nmetric r.r = 1\nmetric m.x = 1/2\nmetric x.x = -1\nmetric g.g = "
          "1\n"
          "float double float\ntype a = m r x g\ntype b = m^r r^x\ntype c = scalar m^r m^x r^x m^g r^g x^g m^r^x^g\n"
          "type s = m r where m = 1\nconstant sn = 1\n"
          "function gp a a\nfunction gp c a\nfunction apply_versor c a\nfunction exp b\nfunction scale c\n"
          "function inverse a\nfunction dual a\nfunction apply_om s\nfunction norm c\nfunction gp s b\n";
    }
    std::ofstream(dir / "s.gaspec") << text;
    for (const std::string instrument : {"", " --instrument"}) {  // a profiling build too
      SCOPED_TRACE(instrument);
      Outcome g = run_command(std::string(GAIGEN_EXE) + " " + (dir / "s.gaspec").string() + instrument + " --out " +
                              dir.string());
      ASSERT_EQ(g.status, 0) << g.output;
      std::string name = std::string(basis) == "m r x g" ? "y" : "x";
      std::ofstream(dir / "use.cpp") << "#include \"" << name << "_testing.hpp\"\nint main() { return 0; }\n";
      std::string flags = " -std=c++20 -Wall -Wextra -Wshadow -Werror -fsyntax-only -I" + dir.string() + " ";
      for (const std::string& source : {name + ".cpp", std::string("use.cpp")}) {
        Outcome c = run_command(std::string(CXX_COMPILER) + flags + (dir / source).string());
        EXPECT_EQ(c.status, 0) << source << ":\n" << c.output.substr(0, 4000);
      }
    }
  }
}

}  // namespace
