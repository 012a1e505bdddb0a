#!/usr/bin/env bash
# scripts/screenshots.sh [BUILD_DIR]: the screenshots of docs/viewer.md,
# docs/images/rtview.png, docs/images/rtview-float.png and
# docs/images/gaigen-ui.png, each taken of the
# program's own window with xwd in an Xvfb of its own
# (tests/viewer/with_xvfb.sh, tests/viewer/screenshot.sh) and converted by
# xwd2png, which refuses a blank image.
#  - rtview: scenes/paper.scene at 320x240, 3dla then the registry's last model
#    on a generated algebra (scripts/registry.sh), specialized double,
#    the compare view, and the ray path of pixel (160, 150);
#  - rtview-float: the same at 640x480 (fitted to the panes), then the
#    precision changed to float: the compare view with its own 3dla float
#    reference, and the pixel's rays at float;
#  - gaigen-ui: algebras/e3ga.gaspec after Generate (into a temporary folder).
# Needs ./deps.sh's xvfb and x11-apps, and the programs built:
#   cmake --build build --target rtview gaigen-ui xwd2png
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/registry.sh
build=${1:-build}
model=$(ga_models | tail -1)
for t in rtview gaigen-ui xwd2png; do
  [ -x "$build/bin/$t" ] || { echo "scripts/screenshots.sh: no $build/bin/$t; build it: cmake --build $build --target rtview gaigen-ui xwd2png" >&2; exit 1; }
done
mkdir -p docs/images
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
tests/viewer/with_xvfb.sh tests/viewer/screenshot.sh docs/images/rtview.png "$build/bin/xwd2png" \
  "$build/bin/rtview" scenes/paper.scene --model "$model" --size 320x240 --threads 2 --compare \
  --save-when-done "$tmp/render.png" --inspect 160,150
tests/viewer/with_xvfb.sh tests/viewer/screenshot.sh docs/images/rtview-float.png "$build/bin/xwd2png" \
  "$build/bin/rtview" scenes/paper.scene --model "$model" --size 640x480 --threads 2 --compare --then-precision float \
  --save-when-done "$tmp/render-float.png" --inspect 320,300
tests/viewer/with_xvfb.sh tests/viewer/screenshot.sh docs/images/gaigen-ui.png "$build/bin/xwd2png" \
  "$build/bin/gaigen-ui" algebras/e3ga.gaspec --out "$tmp/e3ga" --generate
echo "scripts/screenshots.sh: wrote docs/images/rtview.png, docs/images/rtview-float.png and docs/images/gaigen-ui.png"
