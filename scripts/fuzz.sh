#!/usr/bin/env bash
# Fuzzes the readers of outside input with libFuzzer, under AddressSanitizer
# and UndefinedBehaviorSanitizer (clang 14, build-fuzz/):
#   scripts/fuzz.sh [SECONDS [HARNESS...]]   each harness for SECONDS (default 30)
# The harnesses: spec profile scene obj png (the default, CI's) and assimp (the other
# mesh formats through Assimp, left out by default: Assimp 5.2 hangs and leaks
# within a minute, docs/assets.md).
# First every saved crash input (tests/fuzz/crashes/HARNESS/*, of every
# harness, assimp's too) runs as a regression; then each harness fuzzes from a seed corpus of the project's own
# files, with its dictionary. A finding is saved to build-fuzz/findings/ and
# fails the run. The harnesses run nproc at a time. CI runs each for 20 seconds
# (.ci/run): three rounds of two on its 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "usage: scripts/fuzz.sh [SECONDS]" >&2; exit 2; }
mkdir -p build-fuzz
log=build-fuzz/build.log
flags="-O1 -g -fsanitize=address,undefined -fno-sanitize-recover=all -fsanitize=fuzzer-no-link"
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=None -DFIVE_MODELS_FUZZ=ON \
  -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_CXX_FLAGS="$flags" > "$log" 2>&1 || { cat "$log"; exit 1; }
cmake --build build-fuzz --parallel "$(nproc)" --target fuzz_spec fuzz_profile fuzz_scene fuzz_obj fuzz_assimp fuzz_png >> "$log" 2>&1 || { tail -50 "$log"; exit 1; }

declare -A seeds=(
  [spec]="algebras tests/gaigen/specs tests/gaigen/bad"
  [profile]="tests/fuzz/seeds/profile"
  [scene]="scenes tests/raytracer/data"
  [obj]="tests/fuzz/seeds/obj"
  [assimp]="tests/fuzz/seeds/assimp"
  [png]="tests/raytracer/data docs/results"
)
declare -A patterns=([spec]="*.gaspec" [profile]="*.profile" [scene]="*.scene" [obj]="*.obj" [assimp]="*.*" [png]="*.png")
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1
# One harness's saved crash inputs, replayed; fails on any finding.
replay_one() {
  local h=$1 crashes=tests/fuzz/crashes/$1
  compgen -G "$crashes/*" > /dev/null || return 0
  echo "== fuzz_$h: $(ls "$crashes" | wc -l) saved inputs"
  build-fuzz/bin/fuzz_$h -runs=0 "$crashes"/* > "build-fuzz/$h-regressions.log" 2>&1 ||
    { tail -30 "build-fuzz/$h-regressions.log"; return 1; }
}
# One harness's fuzzing; its report in build-fuzz/$h.report.
fuzz_one() {
  local h=$1 exe=build-fuzz/bin/fuzz_$1 corpus=build-fuzz/corpus/$1 log=build-fuzz/$1.log crashes=tests/fuzz/crashes/$1
  local status=0
  rm -rf "$corpus" && mkdir -p "$corpus" build-fuzz/findings/$h
  # The seeds under 1 MiB (-size counts in whole units rounded up: -1M would take only empty files).
  for dir in ${seeds[$h]}; do find "$dir" -maxdepth 1 -name "${patterns[$h]}" -size -1024k -exec cp {} "$corpus"/ \; ; done
  compgen -G "$corpus/*" > /dev/null || { echo "== fuzz_$h: no seed in ${seeds[$h]}"; return 1; }
  if "$exe" -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
       -dict=tests/fuzz/$h.dict -artifact_prefix=build-fuzz/findings/$h/ "$corpus" > "$log" 2>&1; then
    echo "== fuzz_$h: $(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$') executions in ${seconds} s, no finding"
  else
    echo "== fuzz_$h: FINDING (saved in build-fuzz/findings/$h/; copy it to $crashes/ once fixed)"
    tail -40 "$log"
    status=1
  fi
  return $status
}
# The harnesses run nproc at a time (each is one process on one core); their
# reports are printed in order.
harnesses=(spec profile scene obj png)
[ $# -gt 1 ] && harnesses=("${@:2}")
jobs=$(nproc)
status=0
for h in spec profile scene obj assimp png; do replay_one "$h" || status=1; done
for ((i = 0; i < ${#harnesses[@]}; i += jobs)); do
  pids=()
  for h in "${harnesses[@]:i:jobs}"; do
    fuzz_one "$h" > "build-fuzz/$h.report" 2>&1 &
    pids+=($!)
  done
  for j in "${!pids[@]}"; do
    wait "${pids[$j]}" || status=1
    cat "build-fuzz/${harnesses[$((i + j))]}.report"
  done
done
exit $status
