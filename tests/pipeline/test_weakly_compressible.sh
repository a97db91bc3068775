#!/bin/sh
# The weakly compressible scheme (SCHEME weakly-compressible, book eq. 6.2) against theory and
# experiment, with bounds from outside the code (docs/validation.md, "weakly compressible"):
#  - the tank at rest (1 s): over the frames of the last 0.5 s the bottom pressure within 2 % of
#    rho g H (the bound of issue "One core" for the 3D tank) in every frame, and spurious
#    speeds under 3 % of sqrt(g H) (the transient of the start, measured 2.1 %; the projection
#    scheme's bound in test_water_validation is 5 %);
#  - the dam break against Martin and Moyce (1952) with the bounds of the projection scheme
#    (published SPH runs lead the experiment by 5-15 %: mean front error under 0.15, height
#    under 0.05), and its front within 5 % of the projection scheme's on the same particles;
#  - a sound speed too low for the flow (Mach above 0.5) stops the run with a message naming
#    c0, not NaN and not a wrong answer.
set -eu
B=$1; S=$2
. "$S/bench/common.sh"
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-wc.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
run_scene "$B" "$S/data/hydrostatic/scene.txt" "$W/tank" scheme=weakly-compressible steps=2000 ||
  fail "tank: $(tail -1 "$W/tank/dlsph.log")"
"$B/validate" hydrostatic "$W/tank" | tee "$W/tank.txt"
awk '$1 == "pressure_rms_error_largest_frame" && $2 > 0.02 {print "tank: a frame is more than 2 % off rho g H"; exit 1}
     $1 == "max_velocity_over_sqrt_gH" && $2 > 0.03 {print "tank: spurious speeds above 3 % of sqrt(gH)"; exit 1}' "$W/tank.txt"

run_scene "$B" "$S/data/dambreak-wc/scene.txt" "$W/wc" || fail "dam break: $(tail -1 "$W/wc/dlsph.log")"
run_scene "$B" "$S/data/dambreak/scene.txt" "$W/isph" || fail "projection dam break"
"$B/validate" martin-moyce "$W/wc" | tee "$W/mm.txt"
awk '$1=="front_Z" && $3 > 0.15 {print "front error too large"; exit 1}
     $1=="height_H" && $3 > 0.05 {print "height error too large"; exit 1}' "$W/mm.txt"
"$B/validate" martin-moyce "$W/wc" --series "$W/a.txt" >/dev/null
"$B/validate" martin-moyce "$W/isph" --series "$W/b.txt" >/dev/null
za=$(tail -1 "$W/a.txt" | awk '{print $3}'); zb=$(tail -1 "$W/b.txt" | awk '{print $3}')
echo "front at 0.3 s: weakly compressible Z = $za, projection Z = $zb"
awk -v a="$za" -v b="$zb" 'BEGIN{d = a / b - 1; exit !(d < 0.05 && d > -0.05)}' ||
  fail "the two schemes' fronts differ by more than 5 %"

if run_scene "$B" "$S/data/dambreak-wc/scene.txt" "$W/slow" sound_speed=2 steps=300; then
  fail "a sound speed of 2 m/s for a 2 m/s flow must stop the run"
fi
grep -q "sound speed c0 = 2 m/s" "$W/slow/dlsph.log" || fail "the stop does not name c0: $(tail -1 "$W/slow/dlsph.log")"
if grep -hv '^#' "$W/slow/MOVE.MGF" | grep -Eiq '(^| )[-+]?(nan|inf)'; then fail "non-finite output"; fi
echo "weakly compressible: ok"
