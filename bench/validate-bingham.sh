#!/bin/sh
# The Bingham validations (docs/validation-bingham.md), called by bench/validate.sh.
set -eu
B=$1; OUT=$2; V=${3:-/dev/null}
ROOT=$(cd "$(dirname "$0")/.." && pwd)
. "$ROOT/bench/common.sh"
for s in bingham-poiseuille yield-slump sliding-block soilflow-55; do ensure_run "$B" "$OUT" $s; done
echo "== bingham-poiseuille: analytical profile with the rigid plug"
check_case "$V" bingham-poiseuille 0.20 "$B/validate_soil" poiseuille "$OUT/bingham-poiseuille" --y0 0 --y1 0.1 --x0 0.3 --x1 0.5
# The Poiseuille flow at 5 and 2.5 mm on the two no-slip beds (WALLMU, docs/validation-bingham.md):
# the bed at the material's viscosity converges (profile RMS within 5 % and 3 %), the default
# is reported.
for dx in 0.005 0.0025; do
  for wall in material wall; do
    d="$OUT/bingham-poiseuille-$dx-$wall"
    if stale "$B" "$ROOT/data/bingham-poiseuille/scene.txt" "$d"; then
      run_scene "$B" "$ROOT/data/bingham-poiseuille/scene.txt" "$d" spacing=$dx wall_viscosity=$wall
    fi
    bound=-
    [ $wall = material ] && { bound=0.05; [ $dx = 0.0025 ] && bound=0.03; }
    echo "== bingham-poiseuille at $dx m, no-slip bed at the $wall viscosity"
    check_case "$V" "bingham-poiseuille-$dx-$wall" $bound "$B/validate_soil" poiseuille "$d" --y0 0 --y1 0.1 --x0 0.3 --x1 0.5
  done
done
echo "== yield-slump: static shallow-layer deposit (the bound is on the front; the profile is reported)"
check_measure "$V" yield-slump 0.10 front_L 4 "$B/validate_soil" yield-slump "$OUT/yield-slump"
echo "== sliding-block: a rigid block on a Coulomb plane against g (sin 30 - cos 30 tan 20)"
check_case "$V" sliding-block 0.05 "$B/validate_soil" slide "$OUT/sliding-block"
echo "== soilflow-55: peak impact force against Table 4.2 (276.5 N; flume geometry assumed)"
check_case "$V" soilflow-55 - "$B/validate_soil" impact "$OUT/soilflow-55" --width 0.3 --measured 276.5
# A cohesionless heap below its friction angle stands, and one above it slumps to phi or
# flatter (data/heap-rest, 4 s; docs/validation-bingham.md, "A heap below its friction angle").
for a in 20 40; do
  d="$OUT/heap-rest-$a"
  if stale "$B" "$ROOT/data/heap-rest/scene.txt" "$d"; then
    if [ $a = 20 ]; then
      run_scene "$B" "$ROOT/data/heap-rest/scene.txt" "$d" steps=800 output_every=80
    else
      mkdir -p "$d"
      sed 's/^  0 0.182$/  0 0.4196/' "$ROOT/data/heap-rest/scene.txt" > "$d/steep.txt"
      run_scene "$B" "$d/steep.txt" "$d" steps=800 output_every=80
    fi
  fi
done
echo "== heap-rest: a 20 deg heap of c = 0, phi = 30 deg stands (profile change over 4 s, then its creep over the last 2 s)"
check_measure "$V" heap-rest 0.02 profile_change 2 "$B/validate_soil" heap "$OUT/heap-rest-20"
check_measure "$V" heap-rest-creep 0.002 creep_second_half 2 "$B/validate_soil" heap "$OUT/heap-rest-20"
echo "== heap-rest at 40 deg (above phi): it slumps to phi or flatter"
check_case "$V" heap-rest-40 0.001 "$B/validate_soil" heap "$OUT/heap-rest-40"
