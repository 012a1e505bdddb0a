// The order in which a function's result fields write their terms. The
// arithmetic is fixed by the expansion; the order decides what GCC's SLP
// vectorizer can pack. It packs two neighbouring fields (one SSE2 register of
// doubles) when their expressions have the same operations term by term and
// read neighbouring (or the same) coordinates; a field that opens with a
// negated term, or whose terms line up with its neighbour's in another order,
// costs shuffles or stays scalar.
#pragma once
#include <functional>
#include <utility>
#include <vector>

#include "symbolic.hpp"

namespace gaigen {

// Where a variable is read from: the argument and the coordinate's position
// in its type; argument -1 for a local (an intermediate, the scalar s_, ...).
struct Coordinate {
  int argument = -1, slot = -1;
};
using Term = std::pair<Monomial, Rational>;

// The fields' terms in emission order: each even field opens with a positive
// term if it has one; each odd field takes, position by position, the term
// that best matches its even neighbour's (same sign, same or next coordinate
// in each factor, same degree and coefficient), the rest after.
std::vector<std::vector<Term>> order_terms(const std::vector<Poly>& fields,
                                           const std::function<Coordinate(int)>& where);

}  // namespace gaigen
