#!/bin/sh
# A cohesionless heap below its friction angle stands (data/heap-rest: slopes of 20 deg,
# phi 30 deg, c 0; docs/validation-bingham.md, "A heap below its friction angle"):
#  - after 2 s its profile differs from the initial one by less than 2 % of the height (the
#    lattice settles in the first steps; measured 0.76 %), and from 1 s to 2 s by less than
#    0.5 % (0.10 %): it is at rest;
#  - the same heap at 40 deg (above phi) slumps: its height falls by more than 10 %, and it
#    ends no steeper than phi;
#  - the split used before 2026-12-25 (viscous_split strang) is run too, as the case these
#    bounds refuse: its 20 deg heap creeps without end (from 1 s to 2 s by more than 1 % of
#    the height; measured 2.2 %, and 3.1 % from the start).
# usage: test_heap_rest.sh BUILD SRC
set -eu
B=$1; S=$2
. "$S/bench/common.sh"
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-heap-rest.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
measure() { awk -v m="$2" '$1 == m {print $2}' "$1"; }

run_scene "$B" "$S/data/heap-rest/scene.txt" "$W/rest"
"$B/validate_soil" heap "$W/rest" > "$W/rest.txt"
change=$(measure "$W/rest.txt" profile_change); creep=$(measure "$W/rest.txt" creep_second_half)
echo "20 deg: profile change $change, creep over the second second $creep (of the height)"
awk -v c="$change" 'BEGIN{exit !(c < 0.02)}' || fail "the heap below phi does not stand"
awk -v c="$creep" 'BEGIN{exit !(c < 0.005)}' || fail "the heap below phi creeps"

run_scene "$B" "$S/data/heap-rest/scene.txt" "$W/strang" viscous_split=strang
"$B/validate_soil" heap "$W/strang" > "$W/strang.txt"
change_s=$(measure "$W/strang.txt" profile_change); creep_s=$(measure "$W/strang.txt" creep_second_half)
echo "20 deg, viscous_split strang: profile change $change_s, creep over the second second $creep_s"
awk -v c="$creep_s" 'BEGIN{exit !(c > 0.01)}' || fail "the Strang split no longer creeps: the test has lost its failing case"

sed 's/^  0 0.182$/  0 0.4196/' "$S/data/heap-rest/scene.txt" > "$W/steep.txt"
grep -q '^  0 0.4196$' "$W/steep.txt" || fail "the apex line of data/heap-rest changed"
run_scene "$B" "$W/steep.txt" "$W/steep"
"$B/validate_soil" heap "$W/steep" > "$W/steep.txt.out"
h0=$(measure "$W/steep.txt.out" height_initial); h1=$(measure "$W/steep.txt.out" height_final)
slope=$(measure "$W/steep.txt.out" slope_final_deg)
echo "40 deg: height $h0 -> $h1 m, final mean slope $slope deg (phi 30)"
awk -v a="$h0" -v b="$h1" 'BEGIN{exit !(b < 0.9 * a)}' || fail "the heap above phi does not slump"
awk -v s="$slope" 'BEGIN{exit !(s <= 30)}' || fail "the slumped heap rests steeper than phi"
echo "heap rest: ok"
