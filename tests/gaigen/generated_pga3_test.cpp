// pga3 (tests/gaigen/specs/pga3.gaspec): 3D projective GA Cl(3,0,1), with its degenerate e0, every function
// kind in both implementations and float types, against the brute-force reference.
#include "generated_checks.hpp"
#include "pga3_testing.hpp"

GENERATED_ALGEBRA_TESTS(pga3, 5e-4, {{0, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}})
