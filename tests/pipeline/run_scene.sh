#!/bin/sh
# Runs one scene of data/ through discretize, fc and dlsph in a fresh folder and checks the
# outputs exist and hold no NaN, and that FORCE.DAT is written exactly when the scene has
# gauges, and that the run gave no health warning but those its expected-warnings names. The
# diffs against stored outputs are the reference.* tests (reference.sh). A scene with a
# test-steps file runs that many steps only.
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
"$B/dlsph" -C "$W" -q $STEPS 2> "$W/dlsph.err" || { cat "$W/dlsph.err"; exit 1; }
cat "$W/dlsph.err" >&2
# A shipped scene runs without a health warning, or names the one it is known to give in
# expected-warnings (grep -E patterns, '#' comments saying why): each warning must match a
# pattern and each pattern a warning, so that a mended scene drops its file.
grep 'warning:' "$W/dlsph.err" > "$W/warnings" || true
E="$S/data/$SCENE/expected-warnings"
if [ -f "$E" ]; then
  grep -v '^#' "$E" | grep -v '^ *$' > "$W/patterns"
  if grep -Evf "$W/patterns" "$W/warnings"; then echo "a warning expected-warnings does not name"; exit 1; fi
  while IFS= read -r pat; do
    grep -Eq "$pat" "$W/warnings" || { echo "expected-warnings: no warning matches '$pat' (mended? drop it)"; exit 1; }
  done < "$W/patterns"
elif [ -s "$W/warnings" ]; then
  echo "the run warned (a shipped scene must run without a health warning, or say why in expected-warnings)"; exit 1
fi
for f in 1.dat 2.dat FC.DAT STEP.DAT MOVE.MGF RESTART.DAT; do
  test -s "$W/$f" || { echo "missing output $f"; exit 1; }
done
if grep -hv '^#' "$W/MOVE.MGF" "$W/STEP.DAT" | grep -Eiq '(^| )[-+]?(nan|inf)'; then
  echo "non-finite values in the output"; exit 1
fi
if grep -q '^[0-9]* *GAUGE' "$W/2.dat"; then test -s "$W/FORCE.DAT"; else test ! -e "$W/FORCE.DAT"; fi
echo "pipeline $SCENE: ok"
