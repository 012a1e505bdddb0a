// The 4D GA model (raytracer/models/ga4d.hpp) against 3D LA
// through its readout: the typed tests of ../readout_checks.hpp (every
// computation on seeded random inputs, the degenerate cases, the traversal
// checks) in both implementations and both float types.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../readout_checks.hpp"
#include "models/ga4d.hpp"

namespace rt::test {

template <class F, class I>
struct Readout<rt::GA4D<F, I>> {  // plain numbers out of a GA4D value
  using M = rt::GA4D<F, I>;
  static V3 p(const typename M::Point& q) { return M::coordinates(q); }
  static V3 d(const typename M::Direction& u) {
    return {double(u.get(h3ga::blade::e1)), double(u.get(h3ga::blade::e2)), double(u.get(h3ga::blade::e3))};
  }
  // The plane's unit normal and distance from its dual p* = n - delta e0.
  static V3 n(const typename M::Plane& pl) {
    auto v = dual(pl);
    return {double(v.get(h3ga::blade::e1)), double(v.get(h3ga::blade::e2)), double(v.get(h3ga::blade::e3))};
  }
  static double delta(const typename M::Plane& pl) { return -double(dual(pl).get(h3ga::blade::e0)); }
  // Direction and moment of the line's 2-blade: l = e0 ^ u + m, m = r x u as a bivector.
  static V3 u(const typename M::Line& l) {
    return {double(l.l.get(h3ga::blade::e0_e1)), double(l.l.get(h3ga::blade::e0_e2)),
            double(l.l.get(h3ga::blade::e0_e3))};
  }
  static V3 m(const typename M::Line& l) {
    return {double(l.l.get(h3ga::blade::e2_e3)), -double(l.l.get(h3ga::blade::e1_e3)),
            double(l.l.get(h3ga::blade::e1_e2))};
  }
};

using Models =
    ::testing::Types<rt::GA4D<double, h3ga::impl<double>::specialized>, rt::GA4D<double, h3ga::impl<double>::generic>,
                     rt::GA4D<float, h3ga::impl<float>::specialized>, rt::GA4D<float, h3ga::impl<float>::generic>>;
INSTANTIATE_TYPED_TEST_SUITE_P(GA4D, ByReadout, Models);

}  // namespace rt::test
