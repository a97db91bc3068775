#!/bin/sh
# Material leaving the domain (tests/pipeline/scenes/water-ledge.txt, water running off an open
# ledge):
#  - without an outflow dlsph stops with a non-zero status and names the cause and the key;
#  - with 'outflow 1' the run completes: the particles that left are removed and reported, the
#    mass that left plus the mass that stayed is the initial mass, the last frame holds N - K
#    particles, no output is non-finite, the track of a particle that left ends, and the run
#    restarts from its RESTART.DAT (which holds fewer particles than 2.dat's N);
#  - the same for the solid scheme (Drucker-Prager bars falling off a short floor).
set -eu
B=$1; S=$2
. "$S/bench/common.sh"
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-outflow.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
if run_scene "$B" "$S/tests/pipeline/scenes/water-ledge.txt" "$W/closed"; then
  fail "a run whose material leaves the domain must stop without an outflow"
fi
grep -q "left the domain.*outflow 1" "$W/closed/dlsph.log" || fail "the stop message names neither the cause nor the key"
grep -q "^# run stopped: " "$W/closed/MOVE.MGF" || fail "the stopped run's MOVE.MGF does not say why"

run_scene "$B" "$S/tests/pipeline/scenes/water-ledge.txt" "$W/open" outflow=1 ||
  fail "outflow run: $(tail -1 "$W/open/dlsph.log")"
line=$(grep '^outflow:' "$W/open/dlsph.log") || fail "no outflow summary"
echo "$line"
k=$(echo "$line" | awk '{print $2}')
out=$(echo "$line" | awk '{print $7}'); total=$(echo "$line" | awk '{print $10}')
[ "$k" -gt 0 ] || fail "nothing left the domain"
n=$(grep -m1 ' N ' "$W/open/2.dat" | awk '{print $1}')
last=$(awk '/^# frame/{c=0; next} /^#/{next} NF>3{c++} END{print c}' "$W/open/MOVE.MGF")
[ "$last" -eq $((n - k)) ] || fail "last frame holds $last particles, expected $n - $k"
m0=$(awk '/^# columns:/{for (k = 3; k <= NF; k++) if ($k == "m") cm = k - 2; next} /^#/{next}
          NF>3 && $2>0 {m += $cm} END{printf "%.10g", m}' "$W/open/FC.DAT")
awk -v o="$out" -v t="$total" -v m="$m0" 'BEGIN{exit !(o > 0 && (t - m)^2 < (1e-5*m)^2)}' ||
  fail "mass that left ($out) + mass that stayed ($total in all) is not the initial mass ($m0)"
if grep -hv '^#' "$W/open/MOVE.MGF" "$W/open/STEP.DAT" | grep -Eiq '(^| )[-+]?(nan|inf)'; then
  fail "non-finite values in the output"
fi
grep -q "tracked particle .* (corner) left the domain" "$W/open/dlsph.log" || fail "the corner track did not end"
awk '!/^#/ && NF>3 {c[$3]++} END{exit !(length(c) == 2)}' "$W/open/STEP.DAT" || fail "STEP.DAT should hold both tracks"
"$B/dlsph" -C "$W/open" --restart RESTART.DAT --steps 20 -q || fail "restart from a state with fewer particles"

# The solid scheme (EP = 2): the column-collapse bars on a floor that ends 2 cm past them; what
# falls off the end leaves, the rest goes on, and the masses add up.

run_scene "$B" "$S/tests/pipeline/scenes/solid-short-floor.txt" "$W/solid" outflow=1 spacing=0.01 dt=8e-5 steps=8000 output_every=400 ||
  fail "solid outflow run: $(tail -1 "$W/solid/dlsph.log")"
line=$(grep '^outflow:' "$W/solid/dlsph.log") || fail "no outflow summary (solid)"
echo "solid: $line"
k=$(echo "$line" | awk '{print $2}'); total=$(echo "$line" | awk '{print $10}')
[ "$k" -gt 0 ] || fail "nothing fell off the short floor"
m0=$(awk '/^# columns:/{for (k = 3; k <= NF; k++) if ($k == "m") cm = k - 2; next} /^#/{next}
          NF>3 && $2>0 {m += $cm} END{printf "%.10g", m}' "$W/solid/FC.DAT")
awk -v t="$total" -v m="$m0" 'BEGIN{exit !((t - m)^2 < (1e-5*m)^2)}' || fail "solid: mass not conserved"
if grep -hv '^#' "$W/solid/MOVE.MGF" | grep -Eiq '(^| )[-+]?(nan|inf)'; then fail "solid: non-finite output"; fi
echo "outflow: ok"
