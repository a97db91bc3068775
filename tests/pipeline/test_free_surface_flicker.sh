#!/bin/sh
# The pressure jumps of the projection scheme's tank at rest (issue "numerical defects", item
# 3), and their cause: data/hydrostatic (0.2 m deep, 5 mm) run 1.5 s with a frame every 5 ms.
# With the book's density criterion alone (eq. 2.115, rho* < 0.95 rho0) the top rows settle
# packed to 0.95-0.96 rho0, at the threshold, and 2 to 30 of the 40 surface particles are
# flagged from step to step: the Dirichlet rows of the pressure solve flicker and the whole
# column's pressure jumps (worst frame 26 % RMS of rho g H, measured). Adding the position-
# divergence criterion of Lee et al. (2008) (free_surface_divr 1.5) flags the surface row at
# every step: every frame within 3 % (worst 1.95 %). The spurious speeds are then larger
# (0.13 against 0.05 of sqrt(g H)): the option stays off by default (docs/validation.md).
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-flicker.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
for L in 0 1.5; do
  (sed -e 's/^steps .*/steps 3000/' -e 's/^output_every .*/output_every 10/' "$S/data/hydrostatic/scene.txt"
   echo "free_surface_divr $L") > "$W/s$L.txt"
  "$B/discretize" "$W/s$L.txt" -o "$W/r$L" 2>/dev/null
  "$B/fc" -C "$W/r$L" 2>/dev/null
  "$B/dlsph" -C "$W/r$L" -q
  "$B/validate" hydrostatic "$W/r$L" --window 1.0 > "$W/v$L.txt"
  echo "free_surface_divr $L: worst frame $(awk '$1 == "pressure_rms_error_largest_frame" {print $2}' "$W/v$L.txt"), median $(awk '$1 == "pressure_rms_error_over_rho_g_H" {print $2}' "$W/v$L.txt")"
done
worst() { awk '$1 == "pressure_rms_error_largest_frame" {print $2}' "$W/v$1.txt"; }
awk -v w="$(worst 0)" 'BEGIN { exit !(w > 0.05) }' || fail "the density criterion alone no longer shows the jumps (worst $(worst 0))"
awk -v w="$(worst 1.5)" 'BEGIN { exit !(w < 0.03) }' || fail "with the divergence criterion a frame is $(worst 1.5) off (bound 0.03)"
