// ga-benchmark's GaigenGeneric solution: gaigen's generic multivector mv.
#pragma once
#include "gaigen_algebra.hpp"
using gaigen_impl = gaigen_algebra::impl<gabm::real_t>::generic;
