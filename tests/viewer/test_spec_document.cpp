// gaigen-ui's logic without a window: the spec document (text and lists in
// sync, edits, errors at line:column), generation through gaigen's library,
// and a profile read back and applied.
#include <gtest/gtest.h>

#include <fstream>

#include "spec_document.hpp"
#include "test_support.hpp"

using namespace gaigen::ui;
using namespace viewer_test;

namespace {
const std::string kE3ga = std::string(PROJECT_DIR) + "/algebras/e3ga.gaspec";

bool has_function(const SpecDocument& d, const std::string& words) {
  for (const auto& f : d.spec().functions)
    if (function_words(f) == words) return true;
  return false;
}
}  // namespace

TEST(SpecDocument, NewSpecParses) {
  SpecDocument d;
  ASSERT_TRUE(d.ok()) << d.error()->message;
  EXPECT_EQ(d.spec().name, "untitled");
  EXPECT_EQ(d.spec().basis.size(), 3u);
  EXPECT_EQ(d.spec().types.size(), 2u);
}

TEST(SpecDocument, EditsChangeTheTextAndTheLists) {
  SpecDocument d = SpecDocument::load(kE3ga);
  ASSERT_TRUE(d.ok());
  std::size_t types = d.spec().types.size(), functions = d.spec().functions.size();
  d.add_type("pair", "e1 e2");
  ASSERT_TRUE(d.ok()) << d.error()->message;
  EXPECT_EQ(d.spec().types.size(), types + 1);
  EXPECT_NE(d.text().find("type pair = e1 e2\n"), std::string::npos);
  d.add_function("op pair pair");
  ASSERT_TRUE(d.ok()) << d.error()->message;
  EXPECT_EQ(d.spec().functions.size(), functions + 1);
  EXPECT_TRUE(has_function(d, "op pair pair"));
  // Remove the function by its line, then the type.
  int fline = 0;
  for (const auto& f : d.spec().functions)
    if (function_words(f) == "op pair pair") fline = f.where.line;
  d.remove_line(fline);
  EXPECT_FALSE(has_function(d, "op pair pair"));
  int tline = d.spec().types.back().where.line;
  EXPECT_EQ(d.line(tline), "type pair = e1 e2");
  d.remove_line(tline);
  EXPECT_EQ(d.spec().types.size(), types);
  EXPECT_EQ(d.spec().functions.size(), functions);
}

TEST(SpecDocument, SetMetricReplacesOrAddsTheEntry) {
  SpecDocument d;
  d.set_metric("e2", "e2", "-1");
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.spec().metric[1][1].to_string(), "-1");
  EXPECT_EQ(d.text().find("metric e2.e2 = 1\n"), std::string::npos);
  d.set_metric("e2", "e1", "1/2");  // a new off-diagonal entry, written after the other metric lines
  ASSERT_TRUE(d.ok()) << d.error()->message;
  EXPECT_EQ(d.spec().metric[0][1].to_string(), "1/2");
  EXPECT_EQ(d.line(7), "metric e2.e1 = 1/2");
  // Spaces around the words and the dot, and a line of a hundred thousand
  // spaces before a metric, as the spec reader takes them.
  d.set_text("algebra a\nbasis e1 e2\n" + std::string(100000, ' ') + "metric  e1 .\te2=1/3\ntype v = e1\n");
  ASSERT_TRUE(d.ok()) << d.error()->message;
  d.set_metric("e2", "e1", "1/4");
  ASSERT_TRUE(d.ok()) << d.error()->message;
  EXPECT_EQ(d.line(3), "metric e2.e1 = 1/4");
  EXPECT_EQ(d.spec().metric[0][1].to_string(), "1/4");
}

TEST(SpecDocument, ErrorsAreLocated) {
  SpecDocument d;
  d.set_text("algebra a\nbasis e1 e2\ntype v = e1 e3\n");
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error()->line, 3);
  EXPECT_EQ(d.error()->column, 13);
  EXPECT_NE(d.error()->message.find("untitled.gaspec:3:13:"), std::string::npos) << d.error()->message;
  // Removing a type a function takes is an error at the function.
  d = SpecDocument();
  d.remove_line(8);  // type vector
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error()->line, 9);
  EXPECT_THROW(d.spec(), std::logic_error);
  EXPECT_EQ(locate("x.gaspec: too big", "x.gaspec").line, 0);
  EXPECT_EQ(locate("x.gaspec:12:5: bad", "x.gaspec").column, 5);
  EXPECT_EQ(locate("x.gaspec:12: bad", "x.gaspec").line, 0);  // a line without its column is not taken
  EXPECT_EQ(locate("x.gaspec:" + std::string(100000, '9') + ":1: bad", "x.gaspec").line, 0);
}

