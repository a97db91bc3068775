#!/bin/sh
# Restart: 300 steps, then 300 more from RESTART.DAT, ends where 600 steps in one run end;
# a solid run restarted after 17 of 40 steps ends identically.
set -eu
B=$1; S=$2
. "$S/bench/common.sh"
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-restart.XXXXXX")
trap 'rm -rf "$W"' EXIT
restart_pair "$B" "$S/data/dambreak/scene.txt" "$W/w" 300 300
head -2 "$W/w/two/RESTART.DAT" | grep -q 'state: step 600 time 0.3 ' || { echo "restart did not continue the step count"; exit 1; }
# Same final state (positions to 1e-9 m, velocities to 1e-7 m/s).
printf '* 1e-9 0\nvx 1e-7 0\nvy 1e-7 0\np 1e-3 1e-6\nrho 1e-6 0\n' > "$W/tol"
"$B/compare" "$W/w/one/RESTART.DAT" "$W/w/two/RESTART.DAT" --tolerance "$W/tol"
# The solid scheme (velocity Verlet whose end-of-step acceleration saw the half-step
# velocities): RESTART.DAT carries that acceleration (ax ay), so 17 + 23 steps end exactly
# where 40 do, to the last digit.
restart_pair "$B" "$S/data/column-collapse/scene.txt" "$W/s" 17 23
head -8 "$W/s/two/RESTART.DAT" | grep -q "^# columns:.* ax ay$" || { echo "the solid RESTART.DAT has no ax ay columns"; exit 1; }
grep -q " ax " "$W/s/two/FC.DAT" && { echo "FC.DAT should carry no acceleration"; exit 1; }
same_data "$W/s/one/RESTART.DAT" "$W/s/two/RESTART.DAT" || { echo "the restarted solid run's RESTART.DAT differs"; "$B/compare" "$W/s/one/RESTART.DAT" "$W/s/two/RESTART.DAT"; exit 1; }
same_data "$W/s/one/STEP.DAT" "$W/s/two/STEP.DAT" || { echo "the restarted solid run's STEP.DAT differs"; exit 1; }
echo "restart: ok"
