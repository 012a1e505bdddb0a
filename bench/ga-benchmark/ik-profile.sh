#!/usr/bin/env bash
# bench/ga-benchmark/ik-profile.sh [GAIGEN]      (GAIGEN: build/bin/gaigen)
#
# Writes ik-profiles/: the profiles from which gaigen specializes the suite's
# inverse kinematics (common/inverse_kinematics.hpp) in gabm_c3ga_ik, whose
# spec (write_specs.py) has only the types of its inputs. Each round generates
# the algebra instrumented from the profiles so far, runs the algorithm once
# (check/ik_profile.cpp) and keeps its profile, until a round records no
# fallback: a step whose specialization returns a plain number ends a chain
# of fallbacks, and the next round records the steps after it. Run it again
# when the algorithm or its spec changes (a profile of another spec is an
# error at build time; tests/ga-benchmark fails on a fallback left).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
gaigen=$(realpath "${1:-$here/../../build/bin/gaigen}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 "$here/write_specs.py" "$work" --models c3ga > /dev/null
out=$here/ik-profiles
rm -rf "$out"
mkdir -p "$out"
options=()
for round in 1 2 3 4 5 6; do
  "$gaigen" "$work/gabm_c3ga_ik.gaspec" --instrument "${options[@]}" --out "$work/generated"
  c++ -std=c++20 -O0 -I"$work/generated" -I"$here/common" "$here/check/ik_profile.cpp" \
    "$work/generated/gabm_c3ga_ik.cpp" -o "$work/run"
  profile=$out/round$round.profile
  GAIGEN_PROFILE_OUT=$profile "$work/run"
  if ! grep -q '^fallback' "$profile"; then
    rm "$profile"
    echo "ik-profile.sh: $((round - 1)) profiles in $out" >&2
    exit 0
  fi
  options+=(--profile "$profile")
done
echo "ik-profile.sh: fallbacks left after $round rounds" >&2
exit 1
