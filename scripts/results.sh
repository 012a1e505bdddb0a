#!/usr/bin/env bash
# Regenerates docs/results/ on this machine from a Release build: the Figure 4
# table and its instruction counts, the microbenchmarks, the Embree comparison
# and the cost curve, the generator's scale, the profile-guided loop from the
# thin specs (scripts/pgo.sh), error against run time and numerical stability;
# then docs/results/README.md, which holds them all with the commands that made
# them. Each step's commit, start, load and minutes go to
# docs/results/measured.tsv, which the README quotes under each section.
# All steps take about 35-50 minutes on 2 cores after the build (the
# instruction counts are about 3 of them).
#   scripts/results.sh [--runs N] [--only STEP[,STEP...]]
#     --runs N   Figure 4's and pgo.sh's rounds (default 5)
#     --only     run only these steps; the README is rebuilt from every step's
#                files in docs/results, old and new
set -euo pipefail
cd "$(dirname "$0")/.."
steps=(figure4 instructions micro embree scaling gaigen-scale pgo accuracy stability)
usage="usage: scripts/results.sh [--runs N] [--only STEP[,STEP...]], steps: ${steps[*]}"
runs=5
only=("${steps[@]}")
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) [ $# -ge 2 ] || { echo "results.sh: --runs needs a number" >&2; exit 2; }; runs="$2"; shift 2 ;;
    --only)
      [ $# -ge 2 ] || { echo "results.sh: --only needs a step ($usage)" >&2; exit 2; }
      IFS=, read -ra only <<<"$2"
      for s in "${only[@]}"; do
        [[ " ${steps[*]} " == *" $s "* ]] || { echo "results.sh: unknown step '$s' ($usage)" >&2; exit 2; }
      done
      shift 2 ;;
    *) echo "results.sh: unknown option '$1' ($usage)" >&2; exit 2 ;;
  esac
done
[[ $runs =~ ^[1-9][0-9]*$ ]] || { echo "results.sh: --runs needs a positive whole number, not '$runs'" >&2; exit 2; }
bin=build/bin
for exe in gaigen figure4 bench_models bench_products record_rays embree_compare scaling accuracy stability; do
  [ -x "$bin/$exe" ] || { echo "results.sh: $bin/$exe is missing; run ./build.sh first" >&2; exit 1; }
done
out=docs/results
work=build/results
mkdir -p "$out" "$work"
measured=$out/measured.tsv
commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
git diff --quiet HEAD -- . ":!$out" 2>/dev/null || commit+="-dirty"

step_figure4() {
  "$bin/figure4" --runs "$runs" --markdown "$out/figure4.md" --json "$out/figure4.json" --plot "$out/figure4.png" >/dev/null
}

# Instruction counts: the same render phases under callgrind, which the
# machine's load does not move, beside Figure 4's time ratios (figure4.json).
step_instructions() {
  scripts/instruction_counts.py --figure4 "$out/figure4.json" --markdown "$out/instructions.md" \
    --json "$out/instructions.json"
}

step_micro() {
  local b
  for b in bench_models bench_products; do
    "$bin/$b" --benchmark_format=json --benchmark_repetitions=5 --benchmark_min_time=0.05 \
      --benchmark_report_aggregates_only=true >"$work/$b.json"
    bench/bench_table.py "$work/$b.json" >"$out/$b.md"
  done
}

step_embree() {
  "$bin/record_rays" --scene scenes/paper.scene --out "$work/paper.rays" >"$work/record.txt"
  "$bin/embree_compare" --rays "$work/paper.rays" --scene scenes/paper.scene --passes 3 --by-kind \
    --markdown "$out/embree.md" >/dev/null
}

step_scaling() { "$bin/scaling" --markdown "$out/scaling.md" --plot "$out/scaling.png" >/dev/null; }

step_gaigen_scale() {
  bench/gaigen_scale/gaigen_scale.py --gaigen "$bin/gaigen" --append bench/gaigen_scale/before.md \
    --markdown "$out/gaigen-scale.md" --work "$work/gaigen_scale" 2>/dev/null
}

step_pgo() { scripts/pgo.sh --from-thin --runs "$runs" --markdown "$out/pgo.md" >/dev/null; }

