// Case 7: long chains of motions in each model's own operator (rotor,
// versor, matrix, outermorphism): M::compose and M::renormalize.
#include "case_support.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <string>

namespace rt::stability {

CaseResult motion_chains(Configs& configs, std::size_t steps) {
  CaseResult res{"long chains of motions",
                 "A cycle of 1000 small motions (seed 7: 500 random rotations of up to 0.05 rad about random axes, "
                 "each with a random translation of up to 0.01 per coordinate, then their inverses in reverse order, "
                 "so that every full cycle is exactly the identity) composed " +
                     std::to_string(steps) +
                     " times by the model's M::compose, without and with M::renormalize after each composition. "
                     "The composed motion moves the origin o and the points e_i to p_o and p_i; with c_i = p_i - p_o, "
                     "orthogonality is max |c_i . c_j| (i != j), length max ||c_i| - 1|, position max |p - p_exact| "
                     "(the exact motion is the identity).",
                 {"steps", "orthogonality", "length", "position", "renormalized: orthogonality", "renormalized: length",
                  "renormalized: position"},
                 {"Asserted: no NaN or Inf, and with renormalization orthogonality and length within 16 times the "
                  "float type's epsilon; without it, and the positions, are measured, not asserted: "
                  "they grow with the chain, which is what renormalization is for."},
                 {}};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Motion> cycle;
  for (int i = 0; i < 500; ++i) {
    Motion m = Motion::rotation({u(rng), u(rng), u(rng)}, 0.05 * u(rng));
    m.t = {0.01 * u(rng), 0.01 * u(rng), 0.01 * u(rng)};
    cycle.push_back(m);
  }
  for (int i = 499; i >= 0; --i) {  // the inverses: q conjugated, t' = -R^T t
    Motion inv;
    const Motion& m = cycle[std::size_t(i)];
    inv.q = {m.q[0], -m.q[1], -m.q[2], -m.q[3]};
    Vec3d r = inv.rotate(m.t);
    inv.t = {-r[0], -r[1], -r[2]};
    cycle.push_back(inv);
  }
  const accuracy::Vec3L exact[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  struct Drift {
    double orthogonality = 0, length = 0, position = 0;
    bool finite = true;
  };
  auto drift = [&](const std::array<accuracy::Vec3L, 4>& p) {
    Drift d;
    accuracy::Vec3L c[3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) c[i][k] = p[i + 1][k] - p[0][k];
    auto dot = [](const accuracy::Vec3L& a, const accuracy::Vec3L& b) {
      return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    };
    for (int i = 0; i < 3; ++i) {
      d.length = std::max(d.length, double(std::abs(std::sqrt(dot(c[i], c[i])) - 1)));
      for (int j = 0; j < i; ++j) d.orthogonality = std::max(d.orthogonality, double(std::abs(dot(c[i], c[j]))));
    }
    for (int i = 0; i < 4; ++i) {
      d.finite = d.finite && finite(p[i]);
      Real dx = p[i][0] - exact[i][0], dy = p[i][1] - exact[i][1], dz = p[i][2] - exact[i][2];
      d.position = std::max(d.position, double(std::sqrt(dx * dx + dy * dy + dz * dz)));
    }
    return d;
  };
  for (auto& c : configs) {
    Drift raw = drift(c->chain(cycle, steps, false)), renormalized = drift(c->chain(cycle, steps, true));
    CaseRow row = row_of(*c);
    row.values = {double(steps),       raw.orthogonality,    raw.length, raw.position, renormalized.orthogonality,
                  renormalized.length, renormalized.position};
    if (!raw.finite || !renormalized.finite) row.violations.push_back("a composed motion moved a point to NaN or Inf");
    const double bound = 16 * (c->info().precision == rt::Precision::f32   ? 0x1p-23
                               : c->info().precision == rt::Precision::f64 ? 0x1p-52
                                                                           : 0x1p-63);
    if (renormalized.orthogonality > bound || renormalized.length > bound)
      row.violations.push_back("renormalized, the motion is not rigid: orthogonality " +
                               std::to_string(renormalized.orthogonality) + ", length " +
                               std::to_string(renormalized.length));
    res.rows.push_back(row);
  }
  return res;
}

}  // namespace rt::stability
