#!/usr/bin/env bash
# Installs the Debian packages the build needs, if any is missing.
# Sourced by run.sh and test.sh; one list, so the two cannot drift apart.
set -euo pipefail
packages=(
  build-essential cmake ninja-build pkg-config python3 dpkg-dev
  libpng-dev zlib1g-dev libfltk1.3-dev fluid
  libbenchmark-dev libgtest-dev libgmock-dev
  nlohmann-json3-dev libtinyobjloader-dev libcli11-dev
  libassimp-dev          # mesh files in every format but OBJ (raytracer/assets/mesh_file.cpp)
  assimp-testmodels      # real mesh files for ctest -L assimp_models and scenes/engine.scene
  libembree-dev gnuplot-nox
  libeigen3-dev   # Garamon's and TbGAL's, for scripts/ga-benchmark.sh only
  valgrind   # callgrind, for scripts/instruction_counts.py
  clang-14 libclang-rt-14-dev clang-format-14   # the sanitizer and fuzz builds; scripts/format.sh
  xvfb xauth x11-apps   # the viewer tests' X server, and xwd for their screenshots (tests/viewer)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing missing Debian packages: ${missing[*]}"
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
