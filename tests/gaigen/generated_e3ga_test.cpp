// e3ga: every generated function, specialized and generic, double and float,
// against the reference built from the metric of 3D Euclidean, e1 e2 e3.
#include "e3ga_testing.hpp"
#include "generated_checks.hpp"

namespace {

struct Tables {
  static constexpr int dimension = e3ga::dimension;
  static constexpr const int* blade_at = e3ga::blade_at;
};
const checks::Ref& reference() {
  static const checks::Ref ref(std::vector<std::vector<double>>{{{1,0,0},{0,1,0},{0,0,1}}});   // written here, not read from the spec
  return ref;
}

TEST(e3ga, SpecializedAndGenericDoubleMatchReference) {
  checks::check_all_functions<Tables, e3ga::f64::mv, double>(reference(), e3ga::f64::testing::entries, 1e-10);
}
TEST(e3ga, SpecializedAndGenericFloatMatchReference) {
  checks::check_all_functions<Tables, e3ga::f32::mv, float>(reference(), e3ga::f32::testing::entries, 2e-4);
}
TEST(e3ga, GenericOnFullMultivectorsDouble) {
  checks::check_generic_on_full<Tables, e3ga::f64::mv, double>(reference(), 1e-10);
}
TEST(e3ga, GenericOnFullMultivectorsFloat) {
  checks::check_generic_on_full<Tables, e3ga::f32::mv, float>(reference(), 2e-4);
}

}  // namespace
