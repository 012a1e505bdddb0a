#!/usr/bin/env bash
# The main job: summaries of the generated algebras.
set -euo pipefail
cd "$(dirname "$0")/.."
for a in e3ga h3ga c3ga; do
  build/bin/gaigen "algebras/$a.gaspec" --summary
done
