#!/bin/sh
# Runs one scene of data/ through discretize, fc and dlsph in a fresh folder and checks the
# outputs exist and hold no NaN, and that FORCE.DAT is written exactly when the scene has
# gauges. The diffs against stored outputs are the reference.* tests (reference.sh). A scene
# with a test-steps file runs that many steps only.
# usage: run_scene.sh BUILD_DIR SOURCE_DIR SCENE
set -eu
B=$1; S=$2; SCENE=$3
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-$SCENE.XXXXXX")
trap 'rm -rf "$W"' EXIT
"$B/discretize" "$S/data/$SCENE/scene.txt" -o "$W"
"$B/fc" -C "$W"
# A scene too long for the test suite names the steps it runs there in test-steps (its full
# run is in make bench).
STEPS=""
[ -f "$S/data/$SCENE/test-steps" ] && STEPS="--steps $(cat "$S/data/$SCENE/test-steps")"
"$B/dlsph" -C "$W" -q $STEPS
for f in 1.dat 2.dat FC.DAT STEP.DAT MOVE.MGF RESTART.DAT; do
  test -s "$W/$f" || { echo "missing output $f"; exit 1; }
done
if grep -hv '^#' "$W/MOVE.MGF" "$W/STEP.DAT" | grep -Eiq '(^| )[-+]?(nan|inf)'; then
  echo "non-finite values in the output"; exit 1
fi
if grep -q '^[0-9]* *GAUGE' "$W/2.dat"; then test -s "$W/FORCE.DAT"; else test ! -e "$W/FORCE.DAT"; fi
echo "pipeline $SCENE: ok"
