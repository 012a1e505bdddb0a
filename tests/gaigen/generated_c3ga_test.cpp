// c3ga: every generated function against the reference for the conformal
// model's metric: no e1 e2 e3 ni with no.ni = -1 and null no, ni.
#include "c3ga_testing.hpp"
#include "generated_checks.hpp"

GENERATED_ALGEBRA_TESTS(c3ga, 2e-4, {{0, 0, 0, 0, -1}, {0, 1, 0, 0, 0}, {0, 0, 1, 0, 0}, {0, 0, 0, 1, 0}, {-1, 0, 0, 0, 0}})
