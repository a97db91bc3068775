#!/bin/sh
# The soil-water mode (NNB 3) at the ends of its parameter ranges (issue: "k from 1e-7 to 1e-1
# m/s, porosity near 0 and near 1, E from 1 kPa to 1 GPa, a dry soil phase with no water, a
# water phase with no soil: finite results or a clear refusal naming the limit"). The
# saturated layer at rest of data/soil-water-rest, changed one parameter at a time, runs
# without NaN and stays at rest: effective stress within 10 % RMS of the buoyant weight
# (measured 0-8.2 % after 1,000 steps, the worst at porosity 0.95), both phases below 1 % of sqrt(g H).
# k = 1e-7 m/s is in test_soil_water.sh. A stiff skeleton (E = 1 GPa) sub-steps by itself
# (20 sub-steps of DT = 1e-4 s). The layer without its water and the water without its layer
# run and stay still; porosity beyond [0.02, 0.98] is refused, naming PORO and the range.
# Water too soft for its depth trips the health check (a warning, and a stop with STOPWARN 1).
set -eu
B=$1; S=$2
. "$S/bench/common.sh"
. "$S/tests/pipeline/refusal.sh"
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-swx.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
SCENE=$S/data/soil-water-rest/scene.txt

no_nan() {
  if grep -hv '^#' "$1/MOVE.MGF" "$1/STEP.DAT" | grep -Eiq '(^| )[-+]?(nan|inf)'; then fail "$2: NaN in the outputs"; fi
}

# (run_scene's loop takes the name kv: this one is `change`)
for change in permeability=1e-1 porosity=0.02 porosity=0.95 young=1e3 young=1e9; do
  d="$W/${change%%=*}-${change#*=}"
  n=1000; [ "$change" = young=1e9 ] && n=100
  run_scene "$B" "$SCENE" "$d" "$change" steps=$n output_every=$n || fail "$change: $(tail -1 "$d/dlsph.log")"
  no_nan "$d" "$change"
  "$B/validate_liquefaction" submerged "$d" > "$d/rest.txt"
  awk -v c="$change" '$1 == "effective_stress_rms" && !($4 <= 0.10) {print c ": effective stress " $4 " off"; bad = 1}
       ($1 == "soil_speed_max" || $1 == "water_speed_max") && !($4 <= 0.01) {print c ": " $1 " " $4 " of sqrt(g H)"; bad = 1}
       END {exit bad}' "$d/rest.txt" || fail "$change: the layer does not stay at rest"
  echo "$change: $(awk '$1 == "effective_stress_rms" {printf "effective stress %.2g", $4} $1 ~ /speed_max/ {printf ", %s %.2g", $1, $4}' "$d/rest.txt")"
done
grep -q "sub-steps" "$W/young-1e9/dlsph.log" || fail "E = 1 GPa: no sub-steps at DT = 1e-4 s"

# One phase alone: the dry layer (no water) and the water (no layer).
sed '/^material 1/,/^end/d' "$SCENE" > "$W/dry.txt"
sed '/^material 2/,/^end/d; /^track soil/d' "$SCENE" > "$W/wet.txt"
for c in dry wet; do
  run_scene "$B" "$W/$c.txt" "$W/$c" steps=1000 output_every=1000 || fail "$c: $(tail -1 "$W/$c/dlsph.log")"
  no_nan "$W/$c" "$c"
  v=$(summary_field "$W/$c" "max velocity")
  awk -v v="$v" 'BEGIN {exit !(v < 0.017)}' || fail "$c: max velocity $v m/s (1 % of sqrt(g H) is 0.017)"
  echo "$c: max velocity $v m/s"
done

# The health check (docs/physics.md): water too soft for its depth (c0 = 3 m/s, the layer's
# water compressed by 18 %) warns, naming the intrinsic density, and stops with STOPWARN 1; the
# extremes above stay quiet.
run_scene "$B" "$SCENE" "$W/soft" sound_speed=3 steps=200 output_every=100 || fail "soft water: $(tail -1 "$W/soft/dlsph.log")"
grep -q "warning: step .*intrinsic density is .* off rho_w" "$W/soft/dlsph.log" || fail "soft water: no warning"
grep -q "warnings [1-9]" "$W/soft/dlsph.log" || fail "soft water: the summary does not count the warning"
if run_scene "$B" "$SCENE" "$W/softstop" sound_speed=3 steps=200 output_every=100 stop_on_warning=1; then
  fail "soft water: stop_on_warning 1 did not stop the run"
fi
grep -q "stopped: step .*intrinsic density.*STOPWARN 1" "$W/softstop/dlsph.log" || fail "soft water: the stop does not name the cause"
for d in permeability-1e-1 porosity-0.02 young-1e3 young-1e9 dry wet; do
  grep -q "warnings 0" "$W/$d/dlsph.log" || fail "$d warns: $(grep -m1 warning "$W/$d/dlsph.log")"
done

cp "$SCENE" "$W/bad.txt"; set_key "$W/bad.txt" porosity 0.01
expect_refusal "porosity 0.01" "must lie in \[0.02, 0.98\]" "$W/bad.txt"
echo "soil-water extremes: ok"
