#!/usr/bin/env bash
# Renders scenes/paper.scene with every model and implementation of the
# registry (double) to build/renders/paper-<model>[-<impl>].png, and prints each
# image's difference against the baseline's (3D LA).
# Usage: scripts/render-all.sh [extra raytrace options]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/registry.sh
mkdir -p build/renders
baseline=$(baseline_model)
render() {  # model impl
  local name="paper-$1${2:+-$2}"
  build/bin/raytrace --scene scenes/paper.scene --model "$1" ${2:+--impl "$2"} --quiet \
    --out "build/renders/$name.png" --stats-json "build/renders/$name.json" "${@:3}" >/dev/null
  printf '%-28s %s s render\n' "$name" "$(sed -n 's/.*"seconds_render": \([0-9.]*\).*/\1/p' "build/renders/$name.json")"
}
# Each model's double configurations, the baseline first: "model impl" ("none": no implementations).
configs=() && while read -r name model impl precision; do
  [ "$model" = "$baseline" ] || configs+=("$model ${impl/none/}")
done < <(registry_configs | awk '$4 == "double"')
render "$baseline" "" "$@"
for c in "${configs[@]}"; do
  read -r model impl <<<"$c"
  render "$model" "${impl:-}" "$@"
done
echo
echo "Image differences against $baseline (the goal: < 0.05% of pixels over 2/255, mean < 0.1/255):"
for c in "${configs[@]}"; do
  read -r model impl <<<"$c"
  name="paper-$model${impl:+-$impl}"
  printf '%-28s ' "$name"
  build/bin/imgdiff "build/renders/paper-$baseline.png" "build/renders/$name.png" | awk '
    /^pixels_over_2_of_255/ { over = $2 " " $3 }
    /^mean_abs_diff/ { mean = $2 }
    /^max_abs_diff/ { max = $2 }
    /^nan_or_black_where_reference_is_not/ { bad = $2 }
    END { printf "over 2/255: %s  mean: %s/255  max: %s/255  NaN or black: %s\n", over, mean, max, bad }'
done
