// The suite's inverse kinematics for a gaigen solution: common/inverse_kinematics.hpp.
#pragma once
#include "inverse_kinematics.hpp"

GABM_DEFINE_ALGORITHM_INVERSE_KINEMATICS(ang1, ang2, ang3, ang4, ang5) {
  return gaigen_gabm::inverse_kinematics<gaigen_impl>::run(ang1, ang2, ang3, ang4, ang5);
}
