// cl22 (tests/gaigen/specs/cl22.gaspec): Cl(2,2) in a skewed basis, every function
// kind in both implementations and float types, against the brute-force reference.
#include "generated_checks.hpp"
#include "cl22_testing.hpp"

// Random odd versors of the split metric can have <V ~V> near 0, so that V X V^-1
// reaches 2e4 by cancellation: float keeps about three digits there.
GENERATED_ALGEBRA_TESTS(cl22, 2e-3, {{1, 0, 0.5, 0}, {0, 1, 0, -1.0 / 3}, {0.5, 0, -1, 0}, {0, -1.0 / 3, 0, -1}})
