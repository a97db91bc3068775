#!/bin/sh
# The pressure jumps of the projection scheme's tank at rest (issue "numerical defects", item
# 3), and their cure: data/hydrostatic (0.2 m deep, 5 mm) run 2 s with a frame every 5 ms (the last 1 s judged).
# With the book's density criterion alone (eq. 2.115, rho* < 0.95 rho0; free_surface_divr 0)
# the top rows settle packed to 0.95-0.96 rho0, at the threshold, and 2 to 30 of the 40 surface
# particles are flagged from step to step: the Dirichlet rows of the pressure solve flicker and
# the whole column's pressure jumps (worst frame 26 % RMS of rho g H, measured). The 2D water
# default adds the position-divergence criterion of Lee et al. (2008) (div r < 1.5) where a
# particle is not compressed (rho* < rho0): the surface row is flagged at every step and every
# frame is within 3 %. Without the density bound (the criterion as first built) clusters of
# p = 0 particles formed on the surface (rho* up to 1.6 rho0) and moved at 0.13-0.18 of
# sqrt(g H); with it the largest speed is below that of the density criterion alone.
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-flicker.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
for L in 0 default; do
  (sed -e 's/^steps .*/steps 4000/' -e 's/^output_every .*/output_every 10/' "$S/data/hydrostatic/scene.txt"
   [ $L = default ] || echo "free_surface_divr $L") > "$W/s$L.txt"
  "$B/discretize" "$W/s$L.txt" -o "$W/r$L" 2>/dev/null
  "$B/fc" -C "$W/r$L" 2>/dev/null
  "$B/dlsph" -C "$W/r$L" -q
  "$B/validate" hydrostatic "$W/r$L" --window 1.0 > "$W/v$L.txt"
  echo "free_surface_divr $L: worst frame $(awk '$1 == "pressure_rms_error_largest_frame" {print $2}' "$W/v$L.txt"), median $(awk '$1 == "pressure_rms_error_over_rho_g_H" {print $2}' "$W/v$L.txt"), largest speed / sqrt(g H) $(awk '$1 == "max_velocity_over_sqrt_gH" {print $2}' "$W/v$L.txt")"
done
grep -q '^1.5 *FSDIVR' "$W/rdefault/2.dat" || fail "2D water does not default to FSDIVR 1.5"
worst() { awk '$1 == "pressure_rms_error_largest_frame" {print $2}' "$W/v$1.txt"; }
speed() { awk '$1 == "max_velocity_over_sqrt_gH" {print $2}' "$W/v$1.txt"; }
awk -v w="$(worst 0)" 'BEGIN { exit !(w > 0.05) }' || fail "the density criterion alone no longer shows the jumps (worst $(worst 0))"
awk -v w="$(worst default)" 'BEGIN { exit !(w < 0.03) }' || fail "with the divergence criterion a frame is $(worst default) off (bound 0.03)"
awk -v v="$(speed default)" -v v0="$(speed 0)" 'BEGIN { exit !(v < 0.06 && v < v0) }' ||
  fail "with the divergence criterion the largest speed is $(speed default) of sqrt(g H) (density alone $(speed 0); bound 0.06 and below it)"
# The pairing of the surface rows (docs/validation.md, "The surface row pairs up"): reported;
# the interior below them keeps its lattice (no particle within 0.5 dx of another in more than
# 1 % of it, in any frame of the last 1 s).
paired() { awk -v k="$2" '$1 == k {print $2}' "$W/v$1.txt"; }
echo "paired within 0.5 dx, default: surface rows $(paired default surface_rows_paired_share), interior $(paired default interior_paired_share)"
awk -v p="$(paired default interior_paired_share)" 'BEGIN { exit !(p != "" && p < 0.01) }' ||
  fail "the interior of the tank pairs up ($(paired default interior_paired_share) of it)"
