#!/usr/bin/env bash
# The main job: the generated algebras' summaries, then the paper scene
# rendered by every model, with the image differences against 3dla, and the
# Figure 4 table (bench/figure4.cpp) in 3 rounds.
set -euo pipefail
cd "$(dirname "$0")/.."
echo "==== gaigen: the three algebras (generated into build/generated/ at build time) ===="
for a in e3ga h3ga c3ga; do
  build/bin/gaigen "algebras/$a.gaspec" --summary
done
echo "==== the paper scene, 3dla ===="
scripts/render-paper.sh
echo "==== the paper scene, every model ===="
scripts/render-all.sh
echo "==== the paper's Figure 4 on this machine (3 alternating rounds, 1 thread) ===="
build/bin/figure4 --runs 3 --markdown build/renders/figure4.md --json build/renders/figure4.json
