// complex1 (tests/gaigen/specs/complex1.gaspec): one dimension, e.e = -1 (the complex numbers), every function
// kind in both implementations and float types, against the brute-force reference.
#include "generated_checks.hpp"
#include "complex1_testing.hpp"

GENERATED_ALGEBRA_TESTS(complex1, 5e-4, {{-1}})
