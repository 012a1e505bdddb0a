#!/usr/bin/env bash
# The main job: the generated algebras' summaries, then the paper scene rendered.
set -euo pipefail
cd "$(dirname "$0")/.."
echo "==== gaigen: the three algebras (generated into build/generated/ at build time) ===="
for a in e3ga h3ga c3ga; do
  build/bin/gaigen "algebras/$a.gaspec" --summary
done
echo "==== the paper scene ===="
scripts/render-paper.sh
