#!/bin/sh
# The health check of the solid modes (sph/run/health_check.h; issue "numerical defects",
# item 2): the elastic shear box of the book without artificial stress pairs its particles
# up (the tensile instability; its stress is 74 % wrong by gamma = 1) and used to end normally
# without a word. Now:
#  - it warns on stderr, also with -q, naming the step, the share of paired particles and
#    the likely cause, and the summary counts the warnings;
#  - the speed check of every mode (run/energy_speed.h) warns of it too, no later;
#  - with stop_on_warning 1 it stops with a non-zero status, naming the cause;
#  - the book's settings (artificial stress 0.3, Table 4.6) to gamma = 0.6 give no warning.
set -eu
B=$1; S=$2
. "$S/bench/common.sh"
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-health.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
run_scene "$B" "$S/data/shear-elastic/scene.txt" "$W/bad" artificial_stress=0 steps=2000 output_every=250 ||
  fail "the run without artificial stress should end (with a warning)"
grep -q "warning: step .* neighbour closer than dx/2.*tensile instability" "$W/bad/dlsph.log" ||
  fail "no pairing warning: $(tail -2 "$W/bad/dlsph.log")"
grep -q "warnings [1-9]" "$W/bad/dlsph.log" || fail "the summary does not count the warnings"
grep -m1 warning "$W/bad/dlsph.log"
"$B/dlsph" -C "$W/bad" -q 2>"$W/quiet.log" || fail "quiet rerun"
grep -q "warning: step" "$W/quiet.log" || fail "-q hides the warning"
if run_scene "$B" "$S/data/shear-elastic/scene.txt" "$W/stop" artificial_stress=0 steps=2000 output_every=250 stop_on_warning=1; then
  fail "stop_on_warning 1 did not stop the run"
fi
# The speed check (run/energy_speed.h) sees the same instability first: a particle at 8 times
# what the frame's speed allows by gamma 0.15, before the pairing passes 2 % at gamma 0.175.
grep -q "stopped: step .*\(tensile instability\|a material particle reached\).*STOPWARN 1" "$W/stop/dlsph.log" ||
  fail "the stop does not name the cause"
sw=$(sed -n 's/.*warning: step \([0-9]*\) .*a material particle reached.*/\1/p' "$W/bad/dlsph.log" | head -1)
pw=$(sed -n 's/.*warning: step \([0-9]*\) .*tensile instability.*/\1/p' "$W/bad/dlsph.log" | head -1)
echo "speed warning at step ${sw:-none}, pairing warning at step $pw"
[ -n "$sw" ] && [ "$sw" -le "$pw" ] || fail "the speed check does not see the instability by the pairing's step"
run_scene "$B" "$S/data/shear-elastic/scene.txt" "$W/good" || fail "book settings"
grep -q "warnings 0" "$W/good/dlsph.log" || fail "the book's settings warn: $(grep -m1 warning "$W/good/dlsph.log")"
echo "health check: ok"
