#!/bin/sh
# Checkpoints and the STATUS file (sph/run/status.h): a run with CKPTSTEPS 500 writes
# CHECKPOINT.DAT every 500 steps (the one before kept as CHECKPOINT.1.DAT) and puts MOVE.MGF
# and STEP.DAT in place up to that step. Killed by SIGKILL at some step after its second
# checkpoint, it leaves STATUS 'running' with a pid that no longer runs, complete frames only,
# and resumed from CHECKPOINT.DAT it ends with the tables of an unbroken run (byte-identical
# data lines) and STATUS 'finished'. A run that stops on a numerical error says so in STATUS.
set -eu
B=$1; S=$2
W=$(mktemp -d "${TMPDIR:-/tmp}/geosph-checkpoint.XXXXXX")
trap 'rm -rf "$W"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
for d in whole cut; do
  "$B/discretize" "$S/data/dambreak/scene.txt" -o "$W/$d" 2>/dev/null
  sed -i 's/^0 *\(CKPTSTEPS \)/500 \1/' "$W/$d/2.dat"
  grep -q '^500 *CKPTSTEPS' "$W/$d/2.dat" || fail "no CKPTSTEPS line in 2.dat"
  "$B/fc" -C "$W/$d" 2>/dev/null
done
total=3000
"$B/dlsph" -C "$W/whole" -q --steps $total --dt 1e-4
grep -q "^finished: step $total," "$W/whole/STATUS" || fail "STATUS of a finished run: $(cat "$W/whole/STATUS")"
[ "$(sed -n 's/^# state: step \([0-9]*\) .*/\1/p' "$W/whole/CHECKPOINT.DAT")" = 3000 ] ||
  fail "the last checkpoint of the unbroken run is not at step 3000"

"$B/dlsph" -C "$W/cut" -q --steps $total --dt 1e-4 2>"$W/cut/log" &
pid=$!
for _ in $(seq 600); do [ -f "$W/cut/CHECKPOINT.1.DAT" ] && break; sleep 0.05; done
[ -f "$W/cut/CHECKPOINT.DAT" ] || fail "CHECKPOINT.1.DAT without CHECKPOINT.DAT"
kill -KILL $pid 2>/dev/null || fail "the run ended before its second checkpoint"
wait $pid 2>/dev/null || true
grep -q "^running: .*pid $pid," "$W/cut/STATUS" || fail "STATUS after SIGKILL: $(cat "$W/cut/STATUS")"
n=$(sed -n 's/^# state: step \([0-9]*\) .*/\1/p' "$W/cut/CHECKPOINT.DAT")
n1=$(sed -n 's/^# state: step \([0-9]*\) .*/\1/p' "$W/cut/CHECKPOINT.1.DAT")
# 500 apart, or equal when the kill fell between keeping the old one and writing the new one.
[ $((n - n1)) = 500 ] || [ "$n" = "$n1" ] || fail "checkpoints at steps $n1 and $n, expected 500 apart"
last=$(grep '^# frame' "$W/cut/MOVE.MGF" | tail -1 | awk '{print $5}')
[ "$last" -ge "$n" ] || fail "MOVE.MGF ends at step $last, before the checkpoint at $n"
echo "killed after the checkpoint at step $n (MOVE.MGF in place up to step $last)"
"$B/dlsph" -C "$W/cut" -q --restart CHECKPOINT.DAT --steps $((total - n)) --dt 1e-4
grep -q "^finished: step $total," "$W/cut/STATUS" || fail "STATUS of the resumed run: $(cat "$W/cut/STATUS")"
ls -a "$W/cut" | grep -q '\.tmp\.' && fail "temporary file left behind"
for f in MOVE.MGF STEP.DAT; do
  grep -v '^# dlsph (' "$W/whole/$f" > "$W/a"; grep -v '^# dlsph (' "$W/cut/$f" > "$W/b"
  cmp -s "$W/a" "$W/b" || fail "$f of the killed and resumed run differs from the unbroken one: $(diff "$W/a" "$W/b" | head -4)"
done
echo "MOVE.MGF and STEP.DAT equal the unbroken run's"

# A numerical stop is written to STATUS.
mkdir -p "$W/bad" && cp "$W/whole/1.dat" "$W/whole/2.dat" "$W/whole/FC.DAT" "$W/bad/"
if "$B/dlsph" -C "$W/bad" -q --steps 5 --dt 0.1 --no-substep 2>/dev/null; then fail "DT 0.1 without sub-steps ran"; fi
grep -q "^stopped: .*exceeds the stable step" "$W/bad/STATUS" || fail "STATUS of a stopped run: $(cat "$W/bad/STATUS")"
echo "checkpoint: ok"
