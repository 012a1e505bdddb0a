// cl33 (tests/gaigen/specs/cl33.gaspec): signature (3,3) as three null pairs
// with off-diagonal couplings. The generic kernels and the larger specialized products multiply in the orthogonal
// basis found by congruence; both implementations and float types against the
// brute-force reference, which knows nothing of that basis.
#include "generated_checks.hpp"
#include "cl33_testing.hpp"

GENERATED_ALGEBRA_TESTS(cl33, 2e-3,
                        {{0, -1, -1, 0, 0, 0},
                         {-1, 0, 0, 0, 1.0 / 2, 0},
                         {-1, 0, 0, -1, 0, 1.0 / 2},
                         {0, 0, -1, 0, 0, -1.0 / 2},
                         {0, 1.0 / 2, 0, 0, 0, -1},
                         {0, 0, 1.0 / 2, -1.0 / 2, -1, 0}})
