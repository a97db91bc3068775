#!/bin/sh
# The book's own files through the chain (book 3.2.2): a hand-written 1.dat of "x y ax ay pmat
# pnbf" lines (the dam break of Table 4.1: a 0.1 x 0.2 m water column in a 0.6 m tank with
# three wall layers, 5 mm, laid left to right and top to bottom) and a 2.dat of the ten bare
# values of the Parameters window (FORTRAN list-directed: commas, D exponents, several values a
# line). fc derives the spacing, h, wall normals and layers and says so; the run's front and
# height match the project's own chain of data/dambreak (same particles); --legacy-output
# writes book/MOVE.MGF and book/STEP.DAT. Bad book files are refused naming line and value.
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-book.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
. "$(dirname "$0")/refusal.sh"

mkdir -p "$W/book" "$W/own"
awk 'BEGIN {
  dx = 0.005
  for (j = 39; j >= 0; j--) for (i = 0; i < 20; i++)          # the water column
    printf "%.4f %.4f 0.0 0.0 1 0\n", (i + 0.5) * dx, (j + 0.5) * dx
  for (j = 59; j >= -3; j--) for (i = -3; i <= 122; i++)      # the tank: walls of 3 layers
    if (i < 0 || i > 119 || j < 0) printf "%.4f %.4f 0.0 -9.8 0 3\n", (i + 0.5) * dx, (j + 0.5) * dx
}' > "$W/book/1.dat"
n=$(wc -l < "$W/book/1.dat")
[ "$n" = 1538 ] || fail "the hand-written 1.dat has $n particles, expected 1538"
printf '%s\n' "$n, 1" "1000.0, 1.7D-3, 0.0, -9.8" "600  5.0D-4" "20" "100" > "$W/book/2.dat"

"$B/fc" -C "$W/book" 2>"$W/fc.log" || fail "fc: $(cat "$W/fc.log")"
cat "$W/fc.log"
grep -q "2.dat in the book's layout; derived from 1.dat: spacing DX 0.005 m" "$W/fc.log" || fail "no derived spacing said"
grep -q "STEP.DAT tracks first (particle 1) last (particle 800)" "$W/fc.log" || fail "no default tracks said"
grep -q "accelerations of 738 lines are not used" "$W/fc.log" || fail "the unused accelerations not said"
grep -q "wall normals and layers derived for 738 boundary particles (3 layers)" "$W/fc.log" || fail "no derived walls said"
"$B/dlsph" -C "$W/book" -q --legacy-output 2>"$W/dlsph.log" || fail "dlsph: $(cat "$W/dlsph.log")"

# The project's own chain of the same dam break.
"$B/discretize" "$S/data/dambreak/scene.txt" -o "$W/own" 2>/dev/null
"$B/fc" -C "$W/own" 2>/dev/null
"$B/dlsph" -C "$W/own" -q

# The derived layers are discretize's at every wall particle (joined by position).
awk '!/^#/ && $2 == 0 {printf "%.4f_%.4f %s\n", $6, $7, $4}' "$W/own/FC.DAT" | sort > "$W/own.layers"
awk '!/^#/ && $2 == 0 {printf "%.4f_%.4f %s\n", $6, $7, $4}' "$W/book/FC.DAT" | sort > "$W/book.layers"
cmp -s "$W/own.layers" "$W/book.layers" || fail "derived layers differ from discretize's: $(diff "$W/own.layers" "$W/book.layers" | head -3)"

"$B/validate" martin-moyce "$W/own" > "$W/own.v"
"$B/validate" martin-moyce "$W/book" > "$W/book.v"
paste "$W/own.v" "$W/book.v" | awk '$1 == "front_Z" || $1 == "height_H" {
  d = $3 - $7; if (d < 0) d = -d; printf "%s mean error: own chain %s, book files %s\n", $1, $3, $7
  if (d > 0.002) bad = 1 } END { exit bad }' || fail "the book files' run is off the project's chain"

# The book's layouts: snapshots of a step line and N lines "x y"; STEP.DAT six numbers a line.
frames=$(grep -c '^# frame' "$W/book/MOVE.MGF")
lines=$(wc -l < "$W/book/book/MOVE.MGF")
[ "$lines" = $((frames * 1539)) ] || fail "book/MOVE.MGF has $lines lines, expected $frames x 1539"
awk 'NF != 1 && NF != 2 { exit 1 } /#/ { exit 1 }' "$W/book/book/MOVE.MGF" || fail "book/MOVE.MGF is not bare numbers"
rows=$(wc -l < "$W/book/book/STEP.DAT")
[ "$rows" = $((frames * 2)) ] || fail "book/STEP.DAT has $rows lines, expected $frames x 2"
awk 'NF != 6 { exit 1 }' "$W/book/book/STEP.DAT" || fail "book/STEP.DAT lines are not of six values"
# The last row of the toe particle: speed and displacement as the run's own STEP.DAT has them.
own=$(awk '!/^#/ && $3 == 800 { v = $10; u = sqrt($6 * $6 + $7 * $7) } END { printf "%.4e %.4e", v, u }' "$W/book/STEP.DAT")
got=$(awk '$3 == 800 { v = $4; u = $5 } END { printf "%.4e %.4e", v, u }' "$W/book/book/STEP.DAT")
[ "$own" = "$got" ] || fail "book/STEP.DAT toe speed, displacement $got against STEP.DAT $own"
echo "book layouts: $frames snapshots; the toe at the end: speed, displacement $got"

# Bad book files.
mkdir -p "$W/bad"; cp "$W/book/1.dat" "$W/bad/"
printf '1538 1 1000 1.7e-3 0 -9.8 600 5e-4 20\n' > "$W/bad/2.dat"
expect_failure "2.dat:1: field 'NSCREEN': the book's 2.dat holds 10 values" "$B/fc" -C "$W/bad"
printf '1538 2 1800 10 0 -9.8 600 5e-4 20 100\n' > "$W/bad/2.dat"
expect_failure "field 'COHESION': mode 2 (Bingham soil) needs its yield stress" "$B/fc" -C "$W/bad"
printf '1538 3 1800 10 0 -9.8 600 5e-4 20 100\n' > "$W/bad/2.dat"
expect_failure "2.dat:1: field 'NNB': the book's 2.dat has mode 1 (water) or 2 (Bingham soil)" "$B/fc" -C "$W/bad"
printf '1538 1 1000 1.7e-3 0 -9.8 600 5e-4 2o 100\n' > "$W/bad/2.dat"
expect_failure "2.dat:1: field 'NOUT': '2o' is not a number" "$B/fc" -C "$W/bad"
printf '1538 1 1000 1.7e-3 0 -9.8 600 5e-4 20 100\n' > "$W/bad/2.dat"
sed '801s/ 0 3$/ 0 7/' "$W/book/1.dat" > "$W/bad/1.dat"
expect_failure "1.dat:801: field 'pnbf'" "$B/fc" -C "$W/bad"
[ ! -e "$W/bad/FC.DAT" ] || fail "FC.DAT written from bad book files"
echo "the book's files run through the chain"
