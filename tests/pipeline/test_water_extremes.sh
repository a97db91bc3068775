#!/bin/sh
# Stiff and extreme cases of the water mode: each must finish with finite output or stop with
# a message naming the cause, never write NaN (issue: stability on extreme cases).
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-extreme.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
finite() {  # no NaN/inf in the data lines of the outputs of $1
  ! grep -hv '^#' "$1/MOVE.MGF" "$1/STEP.DAT" | grep -Eiq '(^| )[-+]?(nan|inf)' || fail "$1: non-finite output"
}
prepare() { mkdir -p "$W/$1"; "$B/discretize" "$2" -o "$W/$1" 2>/dev/null; "$B/fc" -C "$W/$1" 2>/dev/null; }

# 1. DT ten times the stable bound: sub-stepped (and said), or refused with the reason.
prepare dt "$S/data/dambreak/scene.txt"
"$B/dlsph" -C "$W/dt" --dt 5e-3 --steps 30 2>"$W/dt.log" || fail "sub-stepped run failed"
grep -q 'sub-steps' "$W/dt.log" || fail "no sub-stepping reported"
finite "$W/dt"
if "$B/dlsph" -C "$W/dt" --dt 5e-2 --steps 30 --no-substep 2>"$W/refuse.log"; then
  fail "--no-substep accepted an unstable DT"
fi
grep -q 'exceeds the stable step' "$W/refuse.log" || fail "refusal does not name the cause"
finite "$W/dt"

# 1b. DT 200 times the stable step (0.1 s, 3 steps of the dam break): the bound holds on every
# sub-step as the flow speeds up (the rest of a step is split again), so the run ends where the
# book's DT ends: largest speed within 5 % of the 5e-4 s run's, no particle out of the tank.
prepare big "$S/data/dambreak/scene.txt"
"$B/dlsph" -C "$W/big" --dt 0.1 --steps 3 2>"$W/big.log" || fail "DT 0.1 s run failed"
"$B/dlsph" -C "$W/dt" --steps 600 --dt 5e-4 2>"$W/fine.log" || fail "DT 5e-4 s run failed"
ratio=$(sed -n 's|.*step/bound \([0-9.]*\).*|\1|p' "$W/big.log")
vbig=$(sed -n 's|.*max velocity \([0-9.e+-]*\) m/s.*|\1|p' "$W/big.log")
vfine=$(sed -n 's|.*max velocity \([0-9.e+-]*\) m/s.*|\1|p' "$W/fine.log")
echo "DT 0.1 s: step/bound $ratio, largest speed $vbig m/s (DT 5e-4 s: $vfine m/s)"
awk -v r="$ratio" -v a="$vbig" -v b="$vfine" 'BEGIN{exit !(r <= 1.0 && a < 1.05 * b && a > 0.95 * b)}' ||
  fail "the large DT did not hold the stable bound on every sub-step"
awk '!/^#/ && NF > 5 && $2 > 0 && ($3 < 0 || $3 > 0.6 || $4 < 0) {n++} END{exit n > 0}' "$W/big/MOVE.MGF" ||
  fail "particles left the tank at DT 0.1 s"
finite "$W/big"

# 2. A single fluid particle falls onto the bed and stays in the tank.
prepare single "$S/tests/pipeline/scenes/water-single.txt"
"$B/dlsph" -C "$W/single" -q || fail "single particle"
finite "$W/single"
awk '!/^#/ && NF > 3 && $2 == 1 {y = $4} END {exit !(y > 0 && y < 0.01)}' "$W/single/MOVE.MGF" ||
  fail "the single particle is not resting on the bed"

# 3. A tank filled to the lid (no free surface but the corners).
prepare lid "$S/tests/pipeline/scenes/water-lid.txt"
"$B/dlsph" -C "$W/lid" -q || fail "full tank"
finite "$W/lid"

# 4. Water thrown at 10 m/s into a wall of a closed box: sub-steps, stays inside.
prepare jet "$S/tests/pipeline/scenes/water-jet.txt"
"$B/dlsph" -C "$W/jet" 2>"$W/jet.log" || fail "jet into a wall: $(tail -1 "$W/jet.log")"
finite "$W/jet"
awk '!/^#/ && NF > 3 && $2 == 1 && ($3 < 0 || $3 > 0.4 || $4 < 0 || $4 > 0.3) {bad = 1} END {exit bad}' \
  "$W/jet/MOVE.MGF" || fail "a particle crossed a wall"

# 5. No fluid at all.
prepare nofluid "$S/tests/pipeline/scenes/water-nofluid.txt"
"$B/dlsph" -C "$W/nofluid" -q || fail "scene without fluid"
finite "$W/nofluid"

# 6. 54,000 particles: a few steps, finite, memory reported.
prepare big "$S/tests/pipeline/scenes/water-big.txt"
"$B/dlsph" -C "$W/big" 2>"$W/big.log" || fail "54k particles: $(tail -1 "$W/big.log")"
grep -q 'particle memory' "$W/big.log" || fail "memory not reported"
finite "$W/big"
# 7. The resting tank at four times its DT (2 ms at 5 mm; a known defect of the free surface,
# docs/validation.md, "Larger steps on water at rest"): its surface row is thrown out of the
# tank within 0.2 s. The stop must name the pressure and the step, not the walls alone.
prepare tank "$S/data/hydrostatic/scene.txt"
if "$B/dlsph" -C "$W/tank" --dt 2e-3 --steps 200 2>"$W/tank.log"; then
  echo "note: the tank at DT 2 ms ran through (the surface defect is mended?)"
else
  grep -q 'left the domain.*moving against gravity: a pressure threw it out.*reduce DT' "$W/tank.log" ||
    fail "the tank's stop does not name the pressure and the step: $(tail -1 "$W/tank.log")"
fi
finite "$W/tank"
# 8. The same tank at twice its DT runs through, 10 % of sqrt(g H) fast near its surface: the
# free surface's collapse check names the step, the counts and the remedy.
prepare tank2 "$S/data/hydrostatic/scene.txt"
"$B/dlsph" -C "$W/tank2" --dt 1e-3 --steps 100 2>"$W/tank2.log" || fail "the tank at DT 1 ms stopped: $(tail -1 "$W/tank2.log")"
grep -q 'warning: .*unflagged [0-9]* of the [0-9]* free-surface particles at once.*reduce DT' "$W/tank2.log" ||
  fail "the tank at DT 1 ms gave no collapse warning"
finite "$W/tank2"
echo "water extremes: ok"
