#!/usr/bin/env bash
# Regenerates docs/results/ on this machine from a Release build: the Figure 4
# table and its instruction counts, the microbenchmarks, error against run time, and the Embree
# comparison, the profile-guided loop from the thin specs (scripts/pgo.sh); then
# docs/results/README.md, which holds them all with the commands that made them.
# Takes about 25-35 minutes on 2 cores after the build (24.8 min with --runs 3 on 2026-12-24,
# before the --world-frame sweeps, which took 10 min more on a loaded machine; the instruction
# counts are about 3 of them).
#   scripts/results.sh [--runs N]     (Figure 4 rounds, default 5)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=5
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) [ $# -ge 2 ] || { echo "results.sh: --runs needs a number" >&2; exit 2; }; runs="$2"; shift 2 ;;
    *) echo "results.sh: unknown option '$1' (usage: scripts/results.sh [--runs N])" >&2; exit 2 ;;
  esac
done
bin=build/bin
for exe in gaigen figure4 bench_models bench_products record_rays embree_compare scaling accuracy stability; do
  [ -x "$bin/$exe" ] || { echo "results.sh: $bin/$exe is missing; run ./build.sh first" >&2; exit 1; }
done
out=docs/results
work=build/results
mkdir -p "$out" "$work"

echo "== Figure 4 ($runs rounds)" >&2
"$bin/figure4" --runs "$runs" --markdown "$work/figure4.md" --json "$out/figure4.json" --plot "$out/figure4.png" >/dev/null

# Instruction counts: the same render phases under callgrind, which the
# machine's load does not move (after Figure 4, whose time ratios they sit beside).
echo "== instruction counts (callgrind)" >&2
scripts/instruction_counts.py --figure4 "$out/figure4.json" --markdown "$out/instructions.md" \
  --json "$out/instructions.json"

echo "== microbenchmarks" >&2
"$bin/bench_models" --benchmark_format=json --benchmark_repetitions=5 --benchmark_min_time=0.05 \
  --benchmark_report_aggregates_only=true >"$work/ops.json"
bench/bench_table.py "$work/ops.json" >"$work/ops.md"
"$bin/bench_products" --benchmark_format=json --benchmark_repetitions=5 --benchmark_min_time=0.05 \
  --benchmark_report_aggregates_only=true >"$work/products.json"
bench/bench_table.py "$work/products.json" >"$work/products.md"

echo "== Embree" >&2
"$bin/record_rays" --scene scenes/paper.scene --out "$work/paper.rays" >"$work/record.txt"
"$bin/embree_compare" --rays "$work/paper.rays" --scene scenes/paper.scene --passes 3 --by-kind \
  --markdown "$out/embree.md" >/dev/null

echo "== cost curve (triangles, pixels, threads)" >&2
"$bin/scaling" --markdown "$out/scaling.md" --plot "$out/scaling.png" >/dev/null

echo "== generator scale" >&2
bench/gaigen_scale/gaigen_scale.py --gaigen "$bin/gaigen" --append bench/gaigen_scale/before.md --markdown "$out/gaigen-scale.md" --work "$work/gaigen_scale" 2>/dev/null

echo "== profile-guided regeneration from the thin specs" >&2
scripts/pgo.sh --from-thin --runs "$runs" --markdown "$out/pgo.md" >/dev/null

echo "== accuracy" >&2
"$bin/accuracy" --scene scenes/paper.scene --markdown "$out/accuracy.md" --plot "$out/accuracy.png" >/dev/null

# Stability: the break-points with World's local frame, beside (1) those of
# the commit before it (stability-before.json: the same tool built on commit
# b2b6caf, where each model computed in the scene's own coordinates) and (2)
# this build's --world-frame sweeps (each model in the scene's own
# coordinates, every model of the registry: where each model's own digits
# end, which the local frame hides).
echo "== stability" >&2
"$bin/stability" --world-frame --no-cases --scene scenes/paper.scene --scene scenes/meshes.scene \
  --json "$out/stability-world.json" --quiet >/dev/null
"$bin/stability" --scene scenes/paper.scene --scene scenes/meshes.scene --before "$out/stability-before.json" \
  --before-label "commit b2b6caf, before the local frame (each model in the scene's own coordinates)" \
  --before "$out/stability-world.json" \
  --before-label "this build with --world-frame (each model in the scene's own coordinates)" \
  --json "$out/stability.json" --markdown "$out/stability.md" --plot "$out/stability.png" >/dev/null

cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
{
  echo "# Results"
  echo
  echo "Measured on $(date -u +%Y-%m-%d), $cpu, $(nproc) cores (shared, noisy: ratios within one"
  echo "run, alternating configurations, medians), commit $commit, Release build."
  echo "Regenerate everything with \`scripts/results.sh\` (about 25-35 minutes after the build)."
  echo
  echo "## The paper's Figure 4"
  echo
  echo "\`build/bin/figure4 --runs $runs --plot docs/results/figure4.png\` (JSON: [figure4.json](figure4.json)):"
  echo "each render phase repeated to at least 1 s of the rendering thread's CPU time, the time per render;"
  echo "the spread is max/min over the rounds. The scene column is the bytes of the scene in each model's"
  echo "representation (its triangles, normals, bounding spheres, lights and BSP trees, from the sizes of the"
  echo "model's types), the one that grows with the representation, as the paper's memory column did."
  echo
  cat "$work/figure4.md"
  echo
  echo "![Figure 4: ratios to 3dla beside the paper's](figure4.png)"
  echo
  echo "## Instruction counts of the render phase"
  echo
  echo "[instructions.md](instructions.md), made by \`scripts/instruction_counts.py --markdown docs/results/instructions.md\`"
  echo "(JSON: [instructions.json](instructions.json)): the instructions each configuration's render phase executes,"
  echo "counted by callgrind, beside figure4's time ratios, and where they go."
  echo
  sed '/^### The model functions/,$d' "$out/instructions.md"
  echo
  echo "## Microbenchmarks: the paper's computations, ns per operation"
  echo
  echo "\`build/bin/bench_models --benchmark_format=json --benchmark_repetitions=5 > ops.json && bench/bench_table.py ops.json\`"
  echo "(medians of 5 repetitions, seeded inputs; columns are the configurations' executables)"
  echo
  cat "$work/ops.md"
  echo
  echo "The central c3ga products, generic against specialized, ns per operation:"
  echo "\`build/bin/bench_products --benchmark_format=json --benchmark_repetitions=5 > products.json && bench/bench_table.py products.json\`"
  echo
  cat "$work/products.md"
  echo
  echo "## Error against run time"
  echo
  echo "[accuracy.md](accuracy.md), made by \`build/bin/accuracy --scene scenes/paper.scene --markdown docs/results/accuracy.md --plot docs/results/accuracy.png\`:"
  echo
  sed '1{/^# /d}' "$out/accuracy.md"
  echo
  echo "## Numerical stability"
  echo
  echo "[stability.md](stability.md), made by \`build/bin/stability\` (its command is in its header): where each"
  echo "configuration breaks when the scene is moved or scaled: in the local frame, (1) before it, (2) in each"
  echo "model's own coordinates (--world-frame); and the stiff cases."
  echo
  sed -n '/^## Break-points: scenes.paper.scene/,/^!\[/p' "$out/stability.md" | sed '1d;$d'
  echo
  echo "## The outside reference: Embree 3"
  echo
  echo "[embree.md](embree.md), made by \`build/bin/record_rays --scene scenes/paper.scene --out paper.rays\` and"
  echo "\`build/bin/embree_compare --rays paper.rays --scene scenes/paper.scene --passes 3 --by-kind --markdown docs/results/embree.md\`."
  echo
  sed -n '/^| configuration | model Mrays/,/^$/p' "$out/embree.md"
  grep '^Target' "$out/embree.md" || true
  echo
  echo "## The cost curve: triangles, pixels, threads"
  echo
  echo "[scaling.md](scaling.md), made by \`build/bin/scaling --markdown docs/results/scaling.md --plot docs/results/scaling.png\`:"
  echo
  sed -n '/^## Triangles/,/^## Pixels/p' "$out/scaling.md" | sed '1d;$d'
  echo
  echo "![cost curve](scaling.png)"
  echo
  echo "## Generator scale"
  echo
  echo "[gaigen-scale.md](gaigen-scale.md), made by \`bench/gaigen_scale/gaigen_scale.py --append bench/gaigen_scale/before.md --markdown docs/results/gaigen-scale.md\`:"
  echo
  sed -n '/^| n |/,/^$/p' "$out/gaigen-scale.md"
  echo
  echo "## Profile-guided regeneration"
  echo
  echo "[pgo.md](pgo.md), made by \`scripts/pgo.sh --from-thin --runs $runs --markdown docs/results/pgo.md\`: from specs"
  echo "with no functions, the loop of the paper's section 5.2 until no fallback is left."
  echo
  sed -n '/^| model | build |/,/^$/p' "$out/pgo.md"
  echo
  echo "## Per-scene builds"
  echo
  echo "[per-scene.md](per-scene.md), made by \`scripts/scene-sizes.sh scenes/paper.scene scenes/spheres.scene scenes/meshes.scene\`"
  echo "(about 20 minutes; not rerun here): each scene's build against the full build."
  echo
  echo "## Against the peers (not rerun here: they need the peers checked out beside the tree)"
  echo
  echo "- [ga-benchmark.md](ga-benchmark.md), made by \`scripts/ga-benchmark.sh GABM_DIR PEERS_DIR\` (about 70 minutes on"
  echo "  2 cores): gaigen in the field's shared suite beside GATL, Versor and Garamon, and checked against GATL."
  echo "- [klein.md](klein.md), made by \`scripts/klein.sh KLEIN_DIR\` (about 13 minutes): our 3D PGA in float against"
  echo "  klein's hand-written SSE, in one process, each result checked against klein's first."
} >"$out/README.md"
echo "wrote $out/README.md" >&2
