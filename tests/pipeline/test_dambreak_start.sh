#!/bin/sh
# The dam break's first instants (data/dambreak, 5 mm, a frame every 5 ms to 0.05 s) against
# the inviscid initial acceleration of the released column (validate dambreak-start,
# sph/analysis/released_column.h; docs/validation.md). The row one spacing inside the face must
# move as the inviscid column does within 15 % at 5 and 10 ms (measured 0.89 and 1.02). The
# face row itself starts at half of it (0.44 at 5 ms: its kernel is cut on the air side); that
# is reported, not asserted, but the face may not run ahead of the row inside up to 20 ms.
set -eu
B=$1; S=$2
. "$S/bench/common.sh"
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-dbstart.XXXXXX")
trap 'rm -rf "$W"' EXIT
run_scene "$B" "$S/data/dambreak/scene.txt" "$W/r" steps=100 output_every=10
"$B/validate" dambreak-start "$W/r" | tee "$W/v.txt"
awk '!/^#/ && ($1 == 0.005 || $1 == 0.01) { n++; if ($3 < 0.85 || $3 > 1.15) bad = 1 }
     !/^#/ && $1 <= 0.02 && $2 > $3 { bad = 1 }
     END { exit bad || n != 2 }' "$W/v.txt" ||
  { echo "FAIL: the first instants are off the inviscid released column"; exit 1; }
echo "test_dambreak_start: ok"
