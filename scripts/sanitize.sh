#!/usr/bin/env bash
# The sanitizer build: the tests, and a small render of every configuration,
# under AddressSanitizer and UndefinedBehaviorSanitizer with
# -fno-sanitize-recover=all (clang 14, -O1, in build-sanitize/).
#   scripts/sanitize.sh
# Any sanitizer report aborts the program that made it (abort_on_error), which
# fails its test or render, and the script exits 1. CI runs it after ./test.sh
# (.ci/run). A fresh build-sanitize/ takes about 14 minutes of CPU (user+sys;
# the build two thirds of it), so about 7.5 minutes on 2 idle cores; an
# existing one rebuilds only what changed.
#
# Targets: only what the tests run (TARGETS below), never bench_products,
# bench_models or figure4. For time, these compile at -O0: the generated
# algebras' sources and gaigen_tests (GAIGEN_TESTS_COMPILE_OPTIONS and
# GAIGEN_ALGEBRAS_COMPILE_OPTIONS; their straight-line code takes three to
# fifteen times as long at -O1, c3ga.cpp 64 s against 4 s), and each
# configuration's instantiation and the model tests (RT_MODELS_COMPILE_OPTIONS;
# 740 of the build's 1190 CPU seconds at -O1, one model's render test 89 s against
# 10 s). All of them run in seconds either way; the rest stays at -O1. Left out:
#  - the 8D algebras rand8 and cl44 (GAIGEN_TESTS_8D=OFF): 18 MB of generated
#    code, minutes to compile even at -O0, whose checks run the same generated
#    code paths (dense metrics, products in the orthogonal basis) as dense6
#    and cl33, which stay;
#  - accuracy_tests, stability_tests and embree_tests (bench/accuracy,
#    bench/stability, bench/embree): they
#    compile every configuration once more for a measuring tool, while the
#    renders below and the model tests already run every configuration;
#  - pgo_tests (tests/pgo): they compile models at test time, unsanitized,
#    against this tree's libraries, and check the generator, not memory;
#  - the viewer's tests (tests/viewer, every test named viewer_* or viewer.*): its
#    X tests wait on an Xvfb and on renders at -O1 under ASan (rtview and
#    gaigen-ui are not among the TARGETS); the renders below and the model tests already run every
#    configuration's code under the sanitizers (each configuration's viewer
#    engine is in its rtm_ library, which raytrace links, so it compiles here).
#  - ga_benchmark_tests (tests/ga-benchmark): ga-benchmark's operations on
#    eleven more generated algebras against the reference, a check of the
#    adapter's expressions, not of memory (gaigen_tests runs the same kinds
#    of generated code under the sanitizers);
#  - the raytrace_moved.* tests (tests/raytracer): images of every
#    configuration at the origin and far from it, a check of the numbers, not
#    of memory (the renders below run every configuration);
#  - the package.* tests (tests/package): they install gaigen and build the
#    consumer example with the system compiler, unsanitized; they check the
#    packaging, not memory (gaigen itself runs sanitized in gaigen_tests);
#  - the cli.* checks of figure4, accuracy, record_rays, embree_compare,
#    rtview, gaigen-ui and stability, which are not built here (the cli.*
#    checks of the programs built here run), and figure4.quick (tests/bench),
#    a benchmark's output, not memory;
# The renders: tests/raytracer/data/small.scene at its 64x48 with every
# configuration of the registry (scripts/registry.sh) through
# build-sanitize/bin/raytrace, each compared with the baseline's (3D LA) double
# by imgdiff under the model tests' bound (no NaN or black pixel where the
# baseline has colour, under 0.05% of pixels over 2/255, mean under 0.1/255).
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -eq 0 ] || { echo "usage: scripts/sanitize.sh" >&2; exit 2; }
dir=build-sanitize
mkdir -p "$dir"
log=$dir/build.log
flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all"
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_COMPILER=clang++-14 \
  -DCMAKE_CXX_FLAGS="$flags" -DGAIGEN_TESTS_8D=OFF -DGAIGEN_TESTS_COMPILE_OPTIONS=-O0 -DGAIGEN_ALGEBRAS_COMPILE_OPTIONS=-O0 -DRT_MODELS_COMPILE_OPTIONS=-O0 > "$log" 2>&1 || { cat "$log"; exit 1; }