step_accuracy() {
  "$bin/accuracy" --scene scenes/paper.scene --markdown "$out/accuracy.md" --plot "$out/accuracy.png" >/dev/null
}

# Stability: the break-points with World's local frame, beside (1) those of
# the commit before it (stability-before.json: the same tool built on commit
# b2b6caf, where each model computed in the scene's own coordinates) and (2)
# this build's --world-frame sweeps (each model in the scene's own
# coordinates, every model of the registry: where each model's own digits
# end, which the local frame hides).
step_stability() {
  "$bin/stability" --world-frame --no-cases --scene scenes/paper.scene --scene scenes/meshes.scene \
    --json "$out/stability-world.json" --quiet >/dev/null
  "$bin/stability" --scene scenes/paper.scene --scene scenes/meshes.scene --before "$out/stability-before.json" \
    --before-label "commit b2b6caf, before the local frame (each model in the scene's own coordinates)" \
    --before "$out/stability-world.json" \
    --before-label "this build with --world-frame (each model in the scene's own coordinates)" \
    --json "$out/stability.json" --markdown "$out/stability.md" --plot "$out/stability.png" >/dev/null
}

# measured.tsv: a line a step (its commit, start, 1-minute load at its start,
# minutes), replaced when the step runs again.
[ -f "$measured" ] || printf 'step\tcommit\tstart (UTC)\tload\tminutes\n' >"$measured"
for s in "${steps[@]}"; do
  [[ " ${only[*]} " == *" $s "* ]] || continue
  echo "== $s" >&2
  load=$(cut -d' ' -f1 /proc/loadavg)
  t0=$(date +%s)
  "step_${s//-/_}"
  awk -F'\t' -v OFS='\t' -v order="${steps[*]}" -v s="$s" -v c="$commit" -v l="$load" \
    -v d="$(date -u -d "@$t0" '+%Y-%m-%d %H:%M')" -v m="$(( $(date +%s) - t0 ))" '
    NR == 1 { print; next }
    { line[$1] = $0 }
    END {
      line[s] = sprintf("%s\t%s\t%s\t%s\t%.1f", s, c, d, l, m / 60)
      n = split(order, names, " ")
      for (i = 1; i <= n; i++) if (names[i] in line) print line[names[i]]
    }' "$measured" >"$measured.new"
  mv "$measured.new" "$measured"
done

# The README, from docs/results alone: every step's files must be there.
for f in figure4.md instructions.md bench_models.md bench_products.md accuracy.md stability.md embree.md \
  scaling.md gaigen-scale.md pgo.md; do
  [ -f "$out/$f" ] || { echo "results.sh: $out/$f is missing; run scripts/results.sh without --only" >&2; exit 1; }
