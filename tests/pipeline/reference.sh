#!/bin/sh
# One stored reference of reference/NAME/: runs its recipe and diffs the outputs against the
# stored ones (check), or stores them (store, what `make references` does).
#
# reference/NAME/recipe holds 'scene PATH' (a scene file relative to the source tree) and any
# number of 'KEY VALUE' lines: scene keys replaced or added on a copy of the scene (steps,
# output_every, ocr, ...). Extra KEY=VALUE arguments override further (the sensitivity test
# perturbs a constant this way and expects the diff to fail).
# The stored files are STEP.DAT, FORCE.DAT (when the scene has gauges) and MOVE.MGF thinned to
# its middle and last frames (renumbered 0 and 1; their step and time stay); their '# dlsph (...)' command line is dropped, so that a store
# that changed no number changes no file. reference/NAME/PROVENANCE says which commit, date
# and command made them; reference/NAME/tolerance holds the per-column tolerances (compare).
#
# usage: reference.sh check|store|run BUILD_DIR SOURCE_DIR NAME [KEY=VALUE ...]
# check exits 1 when a value is outside its tolerance; store prints 'unchanged' or 'updated';
# run only writes the stored form of the outputs to the folder REF_OUT (bench/reference_spread.sh).
set -eu
ACTION=$1; B=$2; S=$3; NAME=$4; shift 4
. "$S/bench/common.sh"
R="$S/reference/$NAME"
[ -f "$R/recipe" ] || { echo "reference.sh: $R/recipe: no such file"; exit 2; }
scene=$(awk '$1 == "scene" {print $2}' "$R/recipe")
[ -n "$scene" ] || { echo "reference.sh: $R/recipe: no 'scene PATH' line"; exit 2; }
keys=$(awk '!/^#/ && NF >= 2 && $1 != "scene" {k = $1; $1 = ""; sub(/^ /, ""); print k "=" $0}' "$R/recipe")
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-ref-$NAME.XXXXXX")
trap 'rm -rf "$W"' EXIT

# The recipe's keys, then the command line's (values may hold spaces: one per line).
old_ifs=$IFS; IFS='
'
# shellcheck disable=SC2086
set -- $keys "$@"
IFS=$old_ifs
if ! OMP_NUM_THREADS=${OMP_NUM_THREADS:-1} run_scene "$B" "$S/$scene" "$W/run" "$@"; then
  cat "$W/run/discretize.log" "$W/run/fc.log" "$W/run/dlsph.log" | tail -5
  echo "reference $NAME: the run failed"; exit 1
fi

# stored_form FILE: the file without its command line; MOVE.MGF keeps its middle and last frame.
stored_form() {
  case $(basename "$1") in
    MOVE.MGF)
      awk '/^# frame /{n++} END{print n}' "$1" > "$W/nframes"
      awk -v n="$(cat "$W/nframes")" '
        /^# dlsph \(/ {next}
        /^# frame / {k++; keep = (k == n || k == int((n + 1) / 2)); if (keep) {$3 = kept++}}
        k == 0 || keep' "$1" ;;
    *) grep -v '^# dlsph (' "$1" ;;
  esac
}

files="STEP.DAT MOVE.MGF"
[ -f "$W/run/FORCE.DAT" ] && files="$files FORCE.DAT"
mkdir -p "$W/new"
for f in $files; do stored_form "$W/run/$f" > "$W/new/$f"; done

case $ACTION in
  run)
    mkdir -p "$REF_OUT"; cp "$W/new/"* "$REF_OUT/" ;;
  check)
    status=0
    for f in $files; do
      [ -f "$R/$f" ] || { echo "reference $NAME: $R/$f is missing (make references)"; status=1; continue; }
      "$B/compare" "$R/$f" "$W/new/$f" --tolerance "$R/tolerance" || status=1
    done
    for f in STEP.DAT MOVE.MGF FORCE.DAT; do
      if [ -f "$R/$f" ] && [ ! -f "$W/new/$f" ]; then echo "reference $NAME: the run wrote no $f"; status=1; fi
    done
    [ $status = 0 ] && echo "reference $NAME: ok"
    exit $status ;;
  store)
    changed=0
    for f in $files; do cmp -s "$W/new/$f" "$R/$f" || changed=1; done
    for f in STEP.DAT MOVE.MGF FORCE.DAT; do
      if [ -f "$R/$f" ] && [ ! -f "$W/new/$f" ]; then rm "$R/$f"; changed=1; fi
    done
    if [ $changed = 0 ]; then echo "reference/$NAME: unchanged"; exit 0; fi
    for f in $files; do cp "$W/new/$f" "$R/$f"; done
    commit=$(git -C "$S" rev-parse --short HEAD 2>/dev/null || echo unknown)
    dirty=$(git -C "$S" status --porcelain --untracked-files=no -- sph 2>/dev/null | head -1)
    {
      echo "# made by: make references (tests/pipeline/reference.sh store, recipe reference/$NAME/recipe)"
      if [ -n "$dirty" ]; then
        echo "commit: the commit that stores these files (made on top of $commit with its changes to sph/)"
      else
        echo "commit $commit"
      fi
      echo "date $(date -u +%Y-%m-%d)"
      echo "threads ${OMP_NUM_THREADS:-1}"
    } > "$R/PROVENANCE"
    echo "reference/$NAME: updated" ;;
  *) echo "reference.sh: unknown action '$ACTION' (check, store or run)"; exit 2 ;;
esac
