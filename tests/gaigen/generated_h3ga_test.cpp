// h3ga: every generated function, specialized and generic, double and float,
// against the reference built from the metric of the homogeneous model, e0 e1 e2 e3 all Euclidean (paper section 4.4).
#include "h3ga_testing.hpp"
#include "generated_checks.hpp"

namespace {

struct Tables {
  static constexpr int dimension = h3ga::dimension;
  static constexpr const int* blade_at = h3ga::blade_at;
};
const checks::Ref& reference() {
  static const checks::Ref ref(std::vector<std::vector<double>>{{{1,0,0,0},{0,1,0,0},{0,0,1,0},{0,0,0,1}}});   // written here, not read from the spec
  return ref;
}

TEST(h3ga, SpecializedAndGenericDoubleMatchReference) {
  checks::check_all_functions<Tables, h3ga::f64::mv, double>(reference(), h3ga::f64::testing::entries, 1e-10);
}
TEST(h3ga, SpecializedAndGenericFloatMatchReference) {
  checks::check_all_functions<Tables, h3ga::f32::mv, float>(reference(), h3ga::f32::testing::entries, 2e-4);
}
TEST(h3ga, GenericOnFullMultivectorsDouble) {
  checks::check_generic_on_full<Tables, h3ga::f64::mv, double>(reference(), 1e-10);
}
TEST(h3ga, GenericOnFullMultivectorsFloat) {
  checks::check_generic_on_full<Tables, h3ga::f32::mv, float>(reference(), 2e-4);
}

}  // namespace