done
measured_line() {  # measured_line STEP: where and when the step's figures were made
  awk -F'\t' -v s="$1" '$1 == s { printf "Measured at commit %s, %s UTC (load %s at the start, %s min).\n", $2, $3, $4, $5; f = 1 }
    END { if (!f) print "Not measured by this script." }' "$measured"
}
cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -1)
{
  echo "# Results"
  echo
  echo "Measured on $cpu, $(nproc) cores (shared, noisy: ratios within one run, alternating"
  echo "configurations, medians), Release builds. Regenerate everything with \`scripts/results.sh\`"
  echo "(about 35-50 minutes after the build), or some steps with \`scripts/results.sh --only STEP,...\`;"
  echo "each section says when and at which commit it was measured ([measured.tsv](measured.tsv))."
  echo
  echo "## The paper's Figure 4"
  echo
  measured_line figure4
  echo
  echo "\`build/bin/figure4 --runs N --plot docs/results/figure4.png\` (N rounds, the table's first line says how many;"
  echo "[figure4.md](figure4.md), JSON: [figure4.json](figure4.json)):"
  echo "each render phase repeated to at least 1 s of the rendering thread's CPU time, the time per render;"
  echo "the spread is max/min over the rounds. The scene column is the bytes of the scene in each model's"
  echo "representation (its triangles, normals, bounding spheres, lights and BSP trees, from the sizes of the"
  echo "model's types), the one that grows with the representation, as the paper's memory column did."
  echo
  cat "$out/figure4.md"
  echo
  echo "![Figure 4: ratios to 3dla beside the paper's](figure4.png)"
  echo
  echo "## Instruction counts of the render phase"
  echo
  measured_line instructions
  echo
  echo "[instructions.md](instructions.md), made by \`scripts/instruction_counts.py --markdown docs/results/instructions.md\`"
  echo "(JSON: [instructions.json](instructions.json)): the instructions each configuration's render phase executes,"
  echo "counted by callgrind, beside figure4's time ratios, and where they go."
  echo
  sed '/^### The model functions/,$d' "$out/instructions.md"
  echo
  echo "## Microbenchmarks: the paper's computations, ns per operation"
  echo
  measured_line micro
  echo
  echo "\`build/bin/bench_models --benchmark_format=json --benchmark_repetitions=5 > bench_models.json && bench/bench_table.py bench_models.json\`"
  echo "(medians of 5 repetitions, seeded inputs; columns are the configurations' executables)"
  echo
  cat "$out/bench_models.md"
  echo
  echo "The central c3ga products, generic against specialized, ns per operation:"
  echo "\`build/bin/bench_products --benchmark_format=json --benchmark_repetitions=5 > bench_products.json && bench/bench_table.py bench_products.json\`"
  echo
  cat "$out/bench_products.md"
  echo
  echo "## Error against run time"
  echo
  measured_line accuracy
  echo
  echo "[accuracy.md](accuracy.md), made by \`build/bin/accuracy --scene scenes/paper.scene --markdown docs/results/accuracy.md --plot docs/results/accuracy.png\`:"
  echo
  sed '1{/^# /d}' "$out/accuracy.md"
  echo
  echo "## Numerical stability"
  echo
  measured_line stability
  echo
  echo "[stability.md](stability.md), made by \`build/bin/stability\` (its command is in its header): where each"
  echo "configuration breaks when the scene is moved or scaled: in the local frame, (1) before it, (2) in each"
  echo "model's own coordinates (--world-frame); and the stiff cases."
  echo
  sed -n '/^## Break-points: scenes.paper.scene/,/^!\[/p' "$out/stability.md" | sed '1d;$d'
  echo
  echo "## The outside reference: Embree 3"
  echo
  measured_line embree
  echo
  echo "[embree.md](embree.md), made by \`build/bin/record_rays --scene scenes/paper.scene --out paper.rays\` and"
  echo "\`build/bin/embree_compare --rays paper.rays --scene scenes/paper.scene --passes 3 --by-kind --markdown docs/results/embree.md\`."
  echo
  sed -n '/^| configuration | model Mrays/,/^$/p' "$out/embree.md"
  grep '^Target' "$out/embree.md" || true
  echo
  echo "## The cost curve: triangles, pixels, threads"
  echo
  measured_line scaling
  echo
  echo "[scaling.md](scaling.md), made by \`build/bin/scaling --markdown docs/results/scaling.md --plot docs/results/scaling.png\`:"
  echo
  sed -n '/^## Triangles/,/^## Pixels/p' "$out/scaling.md" | sed '1d;$d'
  echo
  echo "![cost curve](scaling.png)"
  echo
  echo "## Generator scale"
  echo
  measured_line gaigen-scale
  echo
  echo "[gaigen-scale.md](gaigen-scale.md), made by \`bench/gaigen_scale/gaigen_scale.py --append bench/gaigen_scale/before.md --markdown docs/results/gaigen-scale.md\`:"
  echo
  sed -n '/^| n |/,/^$/p' "$out/gaigen-scale.md"
  echo
  echo "## Profile-guided regeneration"
  echo
  measured_line pgo
  echo
  echo "[pgo.md](pgo.md), made by \`scripts/pgo.sh --from-thin --runs N --markdown docs/results/pgo.md\`: from specs"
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
  echo "- [ga-benchmark.md](ga-benchmark.md), made by \`scripts/ga-benchmark.sh GABM_DIR PEERS_DIR\` (about 35-70 minutes on"
  echo "  2 cores): gaigen in the field's shared suite beside GATL, Versor and Garamon, and checked against GATL."
  echo "- [klein.md](klein.md), made by \`scripts/klein.sh KLEIN_DIR\` (about 13 minutes): our 3D PGA in float against"
  echo "  klein's hand-written SSE, in one process, each result checked against klein's first."
} >"$out/README.md"
echo "wrote $out/README.md" >&2
