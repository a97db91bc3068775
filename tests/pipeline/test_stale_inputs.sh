#!/bin/sh
# Inputs that do not belong together, cut short, or far too large are refused with the reason
# (issue "a run that refuses wrong answers"):
#  - dlsph on an FC.DAT left from before a failed fc (1.dat changed since), or from before an
#    edit of 2.dat, names both files; a restart may go on with an edited 2.dat;
#  - fc on a 1.dat and a 2.dat from two discretize runs;
#  - a 2.dat cut to half its lines (its tracks silently dropped before);
#  - overlapping material contours (the second was silently clipped before); a contour closed
#    by repeating its first point is accepted as the same contour;
#  - a spacing of 1e-6 m in a 1 m box (4.2 GB and std::bad_alloc after 36 s before) is refused
#    at once with the particle and memory estimate;
#  - a folder that is not there is named with the reason (the library's raw text before).
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-stale.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
. "$(dirname "$0")/refusal.sh"

D=$W/run
"$B/discretize" "$S/data/dambreak/scene.txt" -o "$D" 2>/dev/null
"$B/fc" -C "$D" 2>/dev/null
grep -q '^# from: 1.dat [0-9]* 0x[0-9a-f]* 2.dat [0-9]* 0x[0-9a-f]*$' "$D/FC.DAT" ||
  fail "FC.DAT does not record its inputs"
cp "$D/1.dat" "$W/1.good"; cp "$D/2.dat" "$W/2.good"; cp "$D/FC.DAT" "$W/FC.good"

# fc fails on a bad 1.dat: the FC.DAT from before stays, and dlsph refuses it.
echo "garbage" >> "$D/1.dat"
expect_failure "1.dat" "$B/fc" -C "$D"
cmp -s "$D/FC.DAT" "$W/FC.good" || fail "a failed fc changed FC.DAT"
expect_failure "FC.DAT: field 'from': was made from another 1.dat" "$B/dlsph" -C "$D" -q --steps 2
[ ! -e "$D/MOVE.MGF" ] || fail "MOVE.MGF written from a stale state"
cp "$W/1.good" "$D/1.dat"

# 2.dat edited after fc (the density, which set the masses): refused until fc runs again.
sed 's/^1000 *RHO/1200 RHO/' "$W/2.good" > "$D/2.dat"
expect_failure "FC.DAT: field 'from': was made from another 2.dat" "$B/dlsph" -C "$D" -q --steps 2
"$B/fc" -C "$D" 2>/dev/null
"$B/dlsph" -C "$D" -q --steps 4 || fail "dlsph refused the state fc made from the edited 2.dat"
# A restart goes on with an edited 2.dat (another output interval), not with another 1.dat.
sed -i 's/^20 *NOUT/2 NOUT/' "$D/2.dat"
"$B/dlsph" -C "$D" -q --restart RESTART.DAT --steps 2 || fail "restart refused after a 2.dat edit"
grep -q "^# from: 1.dat" "$D/RESTART.DAT" || fail "RESTART.DAT does not carry the record"

# 1.dat and 2.dat from two discretize runs (another scene's 2.dat with the same count).
mkdir -p "$W/other" "$W/mix"
sed 's/^steps .*/steps 10/' "$S/data/dambreak/scene.txt" > "$W/other/scene.txt"
"$B/discretize" "$W/other/scene.txt" -o "$W/other" 2>/dev/null
cp "$W/1.good" "$W/mix/1.dat"; cp "$W/other/2.dat" "$W/mix/2.dat"
expect_failure "1.dat and 2.dat come from two different discretize runs" "$B/fc" -C "$W/mix"
[ ! -e "$W/mix/FC.DAT" ] || fail "FC.DAT written from a mixed pair"

# 2.dat cut to half its lines.
n=$(wc -l < "$W/2.good")
head -n $((n / 2)) "$W/2.good" > "$W/mix/2.dat"; cp "$W/1.good" "$W/mix/1.dat"
expect_failure "field 'END'.*cut short" "$B/fc" -C "$W/mix"
# cut just before its END line (the tracks and gauges all there, the marker missing)
grep -v ' END ' "$W/2.good" > "$W/mix/2.dat"
expect_failure "field 'END'.*cut short" "$B/fc" -C "$W/mix"

# Contours.
head="mode water
density 1000
viscosity 1e-3
gravity 0 -9.8
steps 10
dt 1e-4
boundary tank layers 3
  0.0 0.3
  0.0 0.0
  0.6 0.0
  0.6 0.3
end"
{ echo "spacing 0.01"; echo "$head"; printf 'material 1 water\n 0 0\n 0.2 0\n 0.2 0.2\n 0 0.2\nend\n'
  printf 'material 2 water\n 0.1 0\n 0.3 0\n 0.3 0.2\n 0.1 0.2\nend\n'; } > "$W/overlap.txt"
expect_refusal overlap "overlap.txt:20: field 'material': contour overlaps the material contour of line 14" "$W/overlap.txt"
{ echo "spacing 0.01"; echo "$head"; printf 'material 1 water\n 0 0\n 0.2 0\n 0.2 0.2\n 0 0.2\nend\n'
  printf 'material 2 water\n 0.2 0\n 0.3 0\n 0.3 0.2\n 0.2 0.2\nend\n'; } > "$W/touch.txt"
"$B/discretize" "$W/touch.txt" -o "$W/touch" 2>"$W/err" || fail "contours sharing an edge refused: $(cat "$W/err")"
grep -q "material 2: 200 particles" "$W/err" || fail "touching contours: $(cat "$W/err")"
{ echo "spacing 0.01"; echo "$head"; printf 'material 1 water\n 0 0\n 0.2 0\n 0.2 0.2\n 0 0.2\n 0 0\nend\n'; } > "$W/closed.txt"
"$B/discretize" "$W/closed.txt" -o "$W/closed" 2>"$W/err" || fail "a closed contour refused: $(cat "$W/err")"
grep -q "material 1: 400 particles" "$W/err" || fail "closed contour: $(cat "$W/err")"

# A spacing far too fine: refused before allocating, with the estimate and the limit.
{ echo "spacing 1e-6"; echo "$head"; printf 'material 1 water\n 0 0\n 0.2 0\n 0.2 0.2\n 0 0.2\nend\n'; } > "$W/huge.txt"
start=$(date +%s)
expect_refusal huge "huge.txt:1: field 'spacing': spacing 1e-06 m gives about 4e+10 particles" "$W/huge.txt"
grep -q "raise the limit with --max-memory" "$W/err" || fail "no remedy named: $(cat "$W/err")"
[ $(( $(date +%s) - start )) -lt 5 ] || fail "the size check took more than 5 s"
{ echo "spacing 0.001"; echo "$head"; printf 'material 1 water\n 0 0\n 0.2 0\n 0.2 0.2\n 0 0.2\nend\n'; } > "$W/mid.txt"
expect_refusal max-memory "more than the 0.01 GB given by --max-memory" "$W/mid.txt" --max-memory 0.01
# A folder that is not there: said plainly, not in the library's words.
expect_failure "dlsph: error: cannot work in the folder $W/absent: No such file or directory" "$B/dlsph" -C "$W/absent"
echo "stale, mixed, cut-short, overlapping and oversized inputs refused"
