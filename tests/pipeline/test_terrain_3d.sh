#!/bin/sh
# A 3D terrain read from GeoTIFFs (docs/validation-terrain.md): data/slope-runout-3d, a rigid
# block on a 25 deg slope onto a flat with bed friction 12 deg.
#  - the rasters are the ones terrain_raster writes from section.txt, byte for byte;
#  - the release is discretised within 2 % of the rasters' volume (measured 0.00 %);
#  - the block's centre of mass accelerates on the slope at g (sin 25 - cos 25 tan 12) within
#    10 % (measured +7.9 % at this 2 cm, five particles through the block; +0.9 % at 1 cm), its
#    reach lies within 10 % of the 2D run of the same section at the same spacing (measured
#    +6.5 %) and below the lossless energy line H / tan 12; the run ends at rest;
#  - the hazard maps: the deposit map holds the block's volume within 1 % (the particles'
#    volume shared over the cells; measured 0.00 %; with `--depth surface`, the bed to the top
#    particle of each column plus half a spacing, +8.5 %), the largest flow depth lies between
#    the block's thickness (0.1 m) and the height of the block tilted at the toe (0.166 m) plus
#    half a spacing, and every cell the deposit covers has an arrival time;
#  - runout --post with the pre-failure ground as the survey, and --section through the maps;
#  - the same terrain given by its profile points in a 3D scene (extruded over 'width'): the
#    particles of the GeoTIFF scene to the last digit, with no data file; a polygon release
#    over it at its area times depth; a profile terrain without a width refused by name.
set -eu
B=$1; S=$2
D=$S/data/slope-runout-3d
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-terrain3.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$B/terrain_raster" "$D/section.txt" "$W/ground.tif" --cell 0.02 --width 0.2 2>/dev/null
"$B/terrain_raster" "$D/section.txt" "$W/slip.tif" --cell 0.02 --width 0.2 --release 1 2>/dev/null
cmp -s "$W/ground.tif" "$D/ground.tif" || fail "ground.tif differs from what terrain_raster writes"
cmp -s "$W/slip.tif" "$D/slip.tif" || fail "slip.tif differs from what terrain_raster writes"

"$B/discretize" "$D/scene.txt" -o "$W/r3" 2>"$W/d.log" || { cat "$W/d.log"; fail "discretize"; }
# The profile of section.txt in a 3D scene: the same particles as the GeoTIFFs written from it.
sed -e 's/^mode bingham/mode bingham\ndimension 3\nwidth 0.2/' -e 's/^gravity 0 -9.81/gravity 0 0 -9.81/' \
  "$D/section.txt" > "$W/profile3.txt"
"$B/discretize" "$W/profile3.txt" -o "$W/p3" 2>"$W/p3.log" || { cat "$W/p3.log"; fail "discretize (profile terrain in 3D)"; }
grep -v '^#' "$W/p3/1.dat" > "$W/p3/1.dat.data"; grep -v '^#' "$W/r3/1.dat" > "$W/r3/1.dat.data"
cmp -s "$W/p3/1.dat.data" "$W/r3/1.dat.data" || fail "the 3D terrain from the profile differs from the GeoTIFF scene's particles"
echo "3D terrain from the profile: the GeoTIFF scene's $(awk 'NR==1{print $1}' "$W/r3/2.dat") particles, identical"
# A polygon release over the extruded terrain: 0.1 m x 0.1 m on the slope (on cell edges), 0.04 m deep.
awk '/^release/ { exit } { print }' "$W/profile3.txt" > "$W/poly3.txt"
printf 'release 1 patch polygon depth 0.04\n  0.09 0.04\n  0.19 0.04\n  0.19 0.14\n  0.09 0.14\nend\n' >> "$W/poly3.txt"
"$B/discretize" "$W/poly3.txt" -o "$W/q3" 2>"$W/q3.log" || { cat "$W/q3.log"; fail "discretize (polygon on a profile terrain)"; }
grep "release 1:" "$W/q3.log"
awk '/release 1:/ { v = $(NF-1); exit !(v > -2 && v < 2) }' "$W/q3.log" || fail "the polygon release's volume"
grep -v '^width' "$W/profile3.txt" > "$W/nowidth.txt"
if "$B/discretize" "$W/nowidth.txt" -o "$W/nw" 2>"$W/nw.log"; then fail "a 3D profile terrain without a width was accepted"; fi
grep -q "width" "$W/nw.log" || { cat "$W/nw.log"; fail "the refusal does not name the width"; }
grep "release 1:" "$W/d.log"
awk '/release 1:/ { v = $(NF-1); exit !(v > -2 && v < 2) }' "$W/d.log" || fail "release volume"
test -s "$W/r3/BED.tif" && test -s "$W/r3/SURFACE.tif" || fail "BED.tif, SURFACE.tif"
"$B/fc" -C "$W/r3" 2>/dev/null
"$B/dlsph" -C "$W/r3" 2>"$W/r3/log"
grep -q "at rest at step" "$W/r3/log" || fail "the 3D run did not end at rest"
"$B/runout" -C "$W/r3" --no-plots > "$W/r3/summary.txt" 2>/dev/null
awk '{ v[$1] = $2 } END { d = v["deposit_toe_travel_m"] - v["runout_m"]; printf "3D deposit toe %.4g m, runout %.4g m\n", v["deposit_toe_travel_m"], v["runout_m"]
  exit !(d < 0.041 && d > -0.041) }' "$W/r3/summary.txt" || fail "the 3D deposit's toe (within two cells of the runout)"
