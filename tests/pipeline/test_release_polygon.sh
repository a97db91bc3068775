#!/bin/sh
# A release zone drawn in map coordinates (`release ID NAME polygon depth D`, then 'X Y' points
# and 'end'), on the ground raster of data/slope-runout-3d (EPSG:32633, x -0.11 .. 3.01 m,
# y 0 .. 0.2 m): a rectangle 0.18 m x 0.16 m, 0.1 m deep.
#  - 3D: the release is discretised at its area times its depth (360 particles of 2 cm =
#    0.00288 m3, within 2 %), every material particle lies inside the polygon in map
#    coordinates and at most the depth below the ground; a polygon reaching outside the region
#    of interest is refused naming the point;
#  - two releases on one 3D terrain, each discretised at its volume (material 1 and 2); two
#    that overlap are refused;
#  - 2D: the section line y = 0.1 m crosses the polygon between stations 0.08 and 0.26 m: a
#    release 0.1 m deep there (0.018 m2 per metre, within 2 %), nothing elsewhere; a polygon
#    that misses the line is refused.
set -eu
B=$1; S=$2
D=$S/data/slope-runout-3d
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-polygon.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
. "$(dirname "$0")/refusal.sh"
cp "$D/ground.tif" "$W/"
polygon() {  # polygon X0 Y0 X1 Y1: a rectangle in map coordinates
  printf 'release 1 block polygon depth 0.1\n  %s %s\n  %s %s\n  %s %s\n  %s %s\nend\n' "$1" "$2" "$3" "$2" "$3" "$4" "$1" "$4"
}
sed -n '/^title/,/^screen_every/p' "$D/scene.txt" > "$W/head3.txt"
{ cat "$W/head3.txt"; echo "terrain bed layers 3 raster ground.tif"; polygon 0.08 0.02 0.26 0.18; } > "$W/p3.txt"
"$B/discretize" "$W/p3.txt" -o "$W/p3" 2>"$W/p3.log" || { cat "$W/p3.log"; fail "3D polygon release"; }
grep "release 1:" "$W/p3.log"
awk '/release 1:/ { v = $(NF-1); exit !(v > -2 && v < 2) }' "$W/p3.log" || fail "3D release volume off its area times depth"
grep -q "material 1: 360 particles" "$W/p3.log" || fail "3D: $(grep material "$W/p3.log")"
ox=$(sed -n 's/.*local origin at map (\([^,]*\), \([^)]*\)).*/\1/p' "$W/p3.log")
oy=$(sed -n 's/.*local origin at map (\([^,]*\), \([^)]*\)).*/\2/p' "$W/p3.log")
awk -v ox="$ox" -v oy="$oy" '!/^#/ && $8 > 0 { X = $2 + ox; Y = $3 + oy
  if (X < 0.08 || X > 0.26 || Y < 0.02 || Y > 0.18) { print "outside:", X, Y; bad = 1 } }
  END { exit bad }' "$W/p3/1.dat" || fail "a material particle outside the polygon"
{ cat "$W/head3.txt"; echo "terrain bed layers 3 raster ground.tif"; polygon 0.08 0.02 0.26 0.3; } > "$W/out3.txt"
expect_refusal outside "out3.txt:[0-9]*: field 'polygon': the release polygon reaches outside the region of interest at map (0.26, 0.3)" "$W/out3.txt"

# Two releases on one 3D terrain: the block's polygon as material 1 and a second zone down the
# slope as material 2, each at its own volume; overlapping ones are refused.
polygon2() { polygon "$@" | sed 's/^release 1 block/release 2 lower/'; }
{ cat "$W/head3.txt"; echo "terrain bed layers 3 raster ground.tif"; polygon 0.08 0.02 0.26 0.18; polygon2 0.5 0.04 0.7 0.16; } > "$W/two3.txt"
"$B/discretize" "$W/two3.txt" -o "$W/two3" 2>"$W/two3.log" || { cat "$W/two3.log"; fail "two 3D releases"; }
grep -q "material 1: 360 particles" "$W/two3.log" && grep -q "material 2: 300 particles" "$W/two3.log" ||
  fail "two releases: $(grep -E 'material|release' "$W/two3.log")"
grep -q "release 2: 0.0024 m3 in the input, 0.0024 m3 discretised (N dx^3), +0.00 %" "$W/two3.log" ||
  fail "release 2 volume: $(grep 'release 2' "$W/two3.log")"
{ cat "$W/head3.txt"; echo "terrain bed layers 3 raster ground.tif"; polygon 0.08 0.02 0.26 0.18; polygon2 0.2 0.04 0.7 0.16; } > "$W/over3.txt"
expect_refusal overlap "over3.txt:[0-9]*: field 'release': overlaps the release of line 18" "$W/over3.txt"

sed -n '/^title/,/^screen_every/p' "$D/section.txt" > "$W/head2.txt"
{ cat "$W/head2.txt"; echo "terrain bed layers 3 raster ground.tif section -0.1 0.1 3.0 0.1 station -0.1"; polygon 0.08 0.02 0.26 0.18; } > "$W/p2.txt"
"$B/discretize" "$W/p2.txt" -o "$W/p2" 2>"$W/p2.log" || { cat "$W/p2.log"; fail "2D polygon release"; }
grep "release 1:" "$W/p2.log"
awk '/release 1:/ { a = $3; v = $(NF-1); exit !(v > -2 && v < 2 && a > 0.0176 && a < 0.0184) }' "$W/p2.log" ||
  fail "2D release area off 0.018 m2"
awk '!/^#/ && $6 > 0 { if ($2 < 0.08 || $2 > 0.26) { print "outside:", $2; bad = 1 } } END { exit bad }' "$W/p2/1.dat" ||
  fail "a 2D material particle outside the polygon's stations"
{ cat "$W/head2.txt"; echo "terrain bed layers 3 raster ground.tif section -0.1 0.1 3.0 0.1 station -0.1"; polygon 0.08 0.15 0.26 0.19; } > "$W/miss2.txt"
expect_refusal miss "miss2.txt:[0-9]*: field 'polygon': the release polygon does not meet the section line" "$W/miss2.txt"
echo "release polygons in map coordinates: 3D and 2D"
