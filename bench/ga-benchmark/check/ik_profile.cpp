// Runs the suite's inverse kinematics (common/inverse_kinematics.hpp) once in
// the specialized types of an instrumented gabm_c3ga_ik (gaigen
// --instrument), which writes the profile of its calls at exit, to
// $GAIGEN_PROFILE_OUT: ik-profile.sh's rounds.
#include "gabm_c3ga_ik.hpp"
#include "inverse_kinematics.hpp"

int main() { gaigen_gabm::inverse_kinematics<gabm_c3ga_ik::impl<double>::specialized>::run(0.1, 0.2, 0.3, 0.4, 0.5); }
