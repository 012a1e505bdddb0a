// The generator's version, written into profiles and generated headers: the
// project's version (CMake's project(VERSION), as GAIGEN_VERSION).
#pragma once

#ifndef GAIGEN_VERSION
#error "GAIGEN_VERSION is defined by gaigen/CMakeLists.txt (the project's version)"
#endif

namespace gaigen {
inline constexpr const char *generator_version = GAIGEN_VERSION;
}
