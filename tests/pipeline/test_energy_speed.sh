#!/bin/sh
# The health check's speed warning (sph/run/energy_speed.h; issue "numerical defects", item 2)
# on the run that made it: the CI flume at 45 deg (data/soilflow-45: 2 cm, dt 2 ms) with the
# book's free-surface criterion alone (free_surface_divr 0). Its front particle reaches the
# baffle alone, keeps its pressure row, takes a pressure spike and leaves upslope at about
# 16 m/s, three times the 5.1 m/s its fall allows; 150 steps later it leaves the domain and
# the run stops. The test asks:
#  - the warning comes, names the speed against the bound and the place, and comes before
#    the particle leaves the domain;
#  - with stop_on_warning 1 the run stops at the warning (exit status non-zero, the frames so
#    far committed and finite);
#  - the scene as shipped (the divergence criterion, FSDIVR 1.5) gives no warning (its full
#    run; every shipped scene is checked by run_scene.sh for the steps it runs).
# usage: test_energy_speed.sh BUILD SRC
set -eu
B=$1; S=$2
. "$S/bench/common.sh"
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-energy-speed.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
step_of() { sed -n "s/.*dlsph: $2: step \([0-9]*\) .*/\1/p;s/.*dlsph: warning: step \([0-9]*\) .*$2.*/\1/p" "$1" | head -1; }

run_scene "$B" "$S/data/soilflow-45/scene.txt" "$W/book" free_surface_divr=0 || true
grep -q "the energy allows" "$W/book/dlsph.log" || fail "the run does not state the speed its energy allows"
warn=$(grep -m1 "warning: .*a material particle reached" "$W/book/dlsph.log") ||
  fail "the spike of the book's criterion is not warned of"
echo "$warn"
echo "$warn" | grep -q "times the .* m/s the scene's energy allows (particle [0-9]* at t = .*, x = (" ||
  fail "the warning does not name the bound, the particle and the place"
ws=$(echo "$warn" | sed 's/.*warning: step \([0-9]*\) .*/\1/')
ls=$(sed -n 's/.*stopped: step \([0-9]*\) .*left the domain.*/\1/p' "$W/book/dlsph.log")
echo "warned at step $ws; the particle left the domain at step ${ls:-never}"
[ -z "$ls" ] || [ "$ws" -lt "$ls" ] || fail "the warning comes after the particle has left"

if run_scene "$B" "$S/data/soilflow-45/scene.txt" "$W/stop" free_surface_divr=0 stop_on_warning=1; then
  fail "stop_on_warning 1 does not stop the run"
fi
grep -q "a material particle reached .*\[STOPWARN 1\]" "$W/stop/dlsph.log" || fail "the stop does not name the warning"
frames=$(grep -c '^# frame' "$W/stop/MOVE.MGF")
last=$(grep '^# frame' "$W/stop/MOVE.MGF" | tail -1 | awk '{print $5}')
echo "stopped: $frames frames, the last at step $last"
[ "$last" -le "$ws" ] || fail "frames after the warning's step were written"
if grep -v '^#' "$W/stop/MOVE.MGF" | grep -Eiq '(^| )[-+]?(nan|inf)'; then fail "non-finite output"; fi

run_scene "$B" "$S/data/soilflow-45/scene.txt" "$W/shipped"
if grep -q "warning:" "$W/shipped/dlsph.log"; then fail "the shipped flume warns"; fi
echo "the shipped flume: no warning, largest speed / the bound $(grep '^summary:' "$W/shipped/dlsph.log" | sed 's/.*speed\/energy bound \([0-9.]*\).*/\1/')"
echo "test_energy_speed: ok"
