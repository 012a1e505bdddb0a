// skew4 (tests/gaigen/specs/skew4.gaspec): a non-diagonal, indefinite metric
// with every function kind, outermorphisms included, in both implementations
// and float types, against the brute-force reference.
#include "generated_checks.hpp"
#include "skew4_testing.hpp"

GENERATED_ALGEBRA_TESTS(skew4, 5e-4, {{1, 0.5, 0, 0}, {0.5, 2, 1.0 / 3, 0}, {0, 1.0 / 3, -1, -0.25}, {0, 0, -0.25, 1}})
