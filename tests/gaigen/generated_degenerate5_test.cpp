// degenerate5 (tests/gaigen/specs/degenerate5.gaspec): a dense degenerate 5D metric (one null direction orthogonal to
// all). The generic kernels and the larger specialized products multiply in the orthogonal basis found by congruence;
// both implementations and float types against the brute-force reference, which knows nothing of that basis.
#include "generated_checks.hpp"
#include "degenerate5_testing.hpp"

GENERATED_ALGEBRA_TESTS(
    degenerate5, 2e-3,
    {{1, 1, 0, 1, -2}, {1, 0, 1, 0, -3}, {0, 1, 1, 5, -3}, {1, 0, 5, 8, -11}, {-2, -3, -3, -11, 23.0 / 2}})
