#!/usr/bin/env bash
# Formats the tree's C++ with clang-format-14 (.clang-format), or with
# --check lists each file that differs and exits 1 (CI, .ci/run).
#   scripts/format.sh [--check]
set -euo pipefail
cd "$(dirname "$0")/.."
check=0
case "${1:-}" in
  --check) check=1 ;;
  "") ;;
  *) echo "usage: scripts/format.sh [--check]" >&2; exit 2 ;;
esac
command -v clang-format-14 >/dev/null || { echo "scripts/format.sh: clang-format-14 not found (Debian package clang-format-14)" >&2; exit 1; }
mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h')
if [ $check = 0 ]; then
  clang-format-14 -i "${files[@]}"
  exit 0
fi
bad=0
for f in "${files[@]}"; do
  if ! clang-format-14 --dry-run -Werror "$f" > /dev/null 2>&1; then
    echo "$f: not formatted (run scripts/format.sh)"
    bad=1
  fi
done
[ $bad = 0 ] && echo "scripts/format.sh: ${#files[@]} files formatted"
exit $bad
