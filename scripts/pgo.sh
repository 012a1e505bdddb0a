#!/usr/bin/env bash
# The profile-guided loop of the paper's section 5.2, as one command:
#   scripts/pgo.sh [--scene FILE ...] [--model M ...] [--from-thin]
#                  [--only-used] [--runs N] [--size WxH] [--markdown FILE]
# Round 0 builds the specialized double executables of the models on a
# generated algebra (the registry's, default: all of them) from the specs
# (algebras/, or algebras/thin with --from-thin: types and constants, no
# functions) and renders every scene with each, profiled. Each later round
# regenerates from all the profiles so far (gaigen --profile, and --only-used
# with --only-used), rebuilds and renders again, until no fallback is left
# (at most 3 rounds). Then every round's unprofiled executables, the full
# specs' (build/bin, from ./build.sh) and the baseline (3D LA) are timed in alternation (in an
# order that rotates each run), and
# the table is printed (and written to FILE with --markdown): per model and
# round, fallbacks, generated functions, the full-render ratio to the baseline (render
# phase, medians of N runs, one thread, at 640x480 unless --size says), generated code, the stripped
# executable and the image difference against the baseline.
# Work goes to build-pgo/: profiled/ and plain/ trees, profiles/, exes/rK/.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/registry.sh

scenes=() models=() from_thin=0 only_used=0 runs=5 size=640x480 markdown=""
usage() { sed -n '2,4p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
need() { [ $# -ge 2 ] || { echo "pgo.sh: $1 needs a value" >&2; usage; }; }
while [ $# -gt 0 ]; do
  case "$1" in
    --scene) need "$@"; scenes+=("$(realpath "$2")"); shift 2 ;;
    --model) need "$@"; models+=("$2"); shift 2 ;;
    --from-thin) from_thin=1; shift ;;
    --only-used) only_used=1; shift ;;
    --runs) need "$@"; runs="$2"; shift 2 ;;
    --size) need "$@"; size="$2"; shift 2 ;;
    --markdown) need "$@"; markdown="$2"; shift 2 ;;
    -h|--help) usage ;;
    *) echo "pgo.sh: unknown argument '$1'" >&2; usage ;;
  esac
