// lanes (tests/gaigen/specs/lanes.gaspec): the lane emission (`lanes 4`) on 3D projective GA, every specialized
// function in both float types against the brute-force reference, and the lane code really emitted. (The generic
// multivector is the same code as pga3's, which generated_pga3_test.cpp checks.)
#include <fstream>
#include <sstream>

#include "generated_checks.hpp"
#include "lanes_testing.hpp"

namespace {

struct lanes_tables {
  static constexpr int dimension = lanes::dimension;
  static constexpr const int* blade_at = lanes::blade_at;
};
const checks::Ref& lanes_reference() {
  static const checks::Ref ref(
      std::vector<std::vector<double>>{{0, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}});
  return ref;
}

// Every specialized function of one float type (its testing entries) against the reference.
template <class MV, class F, class Entries, size_t N>
void check_specialized(const Entries& entries, F (&om_matrix)[N][N], MV (*apply_om)(const MV&), double tolerance) {
  auto m = checks::set_om_matrix(om_matrix);
  checks::check_all_functions<lanes_tables, MV, F>(lanes_reference(), entries, tolerance, 20, m, apply_om);
}

}  // namespace

TEST(lanes, SpecializedDoubleMatchesReference) {
  using lanes::f64::mv;
  check_specialized(
      lanes::f64::testing::entries, lanes::f64::testing::om_matrix,
      +[](const mv& x) { return apply_om(lanes::f64::make_om(lanes::f64::testing::om_matrix), x); }, 1e-10);
}

TEST(lanes, SpecializedFloatMatchesReference) {
  using lanes::f32::mv;
  check_specialized(
      lanes::f32::testing::entries, lanes::f32::testing::om_matrix,
      +[](const mv& x) { return apply_om(lanes::f32::make_om(lanes::f32::testing::om_matrix), x); }, 5e-4);
}

// The products and sandwiches came out laned (the model found them cheaper), so that the checks above test it.
TEST(lanes, HeaderHasLaneCode) {
  std::ifstream in(LANES_HEADER);
  std::stringstream text;
  text << in.rdbuf();
  const std::string h = text.str();
  for (const char* signature : {"inline motor gp([[maybe_unused]] const motor& a_, [[maybe_unused]] const motor& b_)",
                                "inline point apply_unit_versor([[maybe_unused]] const motor& a_, [[maybe_unused]] "
                                "const point& b_)"}) {
    const size_t at = h.find(signature);
    ASSERT_NE(at, std::string::npos) << signature;
    EXPECT_NE(h.find("__builtin_shufflevector", at), std::string::npos) << signature;
    EXPECT_LT(h.find("__builtin_shufflevector", at), h.find("\n}\n", at)) << signature << ": not laned";
  }
}
