// The 3D projective GA model (raytracer/models/pga4d.hpp) against 3D LA
// through its readout: the typed tests of ../readout_checks.hpp (every
// computation on seeded random inputs, the degenerate cases, the traversal
// checks) in both implementations and both float types.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../readout_checks.hpp"
#include "models/pga4d.hpp"

namespace rt::test {

template <class F, class I>
struct Readout<rt::PGA4D<F, I>> {  // plain numbers out of a PGA4D value
  using M = rt::PGA4D<F, I>;
  static V3 p(const typename M::Point& q) { return M::coordinates(q); }
  // An ideal point x e032 + y e013 + z e021.
  static V3 d(const typename M::Direction& u) {
    return {-double(u.get(p3ga::blade::e0_e2_e3)), double(u.get(p3ga::blade::e0_e1_e3)),
            -double(u.get(p3ga::blade::e0_e1_e2))};
  }
  // The plane n . e - delta e0.
  static V3 n(const typename M::Plane& pl) {
    return {double(pl.get(p3ga::blade::e1)), double(pl.get(p3ga::blade::e2)), double(pl.get(p3ga::blade::e3))};
  }
  static double delta(const typename M::Plane& pl) { return -double(pl.get(p3ga::blade::e0)); }
  // The line's stored direction, checked against its bivector's direction
  // part (e23 e31 e12), and its moment part (e01 e02 e03), r x u.
  static V3 u(const typename M::Line& l) {
    V3 u = d(l.u);
    V3 b{double(l.l.get(p3ga::blade::e2_e3)), -double(l.l.get(p3ga::blade::e1_e3)),
         double(l.l.get(p3ga::blade::e1_e2))};
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(u[k], b[k], 1e-3 * std::max(1.0, std::abs(b[k]))) << "direction of the bivector";
    return u;
  }
  static V3 m(const typename M::Line& l) {
    return {double(l.l.get(p3ga::blade::e0_e1)), double(l.l.get(p3ga::blade::e0_e2)),
            double(l.l.get(p3ga::blade::e0_e3))};
  }
};

using Models =
    ::testing::Types<rt::PGA4D<double, p3ga::impl<double>::specialized>, rt::PGA4D<double, p3ga::impl<double>::generic>,
                     rt::PGA4D<float, p3ga::impl<float>::specialized>, rt::PGA4D<float, p3ga::impl<float>::generic>>;
INSTANTIATE_TYPED_TEST_SUITE_P(PGA4D, ByReadout, Models);

}  // namespace rt::test
