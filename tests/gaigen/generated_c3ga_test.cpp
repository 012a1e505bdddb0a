// c3ga: every generated function, specialized and generic, double and float,
// against the reference built from the metric of the conformal model, no e1 e2 e3 ni with no.ni = -1.
#include "c3ga_testing.hpp"
#include "generated_checks.hpp"

namespace {

struct Tables {
  static constexpr int dimension = c3ga::dimension;
  static constexpr const int* blade_at = c3ga::blade_at;
};
const checks::Ref& reference() {
  static const checks::Ref ref(std::vector<std::vector<double>>{{{0,0,0,0,-1},{0,1,0,0,0},{0,0,1,0,0},{0,0,0,1,0},{-1,0,0,0,0}}});   // written here, not read from the spec
  return ref;
}

TEST(c3ga, SpecializedAndGenericDoubleMatchReference) {
  checks::check_all_functions<Tables, c3ga::f64::mv, double>(reference(), c3ga::f64::testing::entries, 1e-10);
}
TEST(c3ga, SpecializedAndGenericFloatMatchReference) {
  checks::check_all_functions<Tables, c3ga::f32::mv, float>(reference(), c3ga::f32::testing::entries, 2e-4);
}
TEST(c3ga, GenericOnFullMultivectorsDouble) {
  checks::check_generic_on_full<Tables, c3ga::f64::mv, double>(reference(), 1e-10);
}
TEST(c3ga, GenericOnFullMultivectorsFloat) {
  checks::check_generic_on_full<Tables, c3ga::f32::mv, float>(reference(), 2e-4);
}

}  // namespace
