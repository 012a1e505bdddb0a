#!/usr/bin/env bash
# The stripped size of each model's specialized double executable in a
# per-scene build (scripts/scene-build.sh) of each SCENE, against the full
# build in build/, the generated code of its algebra, and the pixels over
# 2/255 between the two builds' renders of the scene (imgdiff); prints
# Markdown tables. A per-scene build has the core features its scene needs and
# the algebras generated with gaigen --only-used from the scene's profiles,
# which a profiled build of the full specs (DIR-profiled) writes first. One
# build directory, DIR (default build-scene), is reconfigured for each scene in
# turn.
# Usage: scripts/scene-sizes.sh [--dir DIR] SCENE ...   (after ./build.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build-scene
if [ "${1:-}" = "--dir" ]; then dir=$2; shift 2; fi
[ $# -gt 0 ] || { echo "usage: $0 [--dir DIR] SCENE ..." >&2; exit 2; }
source scripts/registry.sh
# Each model's fastest double configuration, and the algebra of those on one.
models=() && while read -r c; do models+=("$c"); done < <(fast_double_configs)
targets=("${models[@]/#/rt-}")
declare -A algebra_of
while read -r name model impl precision; do
  a=$(algebra_of "$model")
  [ "$a" = - ] || [[ ! " ${models[*]} " =~ " $name " ]] || algebra_of[$name]=$a
done < <(registry_configs)
for m in "${models[@]}"; do
  [ -x "build/bin/rt-$m" ] || { echo "$0: build/bin/rt-$m is missing; run ./build.sh first" >&2; exit 1; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
size() { strip -o "$tmp/x" "$1" && stat -c %s "$tmp/x"; }
code() { cat "$1/generated/$2/$2.hpp" "$1/generated/$2/$2.cpp" | wc -c; }
# The profiles: each GA model renders each scene in a profiled build of the full specs.
cmake -S . -B "$dir-profiled" -G Ninja -DCMAKE_BUILD_TYPE=Release -DGAIGEN_PROFILE=ON \
  -DGAIGEN_EXECUTABLE="$PWD/build/bin/gaigen" > "$tmp/configure.log" 2>&1 || { cat "$tmp/configure.log" >&2; exit 1; }
profiled_targets=() && for m in "${!algebra_of[@]}"; do profiled_targets+=("rt-$m"); done
cmake --build "$dir-profiled" --parallel "$(nproc)" --target "${profiled_targets[@]}" >&2
profiles=$PWD/$dir-profiles
rm -rf "$profiles"
for scene in "$@"; do
  name=$(basename "$scene" .scene)
  mkdir -p "$profiles/$name"
  for m in "${!algebra_of[@]}"; do
    "$dir-profiled/bin/rt-$m" --scene "$scene" --out "$tmp/profiled.png" --quiet \
      --profile-out "$profiles/$name/${algebra_of[$m]}.profile" >/dev/null
  done
done
declare -A bytes over generated
header="| executable | full build |" rule="|---|---|" features=""
for scene in "$@"; do
  name=$(basename "$scene" .scene)
  scripts/scene-build.sh "$scene" "$dir" "${targets[@]}" -- -DGAIGEN_PROFILE_DIR="$profiles/$name" -DGAIGEN_ONLY_USED=ON \
    -DGAIGEN_EXECUTABLE="$PWD/build/bin/gaigen" >&2
  for m in "${models[@]}"; do
    bytes[$name,$m]=$(size "$dir/bin/rt-$m")
    [ -z "${algebra_of[$m]:-}" ] || generated[$name,$m]=$(code "$dir" "${algebra_of[$m]}")
    "build/bin/rt-$m" --scene "$scene" --out "$tmp/full.png" --quiet >/dev/null
    "$dir/bin/rt-$m" --scene "$scene" --out "$tmp/scene.png" --quiet >/dev/null
    over[$name,$m]=$(build/bin/imgdiff "$tmp/full.png" "$tmp/scene.png" | awk '/pixels_over_2_of_255/ { print $2 }')
  done
  header+=" $name |" rule+="---|"
  features+="- \`$scene\`: \`-DRT_FEATURES=$(build/bin/raytrace --print-features "$scene")\`"$'\n'
done
echo "Stripped bytes (\`strip -o\`), the per-scene build's share of the full build's, and the"
echo "pixels over 2/255 between the two builds' renders of the scene."
echo
echo "$header"
echo "$rule"
for m in "${models[@]}"; do
  full=$(size "build/bin/rt-$m")
  row="| rt-$m | $full |"
  for scene in "$@"; do
    b=${bytes[$(basename "$scene" .scene),$m]}
    row+=" $b ($(awk -v b="$b" -v f="$full" 'BEGIN { printf "%.1f%%", 100 * b / f }'), ${over[$(basename "$scene" .scene),$m]} px) |"
  done
  echo "$row"
done
echo
echo "Generated code of the GA models' algebras (NAME.hpp and NAME.cpp, bytes), full specs"
echo "against gaigen --only-used from the scene's profiles:"
echo
echo "$header"
echo "$rule"
for m in "${models[@]}"; do
  [ -n "${algebra_of[$m]:-}" ] || continue
  full=$(code build "${algebra_of[$m]}")
  row="| ${algebra_of[$m]} (rt-$m) | $full |"
  for scene in "$@"; do
    b=${generated[$(basename "$scene" .scene),$m]}
    row+=" $b ($(awk -v b="$b" -v f="$full" 'BEGIN { printf "%.1f%%", 100 * b / f }')) |"
  done
  echo "$row"
done
echo
echo "Features of each per-scene build:"
echo
printf '%s' "$features"
