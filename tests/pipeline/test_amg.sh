#!/bin/sh
# The multigrid pressure solve (ppe_solver amg, hypre's BoomerAMG as the preconditioner of CG)
# against the book's ICCG on the dam break of data/dambreak: the same front and height against
# Martin and Moyce within 0.002, and fewer than half the iterations per step (measured: 4.0
# against 13 to 14 at 5 mm; at 10^5 particles 5.2 against 106, docs/benchmarks.md).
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
