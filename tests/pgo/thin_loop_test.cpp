// The profile-guided loop on each model on a generated algebra (the
// registry's, RT_GA_MODELS), from its thin spec
// (algebras/thin: types and constants, no functions): the profiled build
// renders tests/raytracer/data/small.scene and the paper scene (small) by
// fallbacks alone, gaigen --profile with both profiles (merged) specializes
// everything they called, and the regenerated build renders both with no
// fallback left, to the same images, which match the baseline's. For the first also: the
// regenerated build unprofiled (no trace of the instrumentation, the same
// images), and --only-used on the full spec (fewer functions, the same image).
// The builds are at -O0: they take seconds, and the renders are tiny.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "assets/image.hpp"
#include "run_command.hpp"
#include "tools/image_compare.hpp"

namespace fs = std::filesystem;

namespace {

struct Model {
  std::string name;     // the configuration's model
  std::string algebra;  // its generated algebra
};
void PrintTo(const Model& m, std::ostream* os) { *os << m.name; }

// RT_GA_MODELS: "model=algebra,..." from the registry (tests/pgo/CMakeLists.txt).
std::vector<Model> ga_models() {
  std::vector<Model> out;
  std::stringstream list(RT_GA_MODELS);
  for (std::string item; std::getline(list, item, ',');)
    out.push_back({item.substr(0, item.find('=')), item.substr(item.find('=') + 1)});
  return out;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string scenes[] = {std::string(RT_TEST_DATA_DIR) + "/small.scene", std::string(SCENE_DIR) + "/paper.scene"};
const char* const scene_names[] = {"small", "paper"};
const char* const size = "64x48";

class ThinLoop : public ::testing::TestWithParam<Model> {
 protected:
  fs::path dir = fs::path(TEST_TMP_DIR) / GetParam().name;
  void SetUp() override {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir);
  }
  // gaigen on the model's spec (thin or full) with these options, into dir/gen; its --summary.
  std::string generate(const std::string& gen, bool thin, const std::string& options) {
    const std::string spec = std::string(SPEC_DIR) + (thin ? "/thin/" : "/") + GetParam().algebra + ".gaspec";
    Outcome g =
        run_command(std::string(GAIGEN_EXE) + " " + spec + " --out " + (dir / gen).string() + " --summary " + options);
    EXPECT_EQ(g.status, 0) << g.output;
    return g.output;
  }
  // The model's specialized double executable, built against dir/gen.
  fs::path build(const std::string& gen) {
    const std::string id = "mrt_" + GetParam().name + "_specialized_double";
    const fs::path exe = dir / gen / "rt";
    Outcome c = run_command(std::string(CXX_COMPILER) + " -std=c++20 -O0 -DNDEBUG -I" RT_SOURCE_DIR " -I" +
                            (dir / gen).string() + " " + RT_ENTRY_DIR "/" + id + "_entry.cpp " RT_ENTRY_DIR "/" + id +
                            "_main.cpp " + (dir / gen / GetParam().algebra).string() + ".cpp @" RT_LINK_FILE " -o " +
                            exe.string());
    EXPECT_EQ(c.status, 0) << c.output.substr(0, 4000);
    return exe;
  }
  // Renders scene k with exe into dir/gen/NAME.png; a profiled build writes dir/gen/NAME.profile.
  void render(const fs::path& exe, const std::string& gen, int k) {
    const fs::path out = dir / gen / scene_names[k];
    Outcome r = run_command("GAIGEN_PROFILE_OUT=" + out.string() + ".profile " + exe.string() + " --scene " +
                            scenes[k] + " --size " + size + " --quiet --out " + out.string() + ".png");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  rt::ImageDiff diff(const fs::path& a, const fs::path& b) {
    return rt::compare_images(rt::read_png(a.string()), rt::read_png(b.string()));
  }
};

TEST_P(ThinLoop, RegenerationFromProfilesLeavesNoFallbackAndTheSameImages) {
  for (int k = 0; k < 2; ++k) {
    Outcome r = run_command(std::string(RT_BASELINE_EXE) + " --scene " + scenes[k] + " --size " + size +
                            " --quiet --out " + (dir / scene_names[k]).string() + "-baseline.png");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  generate("thin", true, "--instrument");
  const fs::path thin = build("thin");
  for (int k = 0; k < 2; ++k) render(thin, "thin", k);
  ASSERT_FALSE(HasFailure());
  std::string profiles;
  for (int k = 0; k < 2; ++k) {
    const fs::path p = dir / "thin" / (std::string(scene_names[k]) + ".profile");
    EXPECT_NE(read(p).find("\nfallback "), std::string::npos) << p;  // the thin spec has no function
    profiles += " --profile " + p.string();
  }
  const std::string summary = generate("regenerated", true, "--instrument" + profiles);
  const fs::path regenerated = build("regenerated");
  for (int k = 0; k < 2; ++k) render(regenerated, "regenerated", k);
  ASSERT_FALSE(HasFailure());
  for (int k = 0; k < 2; ++k) {
    SCOPED_TRACE(scene_names[k]);
    const std::string png = std::string(scene_names[k]) + ".png";
    const std::string profile = read(dir / "regenerated" / (std::string(scene_names[k]) + ".profile"));
    EXPECT_EQ(profile.find("\nfallback "), std::string::npos) << profile;
    EXPECT_NE(profile.find("\ncalled "), std::string::npos) << profile;
    EXPECT_EQ(diff(dir / "thin" / png, dir / "regenerated" / png).max_abs_diff, 0);
    EXPECT_EQ(
        diff(dir / (std::string(scene_names[k]) + "-baseline.png"), dir / "regenerated" / png).pixels_over_2_of_255,
        0u);
  }
  if (GetParam().name != ga_models().front().name) return;

  // Unprofiled, the same regeneration holds no trace of the instrumentation and renders the same.
  generate("plain", true, profiles.substr(1));
  for (const char* file : {".hpp", ".cpp"})
    for (const char* trace : {"profile_", "traced_mv", "observe_", "GAIGEN_PROFILE_OUT"})
      EXPECT_EQ(read(dir / "plain" / (GetParam().algebra + file)).find(trace), std::string::npos) << trace;
  const fs::path plain = build("plain");
  for (int k = 0; k < 2; ++k) {
    render(plain, "plain", k);
    const std::string png = std::string(scene_names[k]) + ".png";
    EXPECT_EQ(diff(dir / "regenerated" / png, dir / "plain" / png).max_abs_diff, 0) << png;
    EXPECT_FALSE(fs::exists(dir / "plain" / (std::string(scene_names[k]) + ".profile")));
  }

  // --only-used on the full spec, from the small scene's profile: fewer functions, the same image.
  const std::string full = generate("full", false, "--instrument");
  render(build("full"), "full", 0);
  ASSERT_FALSE(HasFailure());
  const std::string used = generate("used", false, "--only-used " + (dir / "full" / "small.profile").string());
  auto functions = [](const std::string& s) {
    const size_t at = s.find("specialized functions (");
    return at == std::string::npos ? -1 : std::stoi(s.substr(at + 23));
  };
  EXPECT_GT(functions(used), 0) << used;
  EXPECT_LT(functions(used), functions(full)) << used;
  render(build("used"), "used", 0);
  EXPECT_EQ(diff(dir / "full" / "small.png", dir / "used" / "small.png").max_abs_diff, 0);
}

INSTANTIATE_TEST_SUITE_P(Models, ThinLoop, ::testing::ValuesIn(ga_models()),
                         [](const auto& param) { return "m" + param.param.name; });

}  // namespace
