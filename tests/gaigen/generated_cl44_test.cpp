// cl44 (tests/gaigen/specs/cl44.gaspec): Cl(4,4) with off-diagonal entries,
// every function in both implementations and float types against the
// brute-force reference.
#include "generated_checks.hpp"
#include "cl44_testing.hpp"

GENERATED_ALGEBRA_TESTS(cl44, 5e-4,
                        {{1, 0, 0, 0, 1.0 / 2, 0, 0, 0},
                         {0, 1, 0, 0, 0, -1.0 / 3, 0, 0},
                         {0, 0, 1, 1.0 / 4, 0, 0, 0, 0},
                         {0, 0, 1.0 / 4, 1, 0, 0, 0, 0},
                         {1.0 / 2, 0, 0, 0, -1, 0, 0, 0},
                         {0, -1.0 / 3, 0, 0, 0, -1, 0, 0},
                         {0, 0, 0, 0, 0, 0, -1, 1.0 / 5},
                         {0, 0, 0, 0, 0, 0, 1.0 / 5, -1}})
