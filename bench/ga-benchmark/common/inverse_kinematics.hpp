// The suite's inverse kinematics algorithm (AlgorithmInverseKinematics.cpp)
// in conformal D3, basis e1 e2 e3 no ni, for A = gabm_c3ga_ik::impl<double>::
// specialized or ::generic: the same steps as the suite's GATL, Versor and
// Garamon solutions, with their expp, the exponential's Taylor series to the
// fourth power (so that all solutions compute the same, inexact, rotors).
// Its inputs are built in tight types (a point's no = 1, the constants no and
// ni), so that the generator, from the profiles of this code (ik-profiles/),
// works out every step's result type from the operations: a rotor about the
// z axis is scalar + e1^e2, a translator scalar + t ^ ni.
#pragma once

#include <tuple>
#include <type_traits>

#include "operations.hpp"

namespace gaigen_gabm {

template <class A>
struct inverse_kinematics {
  using F = typename A::F;
  using typed = typename A::typed;

  static auto point(F x, F y, F z) { return A::from(typename typed::point{x, y, z, (x * x + y * y + z * z) / 2}); }
  static auto euclidean_vector(F x, F y, F z) { return A::from(typename typed::direction{x, y, z}); }
  static auto no() { return A::from(typename typed::noType{}); }
  static auto ni() { return A::from(typename typed::niType{}); }
  static auto one() { return A::from(typename typed::kvector0{1}); }
  // x times k, where x may be a plain number.
  static auto times(const auto& x, F k) {
    if constexpr (std::is_arithmetic_v<std::decay_t<decltype(x)>>)
      return x * k;
    else
      return scale(x, k);
  }

  // 1 + x + x^2 / 2 + x^3 / 6 + x^4 / 24, in Horner's form as Garamon's. Where
  // x x is a scalar (or zero: a translator's t ^ ni), the specialized
  // products return plain numbers, which lift makes values of the algebra.
  static auto expp(const auto& x) {
    const auto inner = add(scale(x, F(1) / 6), lift<A>(times(gp(x, x), F(1) / 24)));
    const auto middle = add(scale(x, F(1) / 2), lift<A>(gp(x, inner)));
    return add(add(x, lift<A>(gp(x, middle))), one());
  }
  static auto line(const auto& p, const auto& q) { return dual(op(op(p, q), ni())); }

  static auto run(F ang1, F ang2, F ang3, F ang4, F ang5) {
    const F d1 = 200, d2 = 680, d3 = 150, d4 = 140, d5 = F(1142) / 10, l12 = 890, l23 = 880;
    const F J1_x = d1, J1_y = 0, J1_z = d2;
    const F J2_x = d1, J2_y = 0, J2_z = d2 + l12;
    const F J3_x = d1 + l23, J3_y = 0, J3_z = d2 + l12 + d3;
    const F Jg_x = d1 + l23 + d4 + d5, Jg_y = 0, Jg_z = d2 + l12 + d3;
    const auto J1 = point(J1_x, J1_y, J1_z), J2 = point(J2_x, J2_y, J2_z);
    const auto J3 = point(J3_x, J3_y, J3_z), Jg = point(Jg_x, Jg_y, Jg_z);

    const auto Lz = dual(op(op(no(), point(0, 0, 1)), ni()));
    const auto R1 = expp(scale(Lz, ang1 / 2));

    const auto L2 = apply_unit_versor(R1, line(J1, point(J1_x, J1_y + 1, J1_z)));
    const auto R2 = expp(scale(L2, ang2 / 2));
    const auto R21 = gp(R2, R1);
    const auto J2_f = apply_unit_versor(R21, J2);

    const auto L3 = apply_unit_versor(R21, line(J2, point(J2_x, J2_y + 1, J2_z)));
    const auto R3 = expp(scale(L3, ang3 / 2));

    // sp(X, e_i) is X's e_i coordinate (blade bitmaps 1, 2, 4)
    const auto J2_rot1 = apply_unit_versor(R1, J2);
    const auto t2 =
        euclidean_vector(J2_f.get(1) - J2_rot1.get(1), J2_f.get(2) - J2_rot1.get(2), J2_f.get(4) - J2_rot1.get(4));
    const auto T2 = expp(scale(op(t2, ni()), F(-1) / 2));

    const auto R3T2R1 = gp(gp(R3, T2), R1);
    const auto L4 = apply_unit_versor(R3T2R1, normalize(line(J3, Jg)));
    const auto R4 = expp(scale(L4, ang4 / 2));

    const auto Lg = apply_unit_versor(gp(R4, R3T2R1), line(J3, point(J3_x, J3_y + 1, J3_z)));
    const auto Rg = expp(scale(Lg, ang5 / 2));

    const auto Jg_f = apply_unit_versor(gp(Rg, R3T2R1), Jg);
    return std::make_tuple(R1, R2, R3, T2, R4, Rg, Jg_f);
  }
};

}  // namespace gaigen_gabm
