// dense6 (tests/gaigen/specs/dense6.gaspec): a random dense rational 6D metric. The generic
// kernels and the larger specialized products multiply in the orthogonal
// basis found by congruence; both implementations and float types against the
// brute-force reference, which knows nothing of that basis.
#include "generated_checks.hpp"
#include "dense6_testing.hpp"

GENERATED_ALGEBRA_TESTS(dense6, 2e-3,
                        {{4, 1, -5, -1, 2, -5.0 / 2},
                         {1, 2, 1.0 / 3, 1, -4, 4.0 / 3},
                         {-5, 1.0 / 3, -1.0 / 3, 4.0 / 3, -2, -1.0 / 2},
                         {-1, 1, 4.0 / 3, -4, 5.0 / 2, -4},
                         {2, -4, -2, 5.0 / 2, 4, 5.0 / 2},
                         {-5.0 / 2, 4.0 / 3, -1.0 / 2, -4, 5.0 / 2, 2}})
