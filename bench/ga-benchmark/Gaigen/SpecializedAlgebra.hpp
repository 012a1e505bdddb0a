// ga-benchmark's Gaigen solution: gaigen's specialized types, one per grade.
#pragma once
#include "gaigen_algebra.hpp"
using gaigen_impl = gaigen_algebra::impl<gabm::real_t>::specialized;