source scripts/registry.sh
baseline=$(baseline_model)
# Every model's tests (tests/models/STEM/, target STEM_tests), and every
# configuration's executable (the raytrace_cli tests run some of them).
model_tests=() && while read -r name algebra is_baseline stem class; do
  [ "$is_baseline" = 1 ] || model_tests+=("${stem}_tests")
done < <(registry_models)
config_exes=() && while read -r name rest; do config_exes+=("rt-$name"); done < <(registry_configs)
TARGETS=(
  gaigen gaigen_tests gaigen_reference_selftest klein_ours_test
  raytrace "${config_exes[@]}" imgdiff rt_textures
  raytracer_tests raytracer_bad_inputs assets_tests image_compare_tests
  "${model_tests[@]}" float_round_trip
)
# The test executables not built: ctest lists each as NAME_NOT_BUILT. Any other
# NOT_BUILT test (a new test target missing from TARGETS) fails the run.
skipped="^((accuracy_tests|embree_tests|pgo_tests|stability_tests|ga_benchmark_tests)(_NOT_BUILT)?|viewer[._].*|package\..*|raytrace_moved\..*|cli\.(figure4|accuracy|record_rays|embree_compare|rtview|gaigen-ui|stability)\..*|figure4\..*)$"
start=$SECONDS
cmake --build "$dir" --parallel "$(nproc)" --target "${TARGETS[@]}" >> "$log" 2>&1 || { tail -50 "$log"; exit 1; }
echo "== build: $((SECONDS - start)) s (log: $log)"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:halt_on_error=1:check_initialization_order=1:strict_init_order=1
export UBSAN_OPTIONS=print_stacktrace=1:abort_on_error=1:halt_on_error=1
status=0
start=$SECONDS
ctest --test-dir "$dir" --output-on-failure --parallel "$(nproc)" -E "$skipped" > "$dir/ctest.log" 2>&1 || status=1
grep -E "tests passed|tests failed" "$dir/ctest.log" | sed 's/^/== ctest: /'
[ $status -eq 0 ] || sed -n '/The following tests FAILED/,$p' "$dir/ctest.log"
echo "== tests: $((SECONDS - start)) s (log: $dir/ctest.log)"

start=$SECONDS
renders=$dir/renders
rm -rf "$renders" && mkdir -p "$renders"
reference=$baseline-double
# The baseline double first: every other configuration is compared with it.
while read -r name model impl precision; do
  if ! "$dir/bin/raytrace" --scene tests/raytracer/data/small.scene --model "$model" \
       $([ "$impl" = none ] || echo --impl "$impl") --precision "$precision" \
       --out "$renders/$name.png" --quiet > "$renders/$name.log" 2>&1; then
    echo "== render $name: FAILED"; tail -40 "$renders/$name.log"; status=1; continue
  fi
  [ "$name" = "$reference" ] && continue
  if ! "$dir/bin/imgdiff" "$renders/$reference.png" "$renders/$name.png" > "$renders/$name.diff" 2>&1; then
    echo "== render $name: imgdiff FAILED"; cat "$renders/$name.diff"; status=1; continue
  fi
  awk -v name="$name" -v reference="$reference" '
    /^pixels / { n = $2 } /^nan_or_black_where_reference_is_not/ { bad = $2 }
    /^pixels_over_2_of_255/ { over = $2 } /^mean_abs_diff/ { mean = $2 }
    END {
      ok = n > 0 && bad == 0 && over < 0.0005 * n && mean < 0.1
      printf "== render %-24s against %s: %d of %d over 2/255, mean %s/255, NaN or black %d%s\n",
             name, reference, over, n, mean, bad, ok ? "" : "  FAILED"
      exit !ok
    }' "$renders/$name.diff" || status=1
done < <(registry_configs | awk -v r="$baseline-double" '$1 == r { print; next } { rest = rest $0 "\n" } END { printf "%s", rest }')
echo "== renders: $((SECONDS - start)) s (in $renders/)"
[ $status -eq 0 ] && echo "== sanitize: no finding" || echo "== sanitize: FAILED"
exit $status
