#!/usr/bin/env bash
# The generated code of every spec in the tree, for a byte-for-byte compare of
# two generators (a refactoring of gaigen must leave it unchanged):
#   scripts/gaigen-golden.sh [GAIGEN] OUT      (GAIGEN: build/bin/gaigen)
#   diff -r OUT-before OUT-after
# Each spec (algebras/, algebras/thin/, tests/gaigen/specs/, the consumer
# example's, tests/gaigen/bad/) is generated with the options the build uses:
# plain, --float float, --instrument; the model algebras also from a profile
# made here (fallbacks on declared types and on @ID results, every kind, a
# grade) with --profile, --only-used and --instrument --profile. Every case
# keeps its files, its --summary, its stderr and its exit status.
set -uo pipefail
cd "$(dirname "$0")/.."
gaigen=build/bin/gaigen
[ $# -eq 2 ] && { gaigen=$1; shift; }
[ $# -eq 1 ] || { echo "usage: scripts/gaigen-golden.sh [GAIGEN] OUT" >&2; exit 2; }
out=$1
gaigen=$(realpath "$gaigen")
rm -rf "$out" && mkdir -p "$out/profiles"

# run CASE SPEC OPTIONS...: the files, the summary, stderr and the status.
run() {
  local name=$1 spec=$2 && shift 2
  local dir=$out/$name && mkdir -p "$dir"
  "$gaigen" "$spec" --out "$dir/files" "$@" > "$dir/stdout" 2> "$dir/stderr"
  echo $? > "$dir/status"
  "$gaigen" "$spec" --summary "$@" > "$dir/summary" 2>> "$dir/stderr"
  echo $? >> "$dir/status"
}

# profile SPEC: a profile of SPEC's algebra (its hash, its first two types and
# first three functions) with fallbacks of every kind of call.
profile() {
  local spec=$1 file=$out/profiles/$(basename "$(dirname "$spec")")-$(basename "$spec" .gaspec).profile
  local algebra hash t1 t2
  algebra=$(awk '$1 == "algebra" { print $2; exit }' "$spec")
  hash=$("$gaigen" "$spec" --instrument --out "$out/profiles/tmp" > /dev/null &&
         sed -n 's/.*profile_spec_hash_ = "\(.*\)";/\1/p' "$out/profiles/tmp/$algebra.hpp")
  rm -rf "$out/profiles/tmp"
  read -r t1 t2 _ < <(awk '$1 == "type" { printf "%s ", $2 } END { print "" }' "$spec")
  {
    printf 'gaigen-profile 2\nalgebra %s\ngenerator 1.0.0\nspec-hash %s\n' "$algebra" "$hash"
    printf 'fallback 40 double @1 gp %s %s\n' "$t1" "$t2"
    printf 'fallback 30 double @2 grade @1 2\n'
    printf 'fallback 20 double @3 op %s @2\n' "$t1"
    printf 'fallback 20 double @4 apply_unit_versor @1 %s\n' "$t1"
    printf 'fallback 10 float @5 lc %s %s\n' "$t2" "$t1"
    printf 'fallback 10 double @6 inverse %s\n' "$t1"
    printf 'fallback 9 double @7 dual @3\n'
    printf 'fallback 8 double @8 exp @2\n'
    printf 'fallback 7 double @9 scale %s\n' "$t2"
    printf 'fallback 6 double @10 reverse @1\n'
    printf 'fallback 5 float @11 norm %s\n' "$t2"
    printf 'fallback 4 double @12 versor_inverse @1\n'
    awk '$1 == "function" { sub(/#.*/, ""); $1 = ""; sub(/^ /, ""); print; if (++n == 3) exit }' "$spec" |
      while read -r f; do printf 'called 100 double %s\n' "$f"; done
    printf 'end\n'
  } > "$file"
  echo "$file"
}

for spec in algebras/*.gaspec algebras/thin/*.gaspec; do
  name=$(basename "$(dirname "$spec")")-$(basename "$spec" .gaspec)
  run "$name" "$spec"
  run "$name-float" "$spec" --float float
  run "$name-instrument" "$spec" --instrument
  p=$(profile "$spec")
  run "$name-profile" "$spec" --profile "$p"
  run "$name-only-used" "$spec" --only-used "$p"
  run "$name-instrument-profile" "$spec" --instrument --profile "$p"
done
for spec in tests/gaigen/specs/*.gaspec examples/consumer/pga2.gaspec; do
  name=$(basename "$spec" .gaspec)
  run "$name" "$spec"
  run "$name-instrument" "$spec" --instrument
done
run pga2-float examples/consumer/pga2.gaspec --float float --float double
for spec in tests/gaigen/bad/*.gaspec; do run "bad-$(basename "$spec" .gaspec)" "$spec"; done
echo "$out: $(find "$out" -type f | wc -l) files"
