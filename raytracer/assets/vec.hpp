#pragma once
// Plain-number vectors shared by every asset: no model's types leak in here.
#include <array>

namespace rt {

using Vec3d = std::array<double, 3>;
using Vec2d = std::array<double, 2>;

}  // namespace rt
