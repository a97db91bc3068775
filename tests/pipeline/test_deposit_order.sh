#!/bin/sh
# The order of a Bingham deposit (issue "numerical defects", item 4): the cohesive slump of
# data/yield-slump spreads its block to twice its width, and its particles, following the
# material, end in vertical strings (0.5-0.7 dx apart within a string, bins between them
# empty): without shifting only about a fifth of the particles have their nearest neighbour
# within 0.8-1.2 dx. The particle shifting of Lind et al. (2012) with its anti-clumping term
# (R = 0.2, n = 4) keeps the deposit regular: at A = 16 at least 95 % of the particles do
# (40 % at A = 4 without the anti-clumping term, the version before). With the implicit
# viscous step after the projection (viscous_split after, 2026-12-25) the share sits at the
# bound: 94.0 / 95.9 / 94.6 % at A = 12 / 16 / 20 (96.6 % at A = 12 with the Strang split);
# with the shifted velocity corrected by its Taylor step (shift_velocity 1, the default since)
# 96.1 % at A = 16.
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-order.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
for A in 0 16; do
  (cat "$S/data/yield-slump/scene.txt"; echo "shifting $A") > "$W/scene$A.txt"
  "$B/discretize" "$W/scene$A.txt" -o "$W/a$A" 2>/dev/null
  "$B/fc" -C "$W/a$A" 2>/dev/null
  "$B/dlsph" -C "$W/a$A" -q
  "$B/validate_soil" yield-slump "$W/a$A" > "$W/v$A.txt"
  echo "shifting $A: $(grep -E '^(regular_spacing|front_L|profile_mean)' "$W/v$A.txt" | tr '\n' ' ')"
done
share() { awk '$1 == "regular_spacing" { print $2 }' "$W/v$1.txt"; }
awk -v s="$(share 0)" 'BEGIN { exit !(s < 0.5) }' || fail "without shifting the deposit is regular ($(share 0)): the case no longer shows the strings"
awk -v s="$(share 16)" 'BEGIN { exit !(s >= 0.95) }' || fail "with shifting 16 only $(share 16) of the particles are regular (bound 0.95)"
# The deposit stays a yield-stress deposit: front and mean profile within 10 % of the static solution.
awk '$1 == "front_L" && $4 > 0.10 { exit 1 } $1 == "profile_mean" && $4 > 0.10 { exit 1 }' "$W/v16.txt" ||
  fail "the shifted deposit is off the static solution: $(cat "$W/v16.txt")"
echo "deposit order: $(share 0) regular without shifting, $(share 16) with A = 16"
