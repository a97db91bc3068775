#!/bin/sh
# How far the stored references move when nothing but the arithmetic changes: every recipe of
# reference/ is rerun on 2 threads (the stored runs use 1) and, when a second build folder is
# given, with that build (e.g. one made with -march=x86-64-v3, whose fused multiply-adds round
# differently) and the largest difference of every column is listed against the stored file.
# The tolerance files of reference/ are set from these spreads (docs/references.md).
# usage: bench/reference_spread.sh BUILD [OTHER_BUILD] > reference/spread.txt
set -eu
B=$1; B2=${2:-}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
printf '0 0 0\n* 0 0\n' > "$W/zero"
for d in "$ROOT"/reference/*/; do
  n=$(basename "$d")
  [ -f "$d/recipe" ] || continue
  for variant in threads2 ${B2:+build2}; do
    case $variant in
      threads2) OMP_NUM_THREADS=2 REF_OUT="$W/$n-$variant" "$ROOT/tests/pipeline/reference.sh" run "$B" "$ROOT" "$n" ;;
      build2) OMP_NUM_THREADS=1 REF_OUT="$W/$n-$variant" "$ROOT/tests/pipeline/reference.sh" run "$B2" "$ROOT" "$n" ;;
    esac
    for f in STEP.DAT MOVE.MGF FORCE.DAT; do
      [ -f "$d/$f" ] || continue
      "$B/compare" "$d/$f" "$W/$n-$variant/$f" --tolerance "$W/zero" --report |
        awk -v n="$n" -v v="$variant" -v f="$f" '/^largest difference/ {print n, v, f, $3, $4}'
    done
  done
done
