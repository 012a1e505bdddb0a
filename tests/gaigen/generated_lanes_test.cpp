// lanes (tests/gaigen/specs/lanes.gaspec): the lane emission (`lanes 4`) on 3D projective GA, every function in
// both implementations and float types against the brute-force reference, and the lane code really emitted.
#include <fstream>
#include <sstream>

#include "generated_checks.hpp"
#include "lanes_testing.hpp"

GENERATED_ALGEBRA_TESTS(lanes, 5e-4, {{0, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}})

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
