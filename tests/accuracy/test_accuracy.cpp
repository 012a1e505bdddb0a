// The accuracy tool (bench/accuracy) on tests/raytracer/data/small.scene at
// 32x24: the reference against itself is exact, double is close to it and
// float further away, one row per configuration, even sampling, and the
// command line's outputs and errors. No timing is asserted.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "accuracy.hpp"
#include "reference.hpp"
#include "report.hpp"

namespace {

using namespace rt::accuracy;

const std::string kScene = std::string(RT_TEST_DATA_DIR) + "/small.scene";

const Results& results() {
  static Results r = [] {
    Options o;
    o.scene = kScene;
    o.width = 32, o.height = 24;
    o.runs = 1;
    o.with_reference = true;
    return run_accuracy(o);
  }();
  return r;
}

const Row& row(const std::string& id) {
  for (const Row& r : results().rows)
    if (config_id(r.info) == id) return r;
  throw std::runtime_error("no row " + id);
}

TEST(Accuracy, ReferenceAgainstItselfIsExact) {
  const Row& ref = results().rows.at(0);
  ASSERT_EQ(config_id(ref.info), "reference");
  const GeometricError& g = ref.geometry;
  EXPECT_GT(g.point.n, 100u);  // hits were compared
  EXPECT_GT(g.refracted.n, 10u);
  EXPECT_EQ(g.face_differs, 0u);
  EXPECT_EQ(g.point.max, 0.0);
  EXPECT_EQ(g.reflected.max, 0.0);
  EXPECT_EQ(g.refracted.max, 0.0);
  EXPECT_TRUE(std::isinf(ref.image.psnr_db));
  EXPECT_EQ(ref.image.pixels_over_2, 0u);
}

TEST(Accuracy, OneRowPerConfiguration) {
  std::vector<std::string> ids = configuration_ids();
  ASSERT_EQ(results().rows.size(), ids.size() + 1);  // and the reference
  // One row per configuration of the registry, each once.
  for (const rt::Config& c : rt::configs()) EXPECT_EQ(std::count(ids.begin(), ids.end(), c.name()), 1) << c.name();
  EXPECT_EQ(ids.size(), rt::configs().size());
  for (std::size_t k = 1; k < results().rows.size(); ++k) EXPECT_EQ(config_id(results().rows[k].info), ids[k - 1]);
  // The markdown table: a header, a rule, then one line per row.
  std::istringstream table(markdown_table(results()));
  std::size_t lines = 0;
  for (std::string line; std::getline(table, line);) lines += line.rfind("| ", 0) == 0;
  EXPECT_EQ(lines, results().rows.size() + 1);
}

TEST(Accuracy, DoubleIsCloseAndFloatIsFurther) {
  const GeometricError& d = row("3dla-double").geometry;
  EXPECT_GT(d.point.n, 100u);
  EXPECT_LT(d.point.median, 1e-14);
  EXPECT_LT(d.point.max, 1e-12);
  EXPECT_LT(d.reflected.max, 1e-12);
  EXPECT_LT(d.refracted.max, 1e-12);
  for (const Row& r : results().rows) {
    if (r.info.precision != rt::Precision::f32) continue;
    std::string id = config_id(r.info);
    const Row& dbl = row(id.substr(0, id.size() - 5) + "double");
    EXPECT_GT(r.geometry.point.median, 100 * dbl.geometry.point.median) << id;
    EXPECT_GT(r.geometry.reflected.median, 100 * dbl.geometry.reflected.median) << id;
    EXPECT_LT(r.geometry.point.median, 1e-5) << id;  // float, not garbage
    EXPECT_GE(dbl.image.psnr_db, r.image.psnr_db) << id;
  }
}

TEST(Accuracy, SamplesEvenlyUpToTheLimit) {
  EXPECT_EQ(even_sample(10, 3), (std::vector<std::size_t>{0, 3, 6}));
  EXPECT_EQ(even_sample(3, 5), (std::vector<std::size_t>{0, 1, 2}));
  Options o;
  o.scene = kScene;
  o.width = 32, o.height = 24;
  o.runs = 1;
  o.max_rays = 500;
  o.only = {"3dla-double"};
  Results r = run_accuracy(o);
  ASSERT_EQ(r.rows.size(), 1u);
  EXPECT_EQ(r.rays_sampled, 500u);
  EXPECT_EQ(r.rays_traced, results().rays_traced);
  EXPECT_GT(r.rays_traced, 500u);
  EXPECT_EQ(r.rows[0].geometry.rays, 500u);
}

// Runs the tool with `args`; returns its exit status and output (both streams).
int run(const std::string& args, std::string& output) {
  FILE* p = popen((std::string(RT_ACCURACY_EXE) + " " + args + " 2>&1").c_str(), "r");
  output.clear();
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) output += buf;
  int status = pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(AccuracyCli, WritesTheDocumentAndThePlot) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("accuracy-test-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::string out;
  int rc = run("--scene " + kScene + " --size 16x12 --runs 1 --configs 3dla-double,3dla-float --quiet --markdown " +
                   (dir / "a.md").string() + " --plot " + (dir / "a.png").string(),
               out);
  ASSERT_EQ(rc, 0) << out;
  std::ifstream png(dir / "a.png", std::ios::binary);
  char magic[8] = {};
  png.read(magic, 8);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  std::ifstream md(dir / "a.md");
  std::string doc((std::istreambuf_iterator<char>(md)), {});
  EXPECT_NE(doc.find("| 3dla double |"), std::string::npos);
  EXPECT_NE(doc.find("| 3dla float |"), std::string::npos);
  EXPECT_NE(doc.find("Machine: "), std::string::npos);
  EXPECT_NE(doc.find("build/bin/accuracy --scene"), std::string::npos);
  EXPECT_NE(doc.find("](a.png)"), std::string::npos);
  fs::remove_all(dir);
}

TEST(AccuracyCli, BadInputIsAnErrorWithAMessage) {
  std::string out;
  EXPECT_EQ(run("--runs 0", out), 2);
  EXPECT_NE(out.find("--runs: expected a positive integer, got '0'"), std::string::npos) << out;
  EXPECT_EQ(run("--scene " + kScene + " --configs 6dga-double", out), 2);
  EXPECT_NE(out.find("unknown configuration '6dga-double'"), std::string::npos) << out;
  EXPECT_EQ(run("--colour", out), 2);
  EXPECT_NE(out.find("unknown option '--colour'"), std::string::npos) << out;
  EXPECT_EQ(run("--scene " + kScene + " --size 32", out), 2);
  EXPECT_NE(out.find("--size: expected WxH"), std::string::npos) << out;
  EXPECT_EQ(run("--scene nowhere.scene", out), 2);
  EXPECT_NE(out.find("nowhere.scene: no such file"), std::string::npos) << out;
  EXPECT_EQ(run("--scene " + kScene + " --markdown /no/such/dir/a.md", out), 2);
  EXPECT_NE(out.find("--markdown: directory '/no/such/dir' does not exist"), std::string::npos) << out;
  EXPECT_EQ(run("--scene " + std::string(RT_TEST_DATA_DIR) + "/bad-keyword.scene --quiet", out), 1);
  EXPECT_NE(out.find("bad-keyword.scene:4: unknown keyword 'colour'"), std::string::npos) << out;
}

}  // namespace
