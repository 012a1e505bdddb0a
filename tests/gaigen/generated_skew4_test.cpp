// skew4: a non-diagonal, indefinite metric (tests/gaigen/specs/skew4.gaspec)
// with every function kind, including outermorphisms, in both
// implementations and float types, against the brute-force reference.
#include "generated_checks.hpp"
#include "skew4_testing.hpp"

namespace {

struct Tables {
  static constexpr int dimension = skew4::dimension;
  static constexpr const int* blade_at = skew4::blade_at;
};
const std::vector<std::vector<double>> metric = {   // written here, not read from the spec
    {1, 0.5, 0, 0}, {0.5, 2, 1.0 / 3, 0}, {0, 1.0 / 3, -1, -0.25}, {0, 0, -0.25, 1}};
const checks::Ref& reference() {
  static const checks::Ref ref(metric);
  return ref;
}
const std::vector<std::vector<double>> linear_map = {
    {0.9, -0.3, 0.2, 1.5}, {0.1, 1.1, -0.4, 0.0}, {-0.2, 0.5, 0.8, -2.0}, {0.3, 0.0, 0.1, 1.0}};

template <class F, class MV> MV generic_om(const MV& x);
template <> skew4::f64::mv generic_om<double>(const skew4::f64::mv& x) {
  return apply_om(skew4::f64::make_om(skew4::f64::testing::om_matrix), x);
}
template <> skew4::f32::mv generic_om<float>(const skew4::f32::mv& x) {
  return apply_om(skew4::f32::make_om(skew4::f32::testing::om_matrix), x);
}
template <class F, size_t N> void set_matrix(F (&m)[N][N]) {
  for (size_t i = 0; i < N; ++i)
    for (size_t j = 0; j < N; ++j) m[i][j] = F(linear_map[i][j]);
}

TEST(skew4, SpecializedAndGenericDoubleMatchReference) {
  set_matrix(skew4::f64::testing::om_matrix);
  checks::check_all_functions<Tables, skew4::f64::mv, double>(reference(), skew4::f64::testing::entries, 1e-10, 20, linear_map,
                                                              &generic_om<double, skew4::f64::mv>);
}
TEST(skew4, SpecializedAndGenericFloatMatchReference) {
  set_matrix(skew4::f32::testing::om_matrix);
  std::vector<std::vector<double>> rounded = linear_map;
  for (auto& row : rounded)
    for (double& x : row) x = double(float(x));
  checks::check_all_functions<Tables, skew4::f32::mv, float>(reference(), skew4::f32::testing::entries, 5e-4, 20, rounded,
                                                             &generic_om<float, skew4::f32::mv>);
}
TEST(skew4, GenericOnFullMultivectorsDouble) {
  checks::check_generic_on_full<Tables, skew4::f64::mv, double>(reference(), 1e-10);
}

}  // namespace
