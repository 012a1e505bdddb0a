#!/usr/bin/env bash
# A per-scene build (docs/raytracer.md, "Per-scene builds"): configures
# BUILD_DIR with the ray tracer features SCENE needs, as
# `raytrace --print-features SCENE` of the full build prints them, and builds
# the TARGETs (default: each model's specialized double executable, or its
# only double one; scripts/registry.sh).
# Arguments after `--` go to cmake's configure step (e.g. gaigen's profile
# options). Needs the full build first (./build.sh), or RT_FEATURES_TOOL set
# to any ray tracer executable; JOBS sets the build's parallelism.
# Usage: scripts/scene-build.sh SCENE BUILD_DIR [TARGET ...] [-- CMAKE_ARG ...]
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 SCENE BUILD_DIR [TARGET ...] [-- CMAKE_ARG ...]" >&2
  exit 2
fi
root=$(cd "$(dirname "$0")/.." && pwd)
scene=$1 dir=$2
shift 2
targets=() cmake_args=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do targets+=("$1"); shift; done
[ $# -gt 0 ] && shift && cmake_args=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  source "$root/scripts/registry.sh"
  while read -r c; do targets+=("rt-$c"); done < <(fast_double_configs)
fi
tool=${RT_FEATURES_TOOL:-$root/build/bin/raytrace}
if [ ! -x "$tool" ]; then
  echo "$0: $tool is not built: run ./build.sh first, or set RT_FEATURES_TOOL" >&2
  exit 1
fi
features=$("$tool" --print-features "$scene")
echo "$scene: RT_FEATURES=$features"
generator=()
command -v ninja >/dev/null && [ ! -f "$dir/CMakeCache.txt" ] && generator=(-G Ninja)
cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=Release "${generator[@]}" "-DRT_FEATURES=$features" \
  ${cmake_args[@]+"${cmake_args[@]}"}
cmake --build "$dir" --parallel "${JOBS:-$(nproc)}" --target "${targets[@]}"
