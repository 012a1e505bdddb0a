#!/usr/bin/env bash
# Configures and builds the Release tree in build/ (binaries in build/bin/).
set -euo pipefail
cd "$(dirname "$0")"
./deps.sh
generator=()
command -v ninja >/dev/null && [ ! -f build/CMakeCache.txt ] && generator=(-G Ninja)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${generator[@]}"
cmake --build build --parallel "$(nproc)"
