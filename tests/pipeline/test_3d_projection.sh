#!/bin/sh
# The projection scheme in 3D (water and Bingham soil; docs/validation-3d.md):
#  - a rigid Bingham block (c = 100 kPa) sliding on a plane with Coulomb friction 20 deg under
#    gravity tilted by 30 deg, 5 particles across an open-ended strip: its acceleration
#    within 5 % of g (sin 30 - cos 30 tan 20) = 1.813 m/s2 (measured 1.1 %);
#  - the tank at rest with the projection scheme at 2 cm (10 particles deep): the pressure
#    within 8 % RMS of rho g (H - z) over the last half second (measured 6.0 %; the 2D run at the
#    same spacing 5.9 %).
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-3dp.XXXXXX")
trap 'rm -rf "$W"' EXIT
sed -e 's/^slope 30 .*/dimension 3\nwidth 0.05\nside_walls 0/' \
    -e 's/^gravity 0 -9.81 .*/gravity 4.905 0 -8.49571/' "$S/data/sliding-block/scene.txt" > "$W/block.txt"
"$B/discretize" "$W/block.txt" -o "$W/block" 2>/dev/null
"$B/fc" -C "$W/block" 2>/dev/null
"$B/dlsph" -C "$W/block" -q
"$B/validate_soil" slide "$W/block" | tee "$W/s.txt"
awk '$1 == "relative_error" { exit !($2 < 0.05) }' "$W/s.txt" || { echo "3D sliding block off"; exit 1; }
grep -v '^scheme' "$S/data/tank-3d/scene.txt" | sed -e 's/^spacing 0.01/spacing 0.02/' \
  -e 's/^steps 1000 .*/steps 500/' -e 's/^dt 1e-3 .*/dt 2e-3/' > "$W/tank.txt"
echo "scheme projection" >> "$W/tank.txt"   # 3D water defaults to the weakly compressible one
"$B/discretize" "$W/tank.txt" -o "$W/tank" 2>/dev/null
"$B/fc" -C "$W/tank" 2>/dev/null
"$B/dlsph" -C "$W/tank" -q
"$B/validate" hydrostatic "$W/tank" | tee "$W/t.txt"
awk '$1 == "pressure_rms_error_over_rho_g_H" { exit !($2 < 0.08) }' "$W/t.txt" || { echo "3D projection tank pressure off"; exit 1; }
echo "3D projection: ok"
