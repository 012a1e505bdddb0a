// grassmann3 (tests/gaigen/specs/grassmann3.gaspec): the zero metric (a Grassmann algebra), every function
// kind in both implementations and float types, against the brute-force reference.
#include "generated_checks.hpp"
#include "grassmann3_testing.hpp"

GENERATED_ALGEBRA_TESTS(grassmann3, 5e-4, {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}})
