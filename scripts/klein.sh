#!/usr/bin/env bash
# Our PGA against klein (bench/klein/), as one command:
#   scripts/klein.sh KLEIN_DIR [--repetitions N] [--calls N] [--markdown FILE]
# KLEIN_DIR is a checkout of jeremyong/klein (git clone
# https://github.com/jeremyong/klein, outside this tree). Builds bench_klein's
# four variants (bench/klein/CMakeLists.txt) in build-klein/ (Release,
# -DKLEIN_DIR), each of which first checks every operation's results against
# klein's (a mismatch stops here); times them on one core (Google Benchmark,
# N repetitions of at least 0.2 s each, default 5, both sides interleaved at
# random; real time); counts each side's instructions per call under
# callgrind (--calls N per function, default 20480); and writes the table
# (default docs/results/klein.md) with the date, machine, compiler and both
# commits (scripts/klein_report.py). About 5 minutes on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."

usage() { sed -n '2,3p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
need() { [ $# -ge 2 ] || { echo "klein.sh: $1 needs a value" >&2; usage; }; }
[ $# -ge 1 ] || usage
case "$1" in -h|--help) usage ;; esac
klein_dir=$(realpath "$1"); shift
repetitions=5 calls=20480 markdown=docs/results/klein.md
while [ $# -gt 0 ]; do
  case "$1" in
    --repetitions) need "$@"; repetitions="$2"; shift 2 ;;
    --calls) need "$@"; calls="$2"; shift 2 ;;
    --markdown) need "$@"; markdown="$2"; shift 2 ;;
    -h|--help) usage ;;
    *) echo "klein.sh: unknown argument '$1'" >&2; usage ;;
  esac
done
[ -f "$klein_dir/public/klein/klein.hpp" ] || { echo "klein.sh: $klein_dir: not a klein checkout" >&2; exit 2; }
command -v valgrind > /dev/null || { echo "klein.sh: needs valgrind (callgrind)" >&2; exit 2; }

variants="bench_klein bench_klein_slp bench_klein_sse41 bench_klein_avx2"
start=$SECONDS
mkdir -p build-klein
cmake -S . -B build-klein -G Ninja -DCMAKE_BUILD_TYPE=Release -DKLEIN_DIR="$klein_dir" > build-klein/build.log
# shellcheck disable=SC2086
cmake --build build-klein --target $variants -j2 >> build-klein/build.log
echo "klein.sh: built in $((SECONDS - start)) s" >&2
out=build-klein/results
mkdir -p "$out"
pin=()
command -v taskset > /dev/null && pin=(taskset -c 0)
for v in $variants; do
  start=$SECONDS
  "${pin[@]}" "build-klein/bin/$v" --benchmark_repetitions="$repetitions" --benchmark_enable_random_interleaving=true \
    --benchmark_min_time=0.2 \
    --benchmark_out="$out/$v.json" --benchmark_out_format=json --benchmark_format=console > "$out/$v.txt" 2> "$out/$v.check"
  valgrind --tool=callgrind --callgrind-out-file="$out/$v.callgrind" "build-klein/bin/$v" --calls "$calls" \
    2> "$out/$v.valgrind" > /dev/null
  callgrind_annotate --inclusive=yes --threshold=100 "$out/$v.callgrind" > "$out/$v.annotate"
  echo "klein.sh: $v timed and counted in $((SECONDS - start)) s" >&2
done
python3 scripts/klein_report.py --results "$out" --calls "$calls" --klein-dir "$klein_dir" --bin build-klein/bin \
  --variants $variants > "$markdown"
echo "klein.sh: wrote $markdown" >&2
