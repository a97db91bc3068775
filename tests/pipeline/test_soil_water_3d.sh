#!/bin/sh
# The saturated layer at rest in 3D (data/soil-water-rest-3d) in a box three particles across
# y, where every particle is within a kernel of the side walls, over 0.3 s: the effective
# stress within 2 % of the buoyant weight and the water pressure within 2 % of hydrostatic.
# The water's porosity at a point is taken over the part of the kernel support the walls
# leave (physics/mixture_porosity.h); taken over the whole support, the soil in a bottom
# corner (the walls' 7/8 of the support) read as half free water, its water crept into the
# corner, and this run was 43 % / 48 % off (measured).
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-sw3d.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
sed -e 's/^width .*/width 0.06/' -e 's/^steps .*/steps 1500/' -e 's/^output_every .*/output_every 1500/' \
  "$S/data/soil-water-rest-3d/scene.txt" > "$W/scene.txt"
"$B/discretize" "$W/scene.txt" -o "$W" >/dev/null
"$B/fc" -C "$W" >/dev/null
"$B/dlsph" -C "$W" -q
"$B/validate_liquefaction" submerged "$W" | tee "$W/v.txt"
for m in effective_stress_rms water_pressure_rms; do
  e=$(awk -v m=$m '$1 == m {print $4}' "$W/v.txt")
  [ -n "$e" ] || fail "no $m"
  awk -v e="$e" 'BEGIN { exit !(e < 0.02) }' || fail "$m $e (bound 0.02)"
done
