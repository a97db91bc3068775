#!/bin/sh
# The force gauges against hydrostatics (data/tank-gauges, validate wall-force): water at rest,
# the right wall against rho g H^2 / 2 and the bed against the weight, at spacings 1 cm, 5 mm
# and 2.5 mm. FORCE.DAT holds interval means (docs/formats.md). Measured: side wall -4.6,
# -2.5, -1.6 %; bed -0.9, -0.5, -0.3 %. Asserted: the side-wall error falls with each halving
# of the spacing and stays under 8, 5 and 3 %; the bed error under 2 %. Before the dry wall
# rows got their pressure the side-wall error grew with resolution.
set -eu
B=$1; S=$2
. "$S/bench/common.sh"
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-wall-force.XXXXXX")
trap 'rm -rf "$W"' EXIT
prev=1
for r in "0.01 1e-3 1000 0.08" "0.005 5e-4 2000 0.05" "0.0025 2.5e-4 4000 0.03"; do
  set -- $r
  run_scene "$B" "$S/data/tank-gauges/scene.txt" "$W/$1" spacing=$1 dt=$2 steps=$3 output_every=$(($3 / 20))
  "$B/validate" wall-force "$W/$1" > "$W/$1/force.txt"
  side=$(awk '$1=="side_wall_force"{print $4}' "$W/$1/force.txt")
  bed=$(awk '$1=="bed_force"{print $4}' "$W/$1/force.txt")
  echo "spacing $1 m: side wall error $side (bound $4), bed error $bed"
  awk -v s="$side" -v b="$4" 'BEGIN{exit !(s < b)}' || { echo "side-wall force error too large"; exit 1; }
  awk -v s="$side" -v p="$prev" 'BEGIN{exit !(s < p)}' || { echo "the side-wall error does not fall with the spacing"; exit 1; }
  awk -v b="$bed" 'BEGIN{exit !(b < 0.02)}' || { echo "bed force error too large"; exit 1; }
  prev=$side
done
echo "wall force: ok"
