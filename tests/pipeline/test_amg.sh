#!/bin/sh
# The multigrid pressure solve (ppe_solver amg, hypre's BoomerAMG as the preconditioner of CG)
# against the book's ICCG on the dam break of data/dambreak: the same front and height against
# Martin and Moyce within 0.002, and fewer than half the iterations per step (measured: 5.2
# against 16.3 at 5 mm with the hierarchy kept for up to 20 steps; at 10^5 particles 4.1
# against 105, docs/benchmarks.md). Then the Bingham plane Poiseuille flow of
# data/bingham-poiseuille with both the pressure and the implicit viscous step on AMG: the
# default solvers' plug and profile error within 1e-4, and the hierarchies kept (measured: 78
# setups for the 1,500 solves of 500 steps, the same plug 0.0900223 m/s).
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-amg.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
for solver in iccg amg; do
  (cat "$S/data/dambreak/scene.txt"; echo "ppe_solver $solver") > "$W/$solver.txt"
  "$B/discretize" "$W/$solver.txt" -o "$W/$solver" 2>/dev/null
  "$B/fc" -C "$W/$solver" 2>/dev/null
  "$B/dlsph" -C "$W/$solver" 2>"$W/$solver.log" || fail "$solver: $(tail -3 "$W/$solver.log")"
  "$B/validate" martin-moyce "$W/$solver" > "$W/$solver.v"
done
grep -q "CG with BoomerAMG (hypre)" "$W/amg.log" || fail "the amg run does not name its solver"
it() { sed -n 's/.*solver iterations\/step \([0-9.]*\).*/\1/p' "$W/$1.log"; }
echo "iterations per step: iccg $(it iccg), amg $(it amg)"
awk -v a="$(it amg)" -v i="$(it iccg)" 'BEGIN { exit !(a < 0.5 * i) }' || fail "amg takes $(it amg) iterations per step against $(it iccg)"
paste "$W/iccg.v" "$W/amg.v" | awk '$1 == "front_Z" || $1 == "height_H" {
  d = $3 - $7; if (d < 0) d = -d; printf "%s mean error: iccg %s, amg %s\n", $1, $3, $7
  if (d > 0.002) bad = 1 } END { exit bad }' || fail "the amg run is off the iccg run"

for solver in default amg; do
  d=$W/poiseuille-$solver
  mkdir -p "$d"
  cp "$S/data/bingham-poiseuille/scene.txt" "$d/scene.txt"
  [ "$solver" = amg ] && printf 'ppe_solver amg\nviscous_solver amg\n' >> "$d/scene.txt"
  "$B/discretize" "$d/scene.txt" -o "$d" 2>/dev/null || fail "discretize (Poiseuille)"
  "$B/fc" -C "$d" 2>/dev/null
  "$B/dlsph" -C "$d" 2>"$d/dlsph.log" || fail "Poiseuille, $solver: $(tail -3 "$d/dlsph.log")"
  "$B/validate_soil" poiseuille "$d" --y0 0 --y1 0.1 --x0 0.3 --x1 0.5 > "$d/v.txt"
done
setups=$(sed -n 's/.*AMG setups \([0-9]*\).*/\1/p' "$W/poiseuille-amg/dlsph.log")
steps=$(sed -n 's/^summary: steps \([0-9]*\).*/\1/p' "$W/poiseuille-amg/dlsph.log")
echo "Poiseuille on AMG: $setups hierarchies for the $((3 * steps)) solves of $steps steps"
[ "$setups" -gt 0 ] && [ "$setups" -lt "$steps" ] || fail "$setups AMG setups in $steps steps: the hierarchies are not kept"
paste "$W/poiseuille-default/v.txt" "$W/poiseuille-amg/v.txt" | awk '$1 == "plug_velocity_sph" || $1 == "rms_error" {
  d = $2 - $4; if (d < 0) d = -d; printf "Poiseuille %s: default %s, amg %s\n", $1, $2, $4
  if (d > 1e-4) bad = 1 } END { exit bad }' || fail "the Poiseuille flow on AMG is off the default solvers'"
echo "test_amg: ok"