for f in MAX_DEPTH.tif MAX_SPEED.tif MAX_PRESSURE.tif ARRIVAL.tif DEPOSIT.tif HAZARD.DAT; do
  test -s "$W/r3/$f" || fail "runout wrote no $f"
done

"$B/discretize" "$D/section.txt" -o "$W/r2" 2>/dev/null
"$B/fc" -C "$W/r2" 2>/dev/null
"$B/dlsph" -C "$W/r2" -q
"$B/runout" -C "$W/r2" --no-plots > "$W/r2/summary.txt"

L2=$(awk '$1 == "com_travel_m" { print $2 }' "$W/r2/summary.txt")
awk -v L2="$L2" -v th=25 -v de=12 '
  FNR == NR { if ($1 == "com_drop_m") H = $2; if ($1 == "com_travel_m") L = $2; next }
  /^#/ { next }
  { t = $1; x = $12
    if ($2 < 1.0 && t > 0.05) { a1 += 1; b1 += t; c1 += t*t; d1 += t*t*t; e1 += t*t*t*t; f1 += x; g1 += x*t; h1 += x*t*t; n1++ } }
  function quad(a, b, c, d, e, f, g, h,   det) {
    det = a*(c*e - d*d) - b*(b*e - d*c) + c*(b*d - c*c)
    return (a*(c*h - g*d) - b*(b*h - g*c) + f*(b*d - c*c)) / det }
  END {
    pi = atan2(0, -1); t = th*pi/180; m = sin(de*pi/180)/cos(de*pi/180)
    slope = 2*quad(a1,b1,c1,d1,e1,f1,g1,h1)/cos(t); want = 9.81*(sin(t) - cos(t)*m)
    e1 = (slope - want)/want; e2 = (L - L2)/L2; line = H/m
    printf "3D: slope acceleration %.4g m/s2 (rigid-body %.4g, %+.1f %%, %d frames); reach %.4g m, 2D %.4g m (%+.1f %%); energy line %.4g m\n", slope, want, 100*e1, n1, L, L2, 100*e2, line
    exit !(n1 >= 5 && e1 < 0.10 && e1 > -0.10 && e2 < 0.10 && e2 > -0.10 && L < line) }' \
  "$W/r3/summary.txt" "$W/r3/RUNOUT.DAT" || fail "the 3D block against rigid-body mechanics and the 2D run"

awk '/^#/ || NF < 9 { next }
  { if ($5 > dmax) dmax = $5; if ($9 > 0) { vol += $9 * 0.02 * 0.02; if ($8 != $8 || $8 == "nan") noarr++ } }
  END { printf "hazard maps: largest flow depth %.3g m, deposit volume %.4g m3 (block 0.004), cells without arrival %d\n", dmax, vol, noarr
        exit !(dmax > 0.09 && dmax < 0.18 && vol > 0.00396 && vol < 0.00404 && noarr == 0) }' "$W/r3/HAZARD.DAT" \
  || fail "hazard maps"

