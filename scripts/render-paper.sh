#!/usr/bin/env bash
# Renders scenes/paper.scene with the 3D LA model to build/renders/paper-3dla.png
# and prints the statistics (also written to build/renders/paper-3dla.json).
# Usage: scripts/render-paper.sh [extra raytrace options, e.g. --threads 1 --prepass]
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p build/renders
build/bin/raytrace --scene scenes/paper.scene --model 3dla \
  --out build/renders/paper-3dla.png --stats-json build/renders/paper-3dla.json "$@"
echo "wrote build/renders/paper-3dla.png"
