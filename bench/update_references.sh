#!/bin/sh
# make references: reruns every recipe of reference/ and stores its outputs there
# (tests/pipeline/reference.sh store). A reference whose numbers did not change is left as it
# is, so that the tree stays clean; one that changed gets a new PROVENANCE (commit, date).
# Run it only after a change that is meant to change results, and say why in the commit.
# The tolerances are remade separately: bench/reference_spread.sh, bench/reference_tolerances.sh.
set -eu
B=$1
ROOT=$(cd "$(dirname "$0")/.." && pwd)
for d in "$ROOT"/reference/*/; do
  [ -f "$d/recipe" ] || continue
  OMP_NUM_THREADS=1 "$ROOT/tests/pipeline/reference.sh" store "$B" "$ROOT" "$(basename "$d")"
done