TEST(SpecDocument, GeneratesWhatTheCommandWrites) {
  auto cli = fresh_dir("doc_cli"), ui = fresh_dir("doc_ui");
  Outcome r = run_command(std::string(GAIGEN_EXE) + " " + kE3ga + " --out " + cli.string());
  ASSERT_EQ(r.status, 0) << r.output;
  SpecDocument d = SpecDocument::load(kE3ga);
  gaigen::Generated g = d.generate();
  gaigen::write_generated(g, ui);
  for (const char* f : {"e3ga.hpp", "e3ga.cpp", "e3ga_testing.hpp"}) {
    std::string a = read_file(cli / f), b = read_file(ui / f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_TRUE(a == b) << f << " differs";
  }
  EXPECT_NE(g.summary.find("== e3ga"), std::string::npos);
  EXPECT_NE(g.summary.find("mul]"), std::string::npos);
  EXPECT_NE(g.summary.find("generated code:"), std::string::npos);
}

TEST(SpecDocument, SavesAllOrNothing) {
  SpecDocument d;
  d.add_type("pair", "e1 e2");
  auto path = fresh_dir("doc_save") / "mine.gaspec";
  d.save(path.string());
  EXPECT_EQ(d.file(), path.string());
  EXPECT_EQ(read_file(path), d.text());
  EXPECT_EQ(SpecDocument::load(path.string()).text(), d.text());
  EXPECT_THROW(d.save("/nonexistent/dir/x.gaspec"), gaigen::SpecError);
  EXPECT_EQ(d.file(), path.string());
}

TEST(SpecDocument, LoadRefusesAMissingFile) {
  EXPECT_THROW(SpecDocument::load("/nonexistent.gaspec"), gaigen::SpecError);
}

namespace {
// A profile of the new spec: one fallback on declared types, one on a
// synthetic type, one on the result of another; 'op vector vector' called.
std::string write_profile(const SpecDocument& d, const std::string& name, const std::string& extra = "") {
  auto path = fresh_dir(name) / "untitled.profile";
  std::ofstream out(path);
  out << "gaigen-profile 2\nalgebra untitled\ngenerator 1.0.0\nspec-hash " << d.spec().hash << "\n"
      << "fallback 40 double @1 gp vector bivector\n"
      << "fallback 7 double @2 add vector synthetic_06\n"
      << "fallback 900 double @3 reverse @1\n"
      << "called 5 double op vector vector\n"
      << "uncalled double gp vector vector\n"
      << extra << "end\n";
  return path.string();
}
}  // namespace

TEST(Profile, ListsMissingSpecializationsAndUnusedFunctions) {
  SpecDocument d;
  ProfileReport r = read_profile(d, write_profile(d, "profile_list"));
  ASSERT_EQ(r.fallbacks.size(), 3u);
  EXPECT_EQ(r.fallbacks[0].count, 900u);  // most calls first
  EXPECT_EQ(r.fallbacks[0].function, "reverse @1");
  EXPECT_EQ(r.fallbacks[1].function, "gp vector bivector");
  // synthetic_06 and the result of gp(vector, bivector), grades 1 and 3.
  std::set<std::string> types(r.types_to_add.begin(), r.types_to_add.end());
  EXPECT_TRUE(types.count("type synthetic06 = e1 e2"));
  EXPECT_TRUE(types.count("type grades13 = e1 e2 e3 e1^e2^e3")) << r.types_to_add.size();
  std::set<std::string> add(r.to_add.begin(), r.to_add.end());
  EXPECT_TRUE(add.count("gp vector bivector"));
  EXPECT_TRUE(add.count("add vector synthetic06"));
  EXPECT_TRUE(add.count("reverse grades13"));  // @3 = reverse @1: on gp(vector, bivector)'s result type
  EXPECT_EQ(add.size(), 3u);
  ASSERT_EQ(r.unused.size(), 1u);
  EXPECT_EQ(r.unused[0], "gp vector vector");
  EXPECT_EQ(r.unused_lines[0], 10);
}

TEST(Profile, ApplyingItSpecializesTheFallbacks) {
  SpecDocument d;
  ProfileReport r = read_profile(d, write_profile(d, "profile_apply"));
  apply_profile(d, r, true);
  ASSERT_TRUE(d.ok()) << d.error()->message << "\n" << d.text();
  EXPECT_TRUE(has_function(d, "gp vector bivector"));
  EXPECT_TRUE(has_function(d, "add vector synthetic06"));
  EXPECT_FALSE(has_function(d, "gp vector vector"));
  EXPECT_TRUE(has_function(d, "op vector vector"));
  gaigen::Generated g = d.generate();
  EXPECT_NE(g.summary.find("gp(vector, bivector)"), std::string::npos) << g.summary;
  // Read back against the new spec, the old profile is of another version.
  EXPECT_THROW(read_profile(d, write_profile(SpecDocument(), "profile_old")), gaigen::SpecError);
}

TEST(Profile, ABadProfileIsLocated) {
  SpecDocument d;
  try {
    read_profile(d, write_profile(d, "profile_bad", "fallback x double @4 gp vector vector\n"));
    FAIL() << "no error";
  } catch (const gaigen::SpecError& e) {
    EXPECT_NE(std::string(e.what()).find("untitled.profile:10:10: count 'x' is not a number"), std::string::npos)
        << e.what();
  }
}