done
[ ${#scenes[@]} -gt 0 ] || scenes=("$PWD/scenes/paper.scene")
ga=$(ga_models | tr '\n' ' ')
[ ${#models[@]} -gt 0 ] || read -r -a models <<<"$ga"
[[ "$runs" =~ ^[1-9][0-9]*$ ]] || { echo "pgo.sh: --runs needs a positive number" >&2; exit 2; }
declare -A algebra_of
for m in "${models[@]}"; do
  [[ " $ga " =~ " $m " ]] || { echo "pgo.sh: --model $m: only the models on a generated algebra (${ga% }) are generated" >&2; exit 2; }
  algebra_of[$m]=$(algebra_of "$m")
done
baseline=$(baseline_model)
for s in "${scenes[@]}"; do [ -f "$s" ] || { echo "pgo.sh: no scene $s" >&2; exit 2; }; done
for exe in gaigen imgdiff "rt-$baseline-double"; do
  [ -x build/bin/$exe ] || { echo "pgo.sh: build/bin/$exe is missing; run ./build.sh first" >&2; exit 1; }
done
specs=$PWD/algebras
[ $from_thin = 1 ] && specs=$PWD/algebras/thin
work=$PWD/build-pgo
rm -rf "$work/profiles" "$work/exes" "$work/images" && mkdir -p "$work/profiles" "$work/exes" "$work/images"
exe_of() { echo "rt-$1-specialized-double"; }
targets=() && for m in "${models[@]}"; do targets+=("$(exe_of "$m")"); done
start=$SECONDS
log() { printf '[pgo %4ds] %s\n' $((SECONDS - start)) "$*" >&2; }

# build TREE PROFILED ROUND: configure TREE on the specs and the profiles so
# far, and build the models' executables (log in TREE.log).
build() {
  local tree=$work/$1 profiled=$2 round=$3 profile_dir=""
  [ "$round" -gt 0 ] && profile_dir=$work/profiles
  local used=OFF && [ $only_used = 1 ] && [ "$round" -gt 0 ] && used=ON
  cmake -S . -B "$tree" -G Ninja -DCMAKE_BUILD_TYPE=Release -DGAIGEN_PROFILE="$profiled" -DGAIGEN_SPEC_DIR="$specs" \
    -DGAIGEN_PROFILE_DIR="$profile_dir" -DGAIGEN_ONLY_USED=$used -DGAIGEN_EXECUTABLE="$PWD/build/bin/gaigen" > "$tree.log" 2>&1 &&
    cmake --build "$tree" --parallel "$(nproc)" --target "${targets[@]}" >> "$tree.log" 2>&1 ||
    { tail -40 "$tree.log" >&2; echo "pgo.sh: the build in $tree failed (log: $tree.log)" >&2; exit 1; }
}
# The fallbacks (calls, all float types) that a round's profiles of one algebra record.
fallbacks_of() { cat "$work/profiles/$1.r$2."*.profile | awk '$1 == "fallback" { n += $2 } END { print n + 0 }'; }

declare -A fallbacks functions code_lines code_bytes exe_bytes
last=0
for round in 0 1 2 3; do
  log "round $round: profiled build"
  build profiled ON $round
  left=0
  for s in "${scenes[@]}"; do
    for m in "${models[@]}"; do
      a=${algebra_of[$m]}
      (cd "$work" && "$work/profiled/bin/$(exe_of "$m")" --scene "$s" --out "$work/images/profiled.png" --quiet \
        --profile-out "$work/profiles/$a.r$round.$(basename "$s" .scene).profile" >> "$work/renders.log" 2>&1) ||
        { echo "pgo.sh: the profiled render of $s with $m failed" >&2; exit 1; }
    done
  done
  for m in "${models[@]}"; do
    a=${algebra_of[$m]}
    fallbacks[$m.$round]=$(fallbacks_of "$a" "$round")
    left=$((left + ${fallbacks[$m.$round]}))
  done
  log "round $round: $left fallbacks left; unprofiled build"
  build plain OFF $round
  mkdir -p "$work/exes/r$round"
  for m in "${models[@]}"; do
    a=${algebra_of[$m]} e=$(exe_of "$m")
    cp "$work/plain/bin/$e" "$work/exes/r$round/$e"
    strip -o "$work/exes/r$round/$e.stripped" "$work/exes/r$round/$e"
    exe_bytes[$m.$round]=$(stat -c %s "$work/exes/r$round/$e.stripped")
    gen=$work/plain/generated/$a
    functions[$m.$round]=$(awk '/specialized_functions\[\] = \{/ { on = 1; floats++; next } on && /^};/ { on = 0 }
                                 on && /^    \{"[^"]/ { n++ } END { print n / floats }' "$gen/$a.hpp")
    code_lines[$m.$round]=$(cat "$gen/$a.hpp" "$gen/$a.cpp" | wc -l)
    code_bytes[$m.$round]=$(cat "$gen/$a.hpp" "$gen/$a.cpp" | wc -c)
  done
  last=$round
  # With --only-used, at least one regeneration: it drops what nothing called.
  [ $left = 0 ] && { [ $only_used = 0 ] || [ $round -gt 0 ]; } && break
done
[ $left = 0 ] || log "fallbacks are left after round $last (see $work/profiles)"

# Timing: rounds of the baseline, the full specs' executables and every round's, in
# alternation; the render phase of each run, one thread.
render_seconds() {  # EXE SCENE OUT.png
  "$1" --scene "$2" --out "$3" --size "$size" --threads 1 --quiet --stats-json "$work/stats.json" > /dev/null &&
    python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["seconds_render"])' "$work/stats.json"
}
declare -A times
for s in "${scenes[@]}"; do
  sn=$(basename "$s" .scene)
  log "timing on $sn: $runs runs"
  # key|executable, in an order that rotates by one each run, so that no
  # configuration always runs right after the same one.
  configs=("$baseline|build/bin/rt-$baseline-double")
  for m in "${models[@]}"; do
    configs+=("$m.full|build/bin/$(exe_of "$m")")
    for ((k = 0; k <= last; ++k)); do configs+=("$m.$k|$work/exes/r$k/$(exe_of "$m")"); done
  done
  for ((r = 0; r < runs; ++r)); do
    for ((i = 0; i < ${#configs[@]}; ++i)); do
      c=${configs[$(((i + r) % ${#configs[@]}))]} key=${c%%|*} exe=${c#*|}
      # A round that still falls back is many times slower: one run tells.
      [ "${fallbacks[$key]:-0}" = 0 ] || [ $r = 0 ] || continue
      times[$key.$sn]+="$(render_seconds "$exe" "$s" "$work/images/$key.$sn.png") "
    done
  done
done
median() { tr ' ' '\n' | grep . | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
spread() { tr ' ' '\n' | grep . | sort -g | awk 'NR == 1 { lo = $1 } { hi = $1 } END { printf "%.3f-%.3f", lo, hi }'; }
over() { build/bin/imgdiff "$work/images/$baseline.$2.png" "$1" | awk '$1 == "pixels_over_2_of_255" { print $2 }'; }

table=$work/pgo.md
{
  echo "# Profile-guided regeneration (scripts/pgo.sh)"
  echo
  echo "From $( [ $from_thin = 1 ] && echo 'the thin specs (algebras/thin)' || echo 'the full specs (algebras)')$( [ $only_used = 1 ] && echo ', --only-used'),"
  echo "on $(for s in "${scenes[@]}"; do printf '%s ' "$(realpath --relative-to=. "$s")"; done)at $size, one thread, medians of $runs"
  echo "alternating runs (render phase). 'full spec' is build/bin's executable, built"
  echo "from algebras/NAME.gaspec. Round 0 is the spec as it is; round K is regenerated"
  echo "from the profiles of rounds 0..K-1."
  echo
  for s in "${scenes[@]}"; do
    sn=$(basename "$s" .scene)
    t3=$(echo "${times[$baseline.$sn]}" | median)
    echo "### $sn ($baseline: $(printf '%.3f' "$t3") s)"
    echo
    echo "| model | build | fallbacks | functions | ratio to $baseline | render s (min-max) | generated lines | generated bytes | stripped exe bytes | px > 2/255 vs $baseline |"
    echo "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"
    for m in "${models[@]}"; do
      tf=$(echo "${times[$m.full.$sn]}" | median)
      full_exe=$(strip -o "$work/full.stripped" "build/bin/$(exe_of "$m")" && stat -c %s "$work/full.stripped")
      echo "| $m | full spec | | | $(awk -v a="$tf" -v b="$t3" 'BEGIN { printf "%.3f", a / b }') | $(echo "${times[$m.full.$sn]}" | spread) | | | $full_exe | $(over "$work/images/$m.full.$sn.png" "$sn") |"
      for ((k = 0; k <= last; ++k)); do
        tk=$(echo "${times[$m.$k.$sn]}" | median)
        echo "| $m | round $k | ${fallbacks[$m.$k]} | ${functions[$m.$k]} | $(awk -v a="$tk" -v b="$t3" 'BEGIN { printf "%.3f", a / b }') | $(echo "${times[$m.$k.$sn]}" | spread) | ${code_lines[$m.$k]} | ${code_bytes[$m.$k]} | ${exe_bytes[$m.$k]} | $(over "$work/images/$m.$k.$sn.png" "$sn") |"
      done
    done
    echo
  done
  echo "Fallbacks are the calls that the round's profiled renders made without a"
  echo "specialization (all scenes); a round with fallbacks is timed once. Functions"
  echo "are the specialized functions per float type. Took $((SECONDS - start)) s."
} > "$table"
cat "$table"
[ -z "$markdown" ] || cp "$table" "$markdown"
[ $left = 0 ] || { echo "pgo.sh: $left fallbacks left after round $last" >&2; exit 1; }
