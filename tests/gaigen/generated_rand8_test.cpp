// rand8 (tests/gaigen/specs/rand8.gaspec): a random dense rational metric in 8
// dimensions, every function in both implementations and float types against
// the brute-force reference; its products run in the exact orthogonal basis.
#include "generated_checks.hpp"
#include "rand8_testing.hpp"

GENERATED_ALGEBRA_TESTS(rand8, 5e-4,
                        {{-1, -2.0 / 3, -3, -2, 1, -1, 2, -1},
                         {-2.0 / 3, -3.0 / 2, -2, 1, 1.0 / 2, 2, 1, -3},
                         {-3, -2, 3.0 / 2, -1, -3.0 / 2, -2.0 / 3, -3.0 / 2, 2.0 / 3},
                         {-2, 1, -1, -2.0 / 3, 3, 1, 1, -2},
                         {1, 1.0 / 2, -3.0 / 2, 3, 1, 1.0 / 2, -1.0 / 3, -1.0 / 2},
                         {-1, 2, -2.0 / 3, 1, 1.0 / 2, -2, 1, -1},
                         {2, 1, -3.0 / 2, 1, -1.0 / 3, 1, 1, 1},
                         {-1, -3, 2.0 / 3, -2, -1.0 / 2, -1, 1, 1}})
