#!/usr/bin/env bash
# scripts/ga-benchmark.sh GABM_DIR PEERS_DIR [--models M ...] [--dims D ...]
#     [--solutions S ...] [--operations O ...] [--jobs N] [--cpu C] [--out FILE]
#
# Runs ga-benchmark (github.com/ga-developers/ga-benchmark, checked out in
# GABM_DIR) with gaigen's solutions (bench/ga-benchmark: Gaigen, the
# specialized types, and GaigenGeneric, the generic mv) beside the peers
# checked out in PEERS_DIR: gatl (laffernandes/gatl), versor
# (wolftype/versor), garamon (vincentnozick/garamon), tbgal
# (laffernandes/tbgal) if present. It
#   1. installs this tree's gaigen into a prefix (cmake --install build),
#   2. builds the peers' libraries (Versor's libvsr, Garamon's generator and
#      the algebras of the chosen models; GATL and TbGAL are header-only),
#   3. links source/Gaigen and source/GaigenGeneric into GABM_DIR and builds
#      the suite's programs of the chosen subset (-j N, default 1),
#   4. runs each on one core (taskset -c C, default 1), every solution of a
#      case one after the other, and
#   5. runs the correctness check (bench/ga-benchmark/check/Check.cpp) for
#      Gaigen and GATL on the subset's cases, unless --no-check, and
#   6. writes the report (default docs/results/ga-benchmark.md, and its plot
#      beside it): bench/ga-benchmark/report.py.
# Everything it builds goes to GABM_DIR/gaigen-work/, where the results of
# successive runs accumulate (a case run again replaces its old result; the
# report lists each run's subset and times): remove it to start afresh.
# Nothing of the suite or the peers is needed by this tree's build or tests.
# The suite's Versor adapter needs Versor's 3-argument metric<P, Q, conformal>,
# before its commit 5e70aa5 (2019): check out 5e70aa5^ in PEERS_DIR/versor.
#   --models      conformal euclidean minkowski homogeneous (default: conformal euclidean)
#   --dims        base space dimensions D (default: 3); a model runs those in its range
#   --solutions   default: Gaigen GaigenGeneric GATL Versor Garamon TbGAL
#   --operations  BinaryOperations UnaryOperations AlgorithmInverseKinematics (default: all)
#   --no-check      leave out step 5
#   --no-benchmark  leave out steps 3 and 4 (a check of its own subset)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
usage() { sed -n '2,3p' "$0" | sed 's/^# //' >&2; exit 2; }
[ $# -ge 2 ] || usage
[ -f "$1/Macros.hpp" ] || { echo "$1: not a ga-benchmark checkout (no Macros.hpp)" >&2; exit 2; }
[ -d "$2" ] || { echo "$2: no such directory" >&2; exit 2; }
gabm=$(cd "$1" && pwd) peers=$(cd "$2" && pwd)
shift 2
models=(conformal euclidean) dims=(3) jobs=1 cpu=1 out=$root/docs/results/ga-benchmark.md check=yes benchmark=yes
solutions=(Gaigen GaigenGeneric GATL Versor Garamon TbGAL)
operations=(BinaryOperations UnaryOperations AlgorithmInverseKinematics)
list_of() {  # the words after an option, up to the next option
  local -n into=$1
  into=()
  shift
  for w in "$@"; do [[ $w == --* ]] && break; into+=("$w"); done
  [ ${#into[@]} -gt 0 ] || usage
}
while [ $# -gt 0 ]; do
  case $1 in
    --models) list_of models "${@:2}"; shift $((${#models[@]} + 1)) ;;
    --dims) list_of dims "${@:2}"; shift $((${#dims[@]} + 1)) ;;
    --solutions) list_of solutions "${@:2}"; shift $((${#solutions[@]} + 1)) ;;
    --operations) list_of operations "${@:2}"; shift $((${#operations[@]} + 1)) ;;
    --jobs) jobs=${2:?}; shift 2 ;;
    --cpu) cpu=${2:?}; shift 2 ;;
    --out) out=${2:?}; shift 2 ;;
    --no-check) check=no; shift ;;
    --no-benchmark) benchmark=no; shift ;;
    *) echo "unknown option '$1'" >&2; usage ;;
  esac
done
declare -A model_name=([conformal]=ConformalModel [euclidean]=EuclideanModel
                       [minkowski]=MinkowskiModel [homogeneous]=HomogeneousModel)
declare -A mnemonic=([conformal]=c [euclidean]=e [minkowski]=m [homogeneous]=h)
declare -A dim_range=([conformal]="2 3" [euclidean]="2 3 4 5" [minkowski]="2 3" [homogeneous]="2 3 4")
for m in "${models[@]}"; do
  [ -n "${model_name[$m]:-}" ] || { echo "--models: unknown model '$m'" >&2; exit 2; }
done

work=$gabm/gaigen-work
mkdir -p "$work/results"
times=$work/times.txt
subset="models ${models[*]}; dims ${dims[*]}; solutions ${solutions[*]}; operations ${operations[*]}"
step() {  # step NAME COMMAND...: runs and times one part
  local name=$1 t0
  shift
  t0=$(date +%s)
  echo "== $name" >&2
  "$@"
  echo "$name $(($(date +%s) - t0))" >> "$times"
}

# The algebras of the subset: garamon's names (c3ga, e3ga, ...).
algebras=()
for m in "${models[@]}"; do
  for d in "${dims[@]}"; do
    [[ " ${dim_range[$m]} " == *" $d "* ]] && algebras+=("${mnemonic[$m]}${d}ga")
  done
done
[ ${#algebras[@]} -gt 0 ] || { echo "no model has a dimension of --dims ${dims[*]}" >&2; exit 2; }

install_gaigen() {
  if [ ! -f "$root/build/build.ninja" ] && [ ! -f "$root/build/Makefile" ]; then
    cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release > "$work/gaigen-configure.log"
  fi
  cmake --build "$root/build" --target gaigen -j "$jobs" > "$work/gaigen-build.log"
  cmake --install "$root/build" --prefix "$work/prefix" > "$work/gaigen-install.log"
  # The install keeps the build's time stamp, which can be older than the
  # suite's last generation: a new gaigen removes the generated algebras, so
  # that the suite's build makes them again.
  if grep -q "^-- Installing: .*/bin/gaigen$" "$work/gaigen-install.log"; then rm -rf "$suite/generated"; fi
}

wanted() { [[ " ${solutions[*]} " == *" $1 "* ]]; }
peer_options=()
build_peers() {
  if wanted GATL && [ -f "$peers/gatl/cpp/include/gatl/ga/core.hpp" ]; then
    peer_options+=(-DGATL_INCLUDE_DIR="$peers/gatl/cpp/include")
  fi
  if wanted TbGAL && [ -d "$peers/tbgal/cpp/include" ]; then
    peer_options+=(-DTbGAL_INCLUDE_DIR="$peers/tbgal/cpp/include")
  fi
  if wanted Versor && [ -d "$peers/versor/include" ]; then
    build_versor > "$work/versor.log" 2>&1 &&
      peer_options+=(-DVersor_INCLUDE_DIR="$peers/versor/include" -DVersor_LIBRARY="$work/versor-build/libvsr.a") ||
      echo "Versor did not build: $work/versor.log" >&2
  fi
  if wanted Garamon && [ -d "$peers/garamon/src" ]; then
    build_garamon || echo "Garamon did not build: $work/garamon*.log" >&2
  fi
}

# Versor's libvsr with the flags of its CMakeLists.txt (which needs its git
# submodules for its tests; the library needs nothing).
build_versor() {
  local b=$work/versor-build f
  mkdir -p "$b"
  for f in "$peers"/versor/src/space/*.cpp; do
    c++ -std=c++11 -O3 -DNDEBUG -DVSR_PRECISION_DOUBLE -ftemplate-depth-1200 -Wno-switch \
      -Wno-deprecated-declarations -I"$peers/versor/include" -c "$f" -o "$b/$(basename "$f" .cpp).o"
  done
  rm -f "$b/libvsr.a"
  ar rcs "$b/libvsr.a" "$b"/*.o
}

# Garamon generates a library per algebra from the suite's .conf files. The
# suite's Garamon solution looks for every model's library, enabled or not:
# those outside the subset are given one that was built (never linked).
build_garamon() {
  # the generator reads ../data/ and writes output/, relative to where it runs
  local g=$work/garamon a lib built=
  mkdir -p "$g/build/output"
  ln -sfn "$peers/garamon/data" "$g/data"
  cmake -S "$peers/garamon" -B "$g/build" -DCMAKE_BUILD_TYPE=Release > "$work/garamon.log" 2>&1
  cmake --build "$g/build" -j "$jobs" >> "$work/garamon.log" 2>&1
  for a in "${algebras[@]}"; do
    (cd "$g/build" && ./garamon_generator "$gabm/source/Garamon/algebras/$a.conf") >> "$work/garamon.log" 2>&1
    cmake -S "$g/build/output/garamon_$a" -B "$g/build/output/garamon_$a/build" -DCMAKE_BUILD_TYPE=Release \
      > "$work/garamon-$a.log" 2>&1
    cmake --build "$g/build/output/garamon_$a/build" -j "$jobs" >> "$work/garamon-$a.log" 2>&1
    DESTDIR=$work/garamon-install cmake --install "$g/build/output/garamon_$a/build" >> "$work/garamon-$a.log" 2>&1
    lib=$(ls "$work"/garamon-install/usr/local/lib/lib$a.* | head -1)
    peer_options+=(-DGaramon_${a}_LIBRARY="$lib")
    built=$lib
  done
  for a in c2ga c3ga e2ga e3ga e4ga e5ga h2ga h3ga h4ga m2ga m3ga; do
    [[ " ${algebras[*]} " == *" $a "* ]] || peer_options+=(-DGaramon_${a}_LIBRARY="$built")
  done
  peer_options+=(-DGaramon_INCLUDE_DIR="$work/garamon-install/usr/local/include")
}

suite=$work/suite-build
configure_suite() {
  ln -sfn "$root/bench/ga-benchmark/Gaigen" "$gabm/source/Gaigen"
  ln -sfn "$root/bench/ga-benchmark/GaigenGeneric" "$gabm/source/GaigenGeneric"
  local options=() m s o
  for m in conformal euclidean minkowski homogeneous; do
    [[ " ${models[*]} " == *" $m "* ]] && s=ON || s=OFF
    options+=(-DGABenchmarkModel_${model_name[$m]}_ENABLED=$s)
  done
  for o in BinaryOperations UnaryOperations AlgorithmInverseKinematics; do
    [[ " ${operations[*]} " == *" $o "* ]] && s=ON || s=OFF
    options+=(-DGABenchmarkOperation_${o}_ENABLED=$s)
  done
  for s in "$gabm"/source/*/; do
    s=$(basename "$s")
    wanted "$s" && options+=(-D${s}_ENABLED=ON) || options+=(-D${s}_ENABLED=OFF)
  done
  cmake -S "$gabm" -B "$suite" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" \
    "${options[@]}" "${peer_options[@]}" > "$work/suite-configure.log"
  grep -A12 'Detected geometric' "$work/suite-configure.log" >&2
}

# The programs of the subset: PREFIX_OPERATION_MODEL_DD_..._SOLUTION, with
# PREFIX GABenchmark (the suite's) or GaigenCheck (check/Check.cpp).
subset_targets() {  # subset_targets PREFIX SOLUTION...
  local prefix=$1 m names=() pattern
  shift
  for m in "${models[@]}"; do names+=("${model_name[$m]}"); done
  pattern="^${prefix}_($(IFS='|'; echo "${operations[*]}"))_($(IFS='|'; echo "${names[*]}"))"
  pattern+="_D($(IFS='|'; echo "${dims[*]}"))(_[A-Z0-9]+)*_($(IFS='|'; echo "$*")):"
  ninja -C "$suite" -t targets all | grep -E "$pattern" | cut -d: -f1 | sort -u || true
}
targets=()
select_targets() {
  mapfile -t targets < <(subset_targets GABenchmark "${solutions[@]}")
  [ ${#targets[@]} -gt 0 ] || { echo "no program in the subset" >&2; exit 1; }
  echo "${#targets[@]} programs" >&2
}

build_suite() {
  # -k 0: a peer's compile error leaves that program out, not the rest.
  # CCACHE_DISABLE: the report's compile times are compiles, never cache hits
  # (the check's programs below may come from a compiler cache).
  CCACHE_DISABLE=1 ninja -C "$suite" -j "$jobs" -k 0 "${targets[@]}" > "$work/suite-build.log" 2>&1 ||
    echo "some programs did not build: $work/suite-build.log" >&2
}

# Every solution of a case one after the other, case after case, so that a
# change of the machine's load touches all solutions of a case alike.
run_suite() {
  local t exe
  echo "$subset" >> "$work/benchmark-subset.txt"
  for t in "${targets[@]}"; do
    exe=$suite/$t
    [ -x "$exe" ] || continue
    taskset -c "$cpu" "$exe" --benchmark_out="$work/results/$t.json" --benchmark_out_format=json \
      > /dev/null 2>> "$work/suite-run.log" || echo "$t failed" >&2
  done
}

# Gaigen's results and GATL's on the suite's inputs, for report.py to compare.
check_results() {
  local checks t
  mapfile -t checks < <(subset_targets GaigenCheck Gaigen GATL)
  [ ${#checks[@]} -gt 0 ] || { echo "no check programs (GATL not found?)" >&2; return; }
  ninja -C "$suite" -j "$jobs" -k 0 "${checks[@]}" > "$work/check-build.log" 2>&1 ||
    echo "some checks did not build: $work/check-build.log" >&2
  mkdir -p "$work/check"
  echo "${subset/solutions*; operations/operations}" >> "$work/check-subset.txt"
  for t in "${checks[@]}"; do
    if [ -x "$suite/$t" ]; then "$suite/$t" > "$work/check/$t.txt"; fi
  done
}

# One function, read whole before it runs (an edit of this file during a run
# cannot change the run).
run_all() {
  t_start=$(date +%s)
  step install install_gaigen
  step peers build_peers
  step configure configure_suite
  if [ $benchmark = yes ]; then
    select_targets
    step build build_suite
    step run run_suite
  fi
  [ $check = no ] || step check check_results
  python3 "$root/bench/ga-benchmark/report.py" --work "$work" --gabm "$gabm" --peers "$peers" --out "$out"
}
run_all; exit $?
