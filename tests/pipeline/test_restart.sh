#!/bin/sh
# Restart: 300 steps, then 300 more from RESTART.DAT, ends where 600 steps in one run end;
# a solid run restarted after 17 of 40 steps ends identically.
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-restart.XXXXXX")
trap 'rm -rf "$W"' EXIT
for d in one two; do
  "$B/discretize" "$S/data/dambreak/scene.txt" -o "$W/$d" 2>/dev/null
  "$B/fc" -C "$W/$d" 2>/dev/null
done
"$B/dlsph" -C "$W/one" -q --steps 600
"$B/dlsph" -C "$W/two" -q --steps 300
mv "$W/two/RESTART.DAT" "$W/two/R300.DAT"
"$B/dlsph" -C "$W/two" -q --steps 300 --restart R300.DAT
head -2 "$W/two/RESTART.DAT" | grep -q 'state: step 600 time 0.3 ' || { echo "restart did not continue the step count"; exit 1; }
# Same final state (positions to 1e-9 m, velocities to 1e-7 m/s).
printf '* 1e-9 0\nvx 1e-7 0\nvy 1e-7 0\np 1e-3 1e-6\nrho 1e-6 0\n' > "$W/tol"
"$B/compare" "$W/one/RESTART.DAT" "$W/two/RESTART.DAT" --tolerance "$W/tol"
# The solid scheme (velocity Verlet whose end-of-step acceleration saw the half-step
# velocities): RESTART.DAT carries that acceleration (ax ay), so 17 + 23 steps end exactly
# where 40 do, to the last digit.
for d in s1 s2; do
  "$B/discretize" "$S/data/column-collapse/scene.txt" -o "$W/$d" 2>/dev/null
  "$B/fc" -C "$W/$d" 2>/dev/null
done
"$B/dlsph" -C "$W/s1" -q --steps 40
"$B/dlsph" -C "$W/s2" -q --steps 17
mv "$W/s2/RESTART.DAT" "$W/s2/R17.DAT"
"$B/dlsph" -C "$W/s2" -q --steps 23 --restart R17.DAT
head -8 "$W/s2/RESTART.DAT" | grep -q "^# columns:.* ax ay$" || { echo "the solid RESTART.DAT has no ax ay columns"; exit 1; }
grep -q " ax " "$W/s2/FC.DAT" && { echo "FC.DAT should carry no acceleration"; exit 1; }
grep -v '^#' "$W/s1/RESTART.DAT" > "$W/r1"; grep -v '^#' "$W/s2/RESTART.DAT" > "$W/r2"
cmp -s "$W/r1" "$W/r2" || { echo "the restarted solid run's RESTART.DAT differs"; "$B/compare" "$W/s1/RESTART.DAT" "$W/s2/RESTART.DAT"; exit 1; }
grep -v '^#' "$W/s1/STEP.DAT" | tail -2 > "$W/a"; grep -v '^#' "$W/s2/STEP.DAT" | tail -2 > "$W/b"
cmp -s "$W/a" "$W/b" || { echo "the restarted solid run's STEP.DAT differs"; exit 1; }
echo "restart: ok"
