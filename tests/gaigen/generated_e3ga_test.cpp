// e3ga: every generated function, specialized and generic, double and float,
// against the reference built from the metric of 3D Euclidean space.
#include "e3ga_testing.hpp"
#include "generated_checks.hpp"

GENERATED_ALGEBRA_TESTS(e3ga, 2e-4, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}})
