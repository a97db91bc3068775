#!/bin/sh
# 3D runs (dimension 3; the weakly compressible water scheme, eq. 6.2) through the tools, with
# bounds from outside the code (docs/validation-3d.md):
#  - the dam break in a 3D channel (data/dambreak-3d, 1 cm, 0.3 s): against Martin and Moyce
#    (1952) within the bounds of the 2D scheme (mean front error under 0.15, height under
#    0.05), and its front within 8 % of the 2D run of the same section, spacing, kernel and h
#    in every frame after 0.1 s (measured 6.3 % at 1 cm and 2.9 % at 5 mm, where make
#    validate holds it to 3 %: the difference is a resolution error that converges);
#  - the tank at rest (data/tank-3d, 1 cm, 1 s): over the last 0.5 s the pressure within 2 %
#    of rho g (H - z) in every frame and the largest speed under 2 % of sqrt(g H) (the bounds
#    of the issue; measured 0.68 % and 1.18 %);
#  - force gauges in 3D (FORCE.DAT fx fy fz [N]) against hydrostatics;
#  - ParaView output (--vtk): MOVE.pvd and one .vtu per frame with every particle;
#  - bad input: dimension 4, a 3D scene without width, gravity of the wrong dimension, and
#    a 2D 1.dat under NDIM 3: each refused with file, line and field, nothing written.
set -eu
B=$1; S=$2
. "$S/bench/common.sh"
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-3d.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

run_scene "$B" "$S/data/dambreak-3d/scene.txt" "$W/d3" || fail "3D dam break: $(tail -1 "$W/d3/dlsph.log")"
head -2 "$W/d3/MOVE.MGF" | grep -q "z\[m\]" || fail "MOVE.MGF of a 3D run has no z column"
# The 2D run of the same section, spacing, kernel and h (a 3D scene defaults to the Wendland
# kernel with h = 1.5 dx).
sed -e '/^dimension/d' -e '/^width/d' -e 's/^gravity 0 0 -9.8/gravity 0 -9.8/' \
  "$S/data/dambreak-3d/scene.txt" > "$W/2d.txt"
printf 'kernel wendland\nsmoothing_ratio 1.5\n' >> "$W/2d.txt"
run_scene "$B" "$W/2d.txt" "$W/d2" || fail "2D dam break"
"$B/validate" martin-moyce "$W/d3" --series "$W/a.txt" | tee "$W/mm3.txt"
"$B/validate" martin-moyce "$W/d2" --series "$W/b.txt" >/dev/null
awk '$1=="front_Z" && $3 > 0.15 {print "3D front error against Martin and Moyce too large"; exit 1}
     $1=="height_H" && $3 > 0.05 {print "3D height error too large"; exit 1}' "$W/mm3.txt"
# The front of the last frame and the largest difference over the frames after the first 0.1 s.
paste "$W/a.txt" "$W/b.txt" | awk '!/^#/ && $1 > 0.1 {d = $3 / $8 - 1; if (d < 0) d = -d; if (d > m) m = d; z3 = $3; z2 = $8}
  END {printf "front Z at 0.3 s: 3D %.4f, 2D %.4f; largest difference after 0.1 s %.2f %%\n", z3, z2, 100 * m;
       exit !(m < 0.08)}' || fail "the 3D channel's front is more than 8 % off the 2D run"

run_scene "$B" "$S/data/tank-3d/scene.txt" "$W/tank" || fail "3D tank"
"$B/validate" hydrostatic "$W/tank" | tee "$W/tank.txt"
awk '$1 == "pressure_rms_error_largest_frame" && $2 > 0.02 {print "3D tank: a frame is more than 2 % off rho g H"; exit 1}
     $1 == "max_velocity_over_sqrt_gH" && $2 > 0.02 {print "3D tank: spurious speeds above 2 % of sqrt(gH)"; exit 1}' "$W/tank.txt" ||
  fail "3D tank"

