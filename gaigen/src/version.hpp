// The generator's version, written into profiles and generated headers.
#pragma once

namespace gaigen {
inline constexpr const char* generator_version = "1.0.0";
}
