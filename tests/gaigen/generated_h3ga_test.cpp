// h3ga: every generated function against the reference for the homogeneous
// model's metric: e0 e1 e2 e3, all Euclidean (the paper's section 4.4).
#include "generated_checks.hpp"
#include "h3ga_testing.hpp"

GENERATED_ALGEBRA_TESTS(h3ga, 2e-4, {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}})