# Force gauges in 3D: data/tank-gauges extruded 0.05 m at 1 cm, the right wall against
# rho g H^2 / 2 and the bed against the weight, per metre of width, within the bounds of the
# 2D test at 1 cm (test_wall_force: 8 % and 3 %; measured 4.1 % and 0.65 %).
sed -e 's/^gravity 0 -9.8.*/gravity 0 0 -9.8/' -e 's/^spacing .*/spacing 0.01/' -e 's/^steps .*/steps 1000/' \
  -e 's/^dt .*/dt 1e-3/' "$S/data/tank-gauges/scene.txt" > "$W/g3.scene"
printf 'dimension 3\nwidth 0.05\nscheme weakly-compressible\n' >> "$W/g3.scene"
run_scene "$B" "$W/g3.scene" "$W/gauges" || fail "3D gauges: $(tail -1 "$W/gauges/dlsph.log")"
head -2 "$W/gauges/FORCE.DAT" | grep -q "fz\[N\]" || fail "FORCE.DAT of a 3D run has no fz column"
"$B/validate" wall-force "$W/gauges" | tee "$W/gauges.txt"
awk '$1=="side_wall_force" && $4 > 0.08 {print "3D side-wall force off by more than 8 %"; exit 1}
     $1=="bed_force" && $4 > 0.03 {print "3D bed force off by more than 3 %"; exit 1}' "$W/gauges.txt" ||
  fail "3D gauges"

"$B/dlsph" -C "$W/tank" -q --steps 20 --output-every 10 --vtk
test -s "$W/tank/MOVE.pvd" || fail "no MOVE.pvd"
[ "$(grep -c '<DataSet' "$W/tank/MOVE.pvd")" = 3 ] || fail "MOVE.pvd does not list 3 frames"
n=$(awk 'NR==1{print $1}' "$W/tank/2.dat")
grep -q "NumberOfPoints=\"$n\"" "$W/tank/MOVE_00002.vtu" || fail "the .vtu does not hold the $n particles"

refuse() {  # refuse NAME PATTERN: the scene $W/NAME.txt must be refused naming PATTERN
  mkdir -p "$W/$1"
  if "$B/discretize" "$W/$1.txt" -o "$W/$1" 2>"$W/$1.log"; then fail "$1: accepted"; fi
  grep -q "$2" "$W/$1.log" || fail "$1: message does not name $2: $(cat "$W/$1.log")"
  test ! -e "$W/$1/1.dat" || fail "$1: wrote 1.dat"
}
sed 's/^dimension 3/dimension 4/' "$S/data/tank-3d/scene.txt" > "$W/dim4.txt"
refuse dim4 "dimension.*must be 2 or 3"
sed '/^width/d' "$S/data/tank-3d/scene.txt" > "$W/nowidth.txt"
refuse nowidth "width.*missing"
sed 's/^gravity 0 0 -9.8/gravity 0 -9.8/' "$S/data/tank-3d/scene.txt" > "$W/g2.txt"
refuse g2 "gravity.*three components"
sed 's/^gravity 0 -9.8/gravity 0 0 -9.8/' "$S/data/hydrostatic/scene.txt" > "$W/g3.txt"
refuse g3 "gravity.*dimension 3"
# A 2D 1.dat under a 2.dat that says NDIM 3.
mkdir -p "$W/mix"
"$B/discretize" "$S/data/hydrostatic/scene.txt" -o "$W/mix" 2>/dev/null
"$B/discretize" "$S/data/tank-3d/scene.txt" -o "$W/mix3" 2>/dev/null
cp "$W/mix3/2.dat" "$W/mix/2.dat"
if "$B/fc" -C "$W/mix" 2>"$W/mix.log"; then fail "fc accepted a 2D 1.dat under NDIM 3"; fi
grep -q "1.dat.*2.dat says NDIM 3" "$W/mix.log" || fail "fc: $(cat "$W/mix.log")"
test ! -e "$W/mix/FC.DAT" || fail "fc wrote FC.DAT"
echo "3D: ok"
