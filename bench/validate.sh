#!/bin/sh
# make validate: runs the validation scenes (when their output is missing or older than the
# scene) and prints their errors against experiment and theory (docs/validation.md), each with
# its verdict against the bound of its test; stops at a run that fails, and ends with
# 'N passed, N failed' (non-zero exit when a case fails).
set -eu
B=$1; OUT=$2
ROOT=$(cd "$(dirname "$0")/.." && pwd)
. "$ROOT/bench/common.sh"
mkdir -p "$OUT"
V="$OUT/validate.verdicts"
: > "$V"
for s in dambreak dambreak-viscous dambreak-wc ritter hydrostatic tank-gauges; do ensure_run "$B" "$OUT" $s; done
echo "== dambreak: Martin and Moyce (1952), mean front and height errors"
check_case "$V" dambreak 0.15 "$B/validate" martin-moyce "$OUT/dambreak"
echo "== dambreak-wc (weakly compressible, eq. 6.2): the same experiment"
check_case "$V" dambreak-wc 0.15 "$B/validate" martin-moyce "$OUT/dambreak-wc"
echo "== dambreak-viscous (eta = 1.7 Pa s): front against the same experiment (it must lag)"
"$B/validate" martin-moyce "$OUT/dambreak-viscous" | grep front
echo "== ritter: Ritter (1892)"
check_case "$V" ritter 0.06 "$B/validate" ritter "$OUT/ritter" --h0 0.1
echo "== hydrostatic tank"
check_case "$V" hydrostatic 0.05 "$B/validate" hydrostatic "$OUT/hydrostatic"
# The tank at rest over 10 s (issue "numerical defects", item 3: every frame within 3 %, the
# spurious speeds below 2 % of sqrt(g H)), frames of the last 9 s.
if stale "$B" "$ROOT/data/hydrostatic/scene.txt" "$OUT/hydrostatic-10s"; then
  run_scene "$B" "$ROOT/data/hydrostatic/scene.txt" "$OUT/hydrostatic-10s" steps=20000 output_every=100 ||
    { echo "the 10 s run of data/hydrostatic failed"; exit 1; }
fi
echo "== hydrostatic tank over 10 s (frames of 1-10 s): every frame, then the speeds"
check_measure "$V" hydrostatic-10s-pressure 0.03 pressure_rms_error_largest_frame 2 "$B/validate" hydrostatic "$OUT/hydrostatic-10s" --window 9
check_measure "$V" hydrostatic-10s-speed 0.02 max_velocity_over_sqrt_gH 2 "$B/validate" hydrostatic "$OUT/hydrostatic-10s" --window 9
echo "== tank-gauges: force gauges against rho g H^2 / 2 and the weight"
check_case "$V" tank-gauges - "$B/validate" wall-force "$OUT/tank-gauges"
for v in "$ROOT"/bench/validate-*.sh; do [ -x "$v" ] && "$v" "$B" "$OUT" "$V"; done
pass=$(grep -c '^PASS' "$V" || true); fail=$(grep -c '^FAIL' "$V" || true)
[ "$fail" = 0 ] || { echo "failed:"; grep '^FAIL' "$V" | sed 's/^FAIL /  /'; }
echo "validate: $pass passed, $fail failed"
[ "$fail" = 0 ]
