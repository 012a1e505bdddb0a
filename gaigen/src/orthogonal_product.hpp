// The products of the specialized functions in whichever basis is shorter:
// the user basis (the symbolic product, as for a diagonal metric) or the
// orthogonal basis of a non-diagonal metric (congruence.hpp).
#pragma once
#include "expand.hpp"

namespace gaigen {

// a p b for the symbolic arguments a, b (user-basis coordinates). In the
// orthogonal basis, the statements appended to body convert each grade part
// of a and b (to_orthogonal_<g>), multiply (one term per pair of blades) and
// convert the result back (to_user_<g>); the value returned is then the
// user-basis coordinates as those statements' array elements.
SymMV shortest_product(const Algebra& alg, Product p, const SymMV& a, const SymMV& b, Variables& vars,
                       std::vector<Statement>& body, int& multiplications);

}  // namespace gaigen