# A track by map point: the material particle nearest in plan, the highest of its column.
# 1.dat is in the local frame, whose origin is the raster's west edge, map x = -0.11: the
# column nearest map (0.175, 0.11) stands at local (0.29, 0.11) (map 0.17 would lie midway
# between two columns), its top particle near the block's top, 0.1 m above the slope (z 0.41
# there).
cp "$D/ground.tif" "$D/slip.tif" "$W/"
{ cat "$D/scene.txt"; echo "track top 0.175 0.11"; } > "$W/track.txt"
"$B/discretize" "$W/track.txt" -o "$W/track" 2>"$W/track.log" || { cat "$W/track.log"; fail "track"; }
id=$(awk '$2 == "TRACK" && $3 == "top" { print $1 }' "$W/track/2.dat")
awk -v id="$id" '!/^#/ && $1 == id { exit !($2 > 0.28 && $2 < 0.30 && $3 > 0.1 && $3 < 0.12 && $4 > 0.47) }' \
  "$W/track/1.dat" || fail "the track by map point found particle $id"
echo "track by map point: particle $id"

# Bad input.
. "$S/tests/pipeline/refusal.sh"
cp "$D/ground.tif" "$D/slip.tif" "$W/"
sed 's/^terrain bed layers 3 raster ground.tif/terrain bed layers 3 raster ground.tif section 0 0.1 2 0.1/' "$D/scene.txt" > "$W/b1.txt"
expect_refusal "section line in 3D" "3D terrain takes the raster's area" "$W/b1.txt"
sed '/^release/d' "$D/scene.txt" > "$W/b2.txt"
expect_refusal "no release" "needs its release" "$W/b2.txt"
sed 's/^terrain bed layers 3 raster ground.tif/terrain bed layers 3 raster ground.tif crop 10 10 20 20/' "$D/scene.txt" > "$W/b3.txt"
expect_refusal "region off the raster" "does not overlap the raster" "$W/b3.txt"
sed 's/raster slip.tif/raster ground.tif/' "$D/scene.txt" > "$W/b4.txt"
expect_refusal "sliding surface equal to the ground" "holds no lattice point" "$W/b4.txt"
# runout --post in 3D: the pre-failure ground (the block still on the slope) as the survey:
# its footprint is the release's, 0.18 m x 0.2 m (90 cells of 2 cm), and the deposit that left
# it shares none of it; POST_DIFF.tif on the maps' grid.
"$B/runout" -C "$W/r3" --no-plots --post SURFACE.tif > "$W/r3/post.out" 2>/dev/null
test -s "$W/r3/POST_DIFF.tif" || fail "runout --post wrote no POST_DIFF.tif"
awk '{ v[$1] = $2 } END { printf "3D survey = the pre-failure ground: footprint %s m2 (release 0.036), overlap %s\n", v["post_extent_survey_m2"], v["post_overlap"]
  exit !(v["post_extent_survey_m2"] > 0.030 && v["post_extent_survey_m2"] < 0.042 && v["post_overlap"] == 0) }' "$W/r3/post.out" \
  || fail "runout --post in 3D"
# runout --section: SECTION.DAT along the line y = 0.1 m through the maps: the deposit of the
# block on it as thick as the depth map says (0.1-0.166 m plus half a spacing), beside the
# pre-failure surface; a line leaving the maps is refused.
"$B/runout" -C "$W/r3" --no-plots --section 0,0.1,2.9,0.1 > /dev/null 2>&1 || fail "runout --section"
awk '!/^#/ { if ($9 > d) { d = $9; x = $1 } if ($3 - $2 > r) r = $3 - $2 }
  END { printf "3D section y = 0.1 m: deposit up to %.3f m thick at station %.2f m, release up to %.3f m\n", d, x, r
        exit !(d > 0.08 && d < 0.19 && x > 1.2 && r > 0.08) }' "$W/r3/SECTION.DAT" || fail "the 3D section's deposit"
if "$B/runout" -C "$W/r3" --no-plots --section 0,0.1,9,0.1 > /dev/null 2> "$W/sec.err"; then fail "a section off the maps was taken"; fi
grep -q "leaves the maps" "$W/sec.err" || { cat "$W/sec.err"; fail "the refusal does not say the line leaves the maps"; }
if "$B/runout" -C "$W/r3" --no-plots --section 0,0.1,x > /dev/null 2> "$W/sec2.err"; then fail "a malformed section line was taken"; fi
grep -q "'x' is not a number" "$W/sec2.err" || { cat "$W/sec2.err"; fail "the refusal does not name the bad number"; }
echo "terrain 3D: ok"
